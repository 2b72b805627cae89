"""Pieces shared by the CLI modules: reading a product, building its graph with progress,
the ``--json`` option and JSON printing (exact counts, degrees, ``_rad`` twins), warnings."""

from __future__ import annotations

import json
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from hyperarc.errors import InputError, flag_of

if TYPE_CHECKING:
    from hyperarc.andor import AndOrGraph
    from hyperarc.cad.model import CadModel, ImportOptions
    from hyperarc.model.assembly import Assembly
    from hyperarc.progress import StageProgress, StepProgress

#: The ``--json`` flag of every command that prints a report.
JsonOpt = Annotated[bool, typer.Option("--json", help="Print one JSON object.")]
#: The positioning device's accuracy of the entropy cost (`plans.costs.resolve_cost`).
AccuracyOpt = Annotated[
    float | None,
    typer.Option(
        "--accuracy",
        help="The positioning device's accuracy (file units) for --cost entropy; the same as "
        "entropy:accuracy=, which must not be given too (default 0.1).",
    ),
]
FullNamesOpt = Annotated[
    bool,
    typer.Option(
        "--full-names",
        help="Name subassemblies by all their parts (default: the drawings' short symbols, "
        "with a legend, when the names are long).",
    ),
]
#: ``--reversible-only`` of the commands that build an AND/OR graph (seed section II).
ReversibleOpt = Annotated[
    bool,
    typer.Option(
        "--reversible-only",
        help="The seed's graph of reversible operations: no operation that makes a permanent "
        "joint (a glued product then has no plan).",
    ),
]

#: Exit status when a search finds nothing (no plan, no repair sequence): the reason is
#: printed first. Documented with the other statuses in `hyperarc.cli` (module docstring).
EXIT_NOTHING_FOUND = 1


def open_product(file: Path, contacts: Path | None = None) -> Assembly:
    """Read FILE (a CAD file, or any product `hyperarc.load_assembly` reads), with contacts.

    What FILE is comes from `hyperarc.inputs.input_kind`; CAD goes through `open_cad`, which
    prints the importer's warnings.
    """
    from hyperarc.inputs import input_kind, load_assembly

    if contacts is not None:
        if not file.is_dir():
            raise InputError("--contacts", None, "only applies to a folder of blocking graphs")
        return load_assembly(file, contacts=contacts)
    if input_kind(file) == "cad":  # the only kind that loads the CAD importer
        from hyperarc.cad.fasteners import imported_assembly

        # The model `hyperarc import` writes (fasteners kept, groups, gravity): a CAD file
        # and its imported native file plan the same.
        return imported_assembly(file, open_cad(file))
    return load_assembly(file)


def open_cad(
    file: Path,
    options: ImportOptions | None = None,
    *,
    use_cache: bool = True,
    timeout: float | None = None,
    memory_limit_mb: int | None = None,
) -> CadModel:
    """Import a CAD file for a command (`cad_console`). `timeout` and `memory_limit_mb`
    bound a STEP file's conversion (None: the library's defaults)."""
    from hyperarc.cad.model import import_cad

    limits: dict[str, Any] = {}
    if timeout is not None:
        limits["timeout"] = timeout
    if memory_limit_mb is not None:
        limits["memory_limit_mb"] = memory_limit_mb
    with cad_console(file.name) as stages:
        return import_cad(file, options, use_cache=use_cache, stages=stages, **limits)


@contextmanager
def cad_console(label: str) -> Iterator[StageProgress | None]:
    """While a library call imports a CAD model: a progress line per stage on a terminal
    (`terminal_stages`), and each of its warnings (open bodies, contacts) printed as one
    line afterwards."""
    import warnings

    from hyperarc.cad.bodies import CadWarning

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", CadWarning)
        with terminal_stages(label) as stages:
            yield stages
    for warning in caught:  # after a finished import (an error line says enough)
        if issubclass(warning.category, CadWarning):
            print_warning(warning.message)


@contextmanager
def terminal_stages(label: str, *, enabled: bool = True) -> Iterator[StageProgress | None]:
    """One progress line per stage of a multi-stage library call (a CAD import: read,
    tessellate, contacts, local freedom, blocking) on an interactive terminal; None
    elsewhere or when not `enabled` (``--json``), so nothing is drawn for pipes, files
    and tests."""
    if not (enabled and sys.stderr.isatty()):
        yield None
        return
    with _rich_bar(transient=False) as bar:
        started: list[Any] = []

        def stage(name: str) -> StepProgress:
            if started:  # the previous stage is over
                last = started[-1]
                total = bar.tasks[-1].total or 1
                bar.update(last, total=total, completed=total)
            task = bar.add_task(f"{label}: {name}", total=None)
            started.append(task)
            return lambda done, total: bar.update(task, completed=done, total=total)

        yield stage


