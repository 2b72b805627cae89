"""Every command-line parameter declared once, and the decorator that gives each command its
own.

A command names the parameters it takes, in the order its ``--help`` lists them
(`command`). Each is declared by an `Opt`: its type, default, help text and flag. The ones
several commands share are declared once, in `OPTIONS`, keyed by parameter name; a command
declares only the ones that are its own. A name in `GROUPS` stands for the fields of a small
value type (`CadOptions`: how a CAD model becomes an assembly), which the command receives
as one value. The decorator writes the signature Typer reads and hands the command's body one
`Parsed` value: ``args.max_nodes``, ``args.cad``.

The library names parameters, never flags (docs/ARCHITECTURE.md); a flag is its parameter's
name with dashes (``max_nodes`` -> ``--max-nodes``, `errors.flag_of`) unless its `Opt` says
otherwise, and `flag_of` reads this table, so a parameter the library names under another
name (``slots`` for ``--fixture-slots``) is said in one place too.
"""

from __future__ import annotations

import dataclasses
import functools
import inspect
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace
from typing import TYPE_CHECKING, Annotated, Any

import typer

from hyperarc.cli.app import app
from hyperarc.errors import flag_of as flag_by_name
from hyperarc.plans.cost_names import cost_help
from hyperarc.words import word_reader, word_type

if TYPE_CHECKING:
    from hyperarc.cad.model import ImportOptions

#: The default of a parameter the command line must give (an argument, ``repair --replace``).
REQUIRED: Any = ...


@dataclass(frozen=True)
class Opt:
    """How one parameter of a command is declared.

    `flag` is the option's flag when it is not the parameter's name with dashes (``--json``
    for ``as_json``); `argument` makes it a positional argument instead, shown in capitals
    (``FILE``) or as `metavar`. `sets` is the library parameter the option is passed to when
    the library names it otherwise (``fixture_slots`` sets ``slots``): `flag_of` reads it,
    so a library error about ``slots`` names ``--fixture-slots``. `folder` marks a path
    option naming a folder (``--draw DIR``), so an empty path is refused as a folder path.
    """

    type: Any
    default: Any
    help: str
    flag: str | None = None
    metavar: str | None = None
    show_default: bool = True
    argument: bool = False
    sets: str | None = None
    folder: bool = False

    def but(self, **changes: Any) -> Opt:
        """The same declaration with some of its fields changed (a command's own help)."""
        return dataclasses.replace(self, **changes)

    def parameter(self, name: str) -> inspect.Parameter:
        """The keyword parameter `name` as Typer reads it: ``Annotated[type, typer.Option]``."""
        flag = self.flag or flag_by_name(name)
        # Each word is read strictly, an error naming the flag or argument (`hyperarc.words`);
        # a path option is still shown as Typer shows the paths it reads itself.
        label = self.metavar or name.upper() if self.argument else flag
        read = word_reader(self.type, label, folder=self.folder)
        path = word_type(self.type) is Path and not self.argument
        metavar = self.metavar or ("<path>" if path else None)
        if self.argument:
            info: Any = typer.Argument(help=self.help, metavar=metavar, parser=read)
        else:
            info = typer.Option(
                flag, help=self.help, metavar=metavar, show_default=self.show_default, parser=read
            )
        default = inspect.Parameter.empty if self.default is REQUIRED else self.default
        kind = inspect.Parameter.KEYWORD_ONLY
        return inspect.Parameter(name, kind, default=default, annotation=Annotated[self.type, info])


@dataclass(frozen=True)
class CadOptions:
    """How a CAD model becomes an assembly (`import`, `verify`): the fields of
    `hyperarc.cad.model.ImportOptions` the command line sets."""

    tolerance: float
    directions: str
    split: str
    drop_small: float
    all_in_contact: bool
    deflection: float | None

    def import_options(self) -> ImportOptions:
        """The library's value, checked (`hyperarc.cad.commands.import_options`)."""
        from hyperarc.cad.commands import import_options

        return import_options(**dataclasses.asdict(self))


@dataclass(frozen=True)
class DaskOptions:
    """Where the work of `batch`, `schedule` and `simulate` runs: a running Dask scheduler,
    a local cluster of `workers`, or here (`hyperarc.parallel`)."""

    scheduler: str | None
    workers: int | None
    dashboard: bool
    verbose: bool


#: Names in a command's parameter list that stand for a value type's fields.
GROUPS: dict[str, type] = {"cad": CadOptions, "dask": DaskOptions}

