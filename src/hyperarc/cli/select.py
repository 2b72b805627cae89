"""`hyperarc best` and `hyperarc replan`: the cheapest plans under a cost (seed section II).

The library decides (`hyperarc.plans.select`); this module parses and prints.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from hyperarc.cli.app import app
from hyperarc.cli.assembly import ContactsOpt, FileArg, MaxNodesOpt
from hyperarc.cli.common import JsonOpt, build_graph, open_product, print_json

if TYPE_CHECKING:
    from hyperarc.plans.select import Selection

CostOpt = Annotated[
    str,
    typer.Option(
        "--cost",
        help="operations | attachments | complexity | entropy | name:key=value,... | a weights "
        "file (task X|Y -> number, other tasks 1).",
    ),
]
KOpt = Annotated[
    int | None, typer.Option("--k", help="The k cheapest plans, in order (a JSON list).")
]
SearchOpt = Annotated[
    str, typer.Option("--search", help="dp (complete graph, k best) | aostar (implicit graph).")
]


def plan_record(selection: Selection, rank: int) -> dict[str, Any]:
    """The JSON object of one plan (keys `cost`, `plan`, and `expanded` for AO*)."""
    from hyperarc.plans.best import format_plan, operation_rows
    from hyperarc.plans.costs import describe

    plan = selection.plans[rank]
    record: dict[str, Any] = {
        "rank": rank + 1,
        "cost": plan.cost,
        "plan": format_plan(selection.assembly, plan.root),
        "operations": plan.n_operations,
        "sequences": plan.sequences(),
        "split": operation_rows(selection.assembly, plan),
        "cost_model": describe(selection.cost),
        "search": selection.search,
    }
    if selection.search == "aostar":
        record["expanded"] = selection.expanded
    else:
        record["graph_nodes"] = selection.graph_nodes
    if selection.on_hand:
        record["state"] = [selection.assembly.node_name(p) for p in selection.on_hand]
        record["loose"] = [selection.assembly.node_name(p) for p in selection.loose]
    return record


def _plural(count: int, word: str) -> str:
    return f"{count} {word}" + ("" if count == 1 else "s")


def _human(selection: Selection, records: list[dict[str, Any]], title: str, why: list[str]) -> str:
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
    if selection.on_hand:
        names = ", ".join(r for r in records[0]["state"]) if records else ""
        loose = ", ".join(records[0]["loose"]) if records and records[0]["loose"] else "none"
        lines.append(f"on hand: {names}; loose parts: {loose}")
    if not records:
        if selection.on_hand:
            lines.append("no plan finishes the product from these subassemblies")
        else:
            lines.append(
                "no assembly plan: every way of taking the product apart ends in a dead end"
            )
        lines += [f"  dead end       {line}" for line in why]
        return "\n".join(lines)
    if len(records) > 1:
        lines += ["", f"{'rank':>4}  {'cost':>10}  {'ops':>3}  {'sequences':>9}  plan"]
        for r in records:
            lines.append(
                f"{r['rank']:>4}  {r['cost']:>10.4g}  {r['operations']:>3}  "
                f"{r['sequences']:>9}  {r['plan']}"
            )
    for r in records:
        lines += [
            "",
            f"plan {r['rank']}: cost {r['cost']:.6g}, {_plural(r['operations'], 'operation')}, "
            f"{_plural(r['sequences'], 'linear sequence')}",
            f"  {r['plan']}",
            f"  {'task':<30} {'dir':>4} {'weight':>8} {'dir.change':>10}",
        ]
        for op in r["split"]:
            lines.append(
                f"  {op['task']:<30} {op['direction'] or '-':>4} {op['weight']:>8.4g} "
                f"{op['direction_change']:>10.4g}"
                + "".join(f"  makes: {joint}" for joint in op.get("joints", ()))
            )
    return "\n".join(lines)


def _emit(selection: Selection, k: int | None, as_json: bool, title: str, why: list[str]) -> None:
    records = [plan_record(selection, r) for r in range(len(selection.plans))]
    if as_json:
        if k is None:
            empty: dict[str, Any] = {"cost": None, "plan": None}
            if why:
                empty["no_plan_reasons"] = why
            print_json(records[0] if records else empty)
        else:
            print_json(records)
        return
    typer.echo(_human(selection, records, title, why))


def _check_search(search: str) -> None:
    from hyperarc.errors import InputError
    from hyperarc.plans.select import SEARCHES

    if search not in SEARCHES:
        raise InputError("--search", None, f"unknown search '{search}' (expected dp or aostar)")


@app.command("best")
def best_command(
    file: FileArg,
    cost: CostOpt = "operations",
    k: KOpt = None,
    search: SearchOpt = "dp",
    as_json: JsonOpt = False,
    contacts: ContactsOpt = None,
    max_nodes: MaxNodesOpt = None,
) -> None:
    """The cheapest plan (or the k cheapest) with its cost per operation."""
    _choose(file, contacts, max_nodes, cost, k, search, as_json, None)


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
) -> None:
    """The cheapest plan to finish the product from the subassemblies on hand."""
    _choose(file, contacts, max_nodes, cost, k, search, as_json, state)


def _choose(
    file: Path,
    contacts: Path | None,
    max_nodes: int | None,
    cost: str,
    k: int | None,
    search: str,
    as_json: bool,
    state: str | None,
) -> None:
    """Read the product, resolve the cost, build the graph for DP, select and print
    (`state` given: replan from the subassemblies on hand)."""
    from hyperarc.plans.costs import resolve_cost
    from hyperarc.plans.select import replan, select_plans

    _check_search(search)
    assembly = open_product(file, contacts)
    chosen_cost = resolve_cost(cost, assembly)
    graph = build_graph(assembly, max_nodes) if search == "dp" else None
    wanted = 1 if k is None else k
    if state is None:
        selection = select_plans(assembly, chosen_cost, k=wanted, search=search, graph=graph)
        title = f"Cheapest plans of {assembly.name or file}"
    else:
        selection = replan(assembly, chosen_cost, state, k=wanted, search=search, graph=graph)
        title = f"Plans finishing {assembly.name or Path(file).name}"
    why: list[str] = []
    if not selection.plans and graph is not None and len(graph.dead_ends):
        from hyperarc.andor.explain import explain_dead_ends

        # Why there is no plan, as `plans` and `graph` say it (the product's dead ends first).
        why = [e.summary() for e in explain_dead_ends(graph, limit=3)]
    _emit(selection, k, as_json, title, why)