def _rich_bar(*, transient: bool) -> Any:
    """The one look of hyperarc's progress lines (on stderr): spinner, label, bar, done of
    total, time elapsed. Imported late: rich costs start-up time a command without a
    terminal never pays."""
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        SpinnerColumn,
        TextColumn,
        TimeElapsedColumn,
    )

    return Progress(
        SpinnerColumn(),
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=Console(stderr=True),
        transient=transient,
    )


@contextmanager
def terminal_progress(label: str, *, enabled: bool = True) -> Iterator[StepProgress]:
    """A rich progress bar on stderr while the block runs, on an interactive terminal only.

    Yields the callback that a library call's ``progress`` parameter takes; off a terminal
    (pipes, files, tests) or when not `enabled` (``--json``) it does nothing, so output
    stays clean for scripts.
    """
    if not (enabled and sys.stderr.isatty()):
        yield lambda done, total: None
        return
    with _rich_bar(transient=True) as bar:
        task = bar.add_task(label, total=None)

        def report(done: int, total: int | None) -> None:
            bar.update(task, completed=done, total=total)

        yield report


@contextmanager
def generation_progress() -> Iterator[Callable[[int, int, int], None] | None]:
    """The callback `hyperarc.andor.generate` reports to, drawn as a spinner line on an
    interactive terminal while the block runs; None elsewhere (pipes, files, tests)."""
    if not sys.stderr.isatty():
        yield None
        return
    from rich.console import Console
    from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    with Progress(
        SpinnerColumn(),
        TextColumn("{task.description}"),
        TimeElapsedColumn(),
        console=Console(stderr=True),
        transient=True,
    ) as bar:
        task = bar.add_task("generating", total=None)

        def report(expanded: int, found: int, arcs: int) -> None:
            bar.update(
                task,
                description=f"generating: {expanded}/{found} nodes expanded, {arcs} hyperarcs",
            )

        yield report


def build_graph(
    assembly: Assembly, max_nodes: int | None = None, reversible_only: bool = False
) -> AndOrGraph:
    """Generate the AND/OR graph, with a progress line on an interactive terminal
    (`reversible_only`: the seed's graph of reversible operations, `plans.graphs.plan_graph`;
    the plan searches are not loaded here: start-up)."""
    from hyperarc.plans.graphs import plan_graph

    with generation_progress() as progress:
        return plan_graph(
            assembly, reversible_only=reversible_only, max_nodes=max_nodes, progress=progress
        )


def json_text(data: Any) -> str:
    """`data` as the JSON text every command prints (indent 2).

    Exact counts are integers of any size (a node of 15,000 parts has about 2^15000
    candidate splits). Python refuses to print an int of more than 4300 digits, a guard
    against parsing hostile input, so the guard is lifted while our own numbers are written.
    """
    limit = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)
    try:
        return json.dumps(data, indent=2)
    finally:
        sys.set_int_max_str_digits(limit)


def print_json(data: Any) -> None:
    """Print exactly one JSON object on stdout (`json_text`)."""
    sys.stdout.write(json_text(data) + "\n")


# Warning lines already printed by this command: a model read twice in one command (imported,
# then replayed) warns once. Emptied when a command starts (`hyperarc.cli.main`).
SAID_WARNINGS: set[str] = set()


def print_warning(message: object) -> None:
    """One line ``hyperarc: warning: ...`` on stderr, once per command."""
    from hyperarc.errors import printable_line

    line = printable_line(f"hyperarc: warning: {message}")
    if line not in SAID_WARNINGS:
        SAID_WARNINGS.add(line)
        print(line, file=sys.stderr)


__all__ = [
    "EXIT_NOTHING_FOUND",
    "SAID_WARNINGS",
    "FullNamesOpt",
    "JsonOpt",
    "ReversibleOpt",
    "build_graph",
    "cad_console",
    "flag_of",
    "generation_progress",
    "json_text",
    "open_cad",
    "open_product",
    "print_json",
    "print_warning",
    "terminal_progress",
    "terminal_stages",
]