#: The parameters several commands share, declared once (a command may still say `Opt.but`).
OPTIONS: dict[str, Opt] = {
    # The product the planning commands' library calls read (`cli.common.reading`).
    "file": Opt(
        Path,
        REQUIRED,
        "Native assembly file (.yaml/.json), a folder of blocking graphs, or a CAD model.",
        argument=True,
    ),
    "contacts": Opt(
        Path | None, None, "Contact graph (list of part pairs) for a blocking-graph folder."
    ),
    "max_nodes": Opt(int | None, None, "Stop with a message past this many nodes."),
    "time_limit": Opt(
        float | None,
        None,
        "Search aostar: stop after this many CPU seconds with the cheapest plan found, a "
        "proven lower bound on the optimum and the gap.",
        metavar="SECONDS",
    ),
    "reversible_only": Opt(
        bool,
        False,
        "The seed's graph of reversible operations: no operation that makes a permanent joint "
        "(a glued product then has no plan).",
    ),
    # Costs (seed section II; the names from `plans.cost_names`).
    "cost": Opt(str, "operations", cost_help()),
    "accuracy": Opt(
        float | None,
        None,
        "The positioning device's accuracy (file units) for --cost entropy; the same as "
        "entropy:accuracy=, which must not be given too (default 0.1).",
    ),
    "k": Opt(int, 1, "The k cheapest plans, in order."),
    "search": Opt(str, "dp", "dp (complete graph, k best) | aostar (implicit graph)."),
    # Output.
    "as_json": Opt(bool, False, "Print one JSON object.", flag="--json"),
    "full_names": Opt(
        bool,
        False,
        "Name subassemblies by all their parts (default: the drawings' short symbols, with a "
        "legend, when the names are long).",
    ),
    # A CAD model (`CadOptions`) and its import.
    "tolerance": Opt(
        float, 5e-4, "Contact and collision tolerance, relative to the model's diagonal."
    ),
    "directions": Opt(
        str,
        "auto",
        "auto (the six axes and the directions the contacts suggest), 6, 14 or 26 (cube "
        "faces, corners, edges) or vectors '1,1,0;0,1,1'.",
    ),
    "split": Opt(
        str, "auto", "auto (split a single body into connected components), components, or none."
    ),
    "drop_small": Opt(
        float, 0.0, "Leave out bodies smaller than this fraction of the model (screws, scraps)."
    ),
    "all_in_contact": Opt(bool, False, "Count every pair of parts as touching (APLAN's way)."),
    "deflection": Opt(
        float | None,
        None,
        "STEP tessellation deflection, relative to each solid's size [default: 0.0001].",
        show_default=False,
    ),
    "group": Opt(
        list[str] | None,
        None,
        "NAME=PART,PART,... (globs allowed): parts that plan as one; repeatable.",
        metavar="<str>...",  # a repeatable option (this Typer shows <list[str]>)
        sets="groups",
    ),
    "model_file": Opt(
        Path | None,
        None,
        "Plan from this native file (e.g. an edited import) instead of the CAD model.",
        flag="--model",
    ),
    # The workstation (`hyperarc schedule`; `schedule.optimal` names it ``slots``).
    "fixture_slots": Opt(int, 2, "Subassemblies the fixture holds at once.", sets="slots"),
    # Dask (`DaskOptions`).
    "scheduler": Opt(str | None, None, "Address of a running Dask scheduler (tcp://HOST:PORT)."),
    "workers": Opt(
        int | None,
        None,
        "Workers of the local Dask cluster (default and most: one per usable core; "
        "0: no cluster, run here).",
    ),
    "dashboard": Opt(bool, False, "Open Dask's dashboard on 127.0.0.1:8787 (needs bokeh)."),
    "verbose": Opt(bool, False, "Show Dask's own log lines on stderr."),
}


def flag_of(parameter: str) -> str:
    """The flag of a library parameter, as the CLI spells it in an error line: the flag of
    the `OPTIONS` entry that sets it (`Opt.sets`, `Opt.flag`), else its name with dashes
    (`hyperarc.errors.flag_of`): ``groups`` -> ``--group``, ``max_nodes`` -> ``--max-nodes``."""
    for name, opt in OPTIONS.items():
        if parameter in (opt.sets, name) and not opt.argument:
            return opt.flag or flag_by_name(name)
    return flag_by_name(parameter)


class Parsed(SimpleNamespace):
    """The values one command line gave, as attributes named after the parameters
    (``args.max_nodes``; a group as its value type: ``args.cad``); read-only."""

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"{name}: the parsed command line is read-only")

    def pick(self, names: str) -> dict[str, Any]:
        """The values of the parameters `names` (separated by spaces), to pass on as keyword
        arguments of the library call whose parameters they are named after."""
        return {name: getattr(self, name) for name in names.split()}


Body = Callable[[Parsed], Any]


def command(
    name: str, params: str, *tables: Mapping[str, Opt], **own: Opt
) -> Callable[[Body], Callable[..., Any]]:
    """Register the decorated body on the app as command `name`, taking `params`.

    `params` names the parameters (separated by spaces) in the order ``--help`` lists them:
    each is declared by `own` (the command's own), else by the first of `tables` that has it
    (a command's or a family of commands' declarations), else by `OPTIONS`; a name of
    `GROUPS` stands for its value type's fields, which the body receives as one value under
    that name. The body's docstring is the command's help. A name declared nowhere, or an
    `own` declaration no parameter uses, is a `TypeError` when the module loads.
    """

    def register(body: Body) -> Callable[..., Any]:
        declared: dict[str, Opt] = {}
        groups: dict[str, type] = {}
        for word in params.split():
            group = GROUPS.get(word)
            if group is not None:
                groups[word] = group
            for field in [f.name for f in dataclasses.fields(group)] if group else [word]:
                found = (t[field] for t in (own, *tables, OPTIONS) if field in t)
                opt = next(found, None)
                if opt is None:
                    raise TypeError(f"{name}: parameter {field!r} is declared nowhere")
                declared[field] = opt
        if unused := own.keys() - declared.keys():
            raise TypeError(f"{name}: declared but not taken: {', '.join(sorted(unused))}")

        @functools.wraps(body)
        def run(**values: Any) -> Any:
            for word, group in groups.items():
                fields = [f.name for f in dataclasses.fields(group)]
                values[word] = group(**{field: values.pop(field) for field in fields})
            return body(Parsed(**values))

        signature = inspect.Signature([opt.parameter(n) for n, opt in declared.items()])
        run.__signature__ = signature  # type: ignore[attr-defined]
        run.__annotations__ = {p.name: p.annotation for p in signature.parameters.values()}
        run.declared = declared  # type: ignore[attr-defined]  # what each parameter came from
        app.command(name)(run)
        return run

    return register


__all__ = [
    "GROUPS",
    "OPTIONS",
    "REQUIRED",
    "CadOptions",
    "DaskOptions",
    "Opt",
    "Parsed",
    "command",
    "flag_of",
]
