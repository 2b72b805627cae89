"""`hyperarc best` and `hyperarc replan`: the cheapest plans under a cost (seed section II).

The library decides (`hyperarc.plans.select`); this module parses and prints.
"""

from __future__ import annotations

from contextlib import nullcontext
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from hyperarc.cli.app import app
from hyperarc.cli.assembly import ContactsOpt, FileArg, MaxNodesOpt
from hyperarc.cli.common import (
    EXIT_NOTHING_FOUND,
    AccuracyOpt,
    FullNamesOpt,
    JsonOpt,
    ReversibleOpt,
    generation_progress,
    open_product,
    print_json,
)
from hyperarc.plans.cost_names import cost_help

if TYPE_CHECKING:
    from hyperarc.plans.labels import SubassemblyNames
    from hyperarc.plans.select import Selection

CostOpt = Annotated[
    str,
    typer.Option(
        "--cost",
        help=cost_help(),
    ),
]
KOpt = Annotated[int | None, typer.Option("--k", help="The k cheapest plans, in order.")]
SearchOpt = Annotated[
    str, typer.Option("--search", help="dp (complete graph, k best) | aostar (implicit graph).")
]


def _plural(count: int, word: str) -> str:
    return f"{count} {word}" + ("" if count == 1 else "s")


def _human(selection: Selection, title: str, names: SubassemblyNames) -> str:
    """The report as text; subassemblies in `names`, no line past 200 characters."""
    from hyperarc.plans.labels import wrap_line

    document = selection.as_dict()
    records = document["plans"]
    cost = selection.cost.name
    if selection.search == "aostar":
        effort = (
            f"AO*: {_plural(selection.expanded, 'node')} expanded, "
            f"{_plural(selection.hyperarcs, 'hyperarc')}"
        )
    else:
        effort = (
            "dynamic programming over the complete graph: "
            f"{_plural(selection.graph_nodes or 0, 'node')}, "
            f"{_plural(selection.hyperarcs, 'hyperarc')}"
        )
    lines = [f"{title} under cost '{cost}' ({effort})"]
    groups = selection.assembly.group_note(selection.assembly.product)
    if groups:
        lines.append(f"groups (each plans as one part): {groups}")
    if selection.on_hand:
        loose = ", ".join(document["loose"]) or "none"
        lines.append(f"on hand: {', '.join(document['state'])}; loose parts: {loose}")
    if not records:
        lines.append(selection.reason or "no plan")
        lines += [f"  dead end       {line}" for line in document["no_plan_reasons"]]
        return "\n".join(lines)
    if len(records) > 1:
        lines += ["", f"{'rank':>4}  {'cost':>10}  {'ops':>3}  {'sequences':>9}  plan"]
        for r in records:
            lines.append(
                f"{r['rank']:>4}  {r['cost']:>10.4g}  {r['operations']:>3}  "
                f"{r['sequences']:>9}  {names.text(r['plan'])}"
            )
    for r in records:
        lines += [
            "",
            f"plan {r['rank']}: cost {r['cost']:.6g}, {_plural(r['operations'], 'operation')}, "
            f"{_plural(r['sequences'], 'linear sequence')}",
            *wrap_line(f"  {names.text(r['plan'])}"),
            f"  {'task':<30} {'dir':>4} {'weight':>8} {'dir.change':>10}",
        ]
        for op in r["split"]:
            lines.append(
                f"  {names.text(op['task']):<30} {op['direction'] or '-':>4} {op['weight']:>8.4g} "
                f"{op['direction_change']:>10.4g}"
                + "".join(f"  makes: {joint['text']}" for joint in op["joins"])
                + (f"  {op['unscrew']}" if op.get("unscrew") else "")
            )
    lines += names.legend()
    return "\n".join(wrapped for line in lines for wrapped in wrap_line(line))


@app.command("best")
def best_command(
    file: FileArg,
    cost: CostOpt = "operations",
    k: KOpt = None,
    search: SearchOpt = "dp",
    as_json: JsonOpt = False,
    contacts: ContactsOpt = None,
    max_nodes: MaxNodesOpt = None,
    full_names: FullNamesOpt = False,
    reversible_only: ReversibleOpt = False,
    accuracy: AccuracyOpt = None,
) -> None:
    """The cheapest plan (or the k cheapest) with its cost per operation (exit 1 if none)."""
    _choose(
        file,
        contacts,
        max_nodes,
        cost,
        k,
        search,
        as_json,
        None,
        full_names,
        reversible_only,
        accuracy,
    )


@app.command("replan")
def replan_command(
    file: FileArg,
    state: Annotated[
        str,
        typer.Option(
            "--state", help="Subassemblies on hand, e.g. 'FP,M,A,B' (parts of one joined by +)."
        ),
    ],
    cost: CostOpt = "operations",
    k: KOpt = None,
    search: SearchOpt = "dp",
    as_json: JsonOpt = False,
    contacts: ContactsOpt = None,
    max_nodes: MaxNodesOpt = None,
    full_names: FullNamesOpt = False,
    accuracy: AccuracyOpt = None,
) -> None:
    """The cheapest plan to finish the product from the subassemblies on hand (exit 1 if
    none: the reason names the loose parts and the subassemblies no split gets past)."""
    _choose(
        file, contacts, max_nodes, cost, k, search, as_json, state, full_names, accuracy=accuracy
    )


def _choose(
    file: Path,
    contacts: Path | None,
    max_nodes: int | None,
    cost: str,
    k: int | None,
    search: str,
    as_json: bool,
    state: str | None,
    full_names: bool = False,
    reversible_only: bool = False,
    accuracy: float | None = None,
) -> None:
    """Read the product, make the one library call (`plan_best`) and print its report."""
    from hyperarc.plans.select import plan_best

    assembly = open_product(file, contacts)
    # No progress line under --json (scripts read the one JSON document).
    with nullcontext(None) if as_json else generation_progress() as progress:
        selection = plan_best(
            assembly,
            cost,
            k=1 if k is None else k,
            search=search,
            state=state,
            max_nodes=max_nodes,
            progress=progress,
            reversible_only=reversible_only,
            accuracy=accuracy,
        )
    if as_json:
        print_json(selection.as_dict())
    else:
        if state is None:
            title = f"Cheapest plans of {assembly.name or file}"
        else:
            title = f"Plans finishing {assembly.name or Path(file).name}"
        from hyperarc.plans.labels import subassembly_names

        names = subassembly_names(assembly, full_names=full_names)
        typer.echo(_human(selection, title, names))
    if not selection.plans:  # nothing found: said above; the status says it (cli docstring)
        raise typer.Exit(EXIT_NOTHING_FOUND)


__all__ = ["CostOpt", "KOpt", "SearchOpt", "best_command", "replan_command"]
