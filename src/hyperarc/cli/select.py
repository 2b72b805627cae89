"""`hyperarc best` and `hyperarc replan`: the cheapest plans under a cost (seed section II).

The library decides (`hyperarc.plans.select.plan_best`) and writes the text
(`Selection.text`); this module parses and prints.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import (
    EXIT_NOTHING_FOUND,
    AccuracyOpt,
    ContactsOpt,
    CostOpt,
    FileArg,
    FullNamesOpt,
    JsonOpt,
    MaxNodesOpt,
    ReversibleOpt,
    generation_progress,
    open_product,
    print_report,
)

KOpt = Annotated[int, typer.Option("--k", help="The k cheapest plans, in order.")]
SearchOpt = Annotated[
    str, typer.Option("--search", help="dp (complete graph, k best) | aostar (implicit graph).")
]


@app.command("best")
def best_command(
    file: FileArg,
    cost: CostOpt = "operations",
    k: KOpt = 1,
    search: SearchOpt = "dp",
    as_json: JsonOpt = False,
    contacts: ContactsOpt = None,
    max_nodes: MaxNodesOpt = None,
    full_names: FullNamesOpt = False,
    reversible_only: ReversibleOpt = False,
    accuracy: AccuracyOpt = None,
) -> None:
    """The cheapest plan (or the k cheapest) with its cost per operation (exit 1 if none)."""
    options = {"k": k, "search": search, "max_nodes": max_nodes, "accuracy": accuracy}
    _choose(file, contacts, as_json, full_names, cost, reversible_only=reversible_only, **options)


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
    k: KOpt = 1,
    search: SearchOpt = "dp",
    as_json: JsonOpt = False,
    contacts: ContactsOpt = None,
    max_nodes: MaxNodesOpt = None,
    full_names: FullNamesOpt = False,
    accuracy: AccuracyOpt = None,
) -> None:
    """The cheapest plan to finish the product from the subassemblies on hand (exit 1 if
    none: the reason names the loose parts and the subassemblies no split gets past)."""
    options = {"k": k, "search": search, "max_nodes": max_nodes, "accuracy": accuracy}
    _choose(file, contacts, as_json, full_names, cost, state=state, **options)


def _choose(
    file: Path, contacts: Path | None, as_json: bool, full_names: bool, cost: str, **options: Any
) -> None:
    """Read the product, make the one library call (`plan_best`) and print its report."""
    from hyperarc.plans.select import plan_best

    assembly = open_product(file, contacts, as_json=as_json)
    # No progress line under --json (scripts read the one JSON document).
    with generation_progress(enabled=not as_json) as progress:
        selection = plan_best(assembly, cost, progress=progress, **options)
    print_report(selection, as_json, source=str(file), full_names=full_names)
    if not selection.plans:  # nothing found: said above; the status says it (cli docstring)
        raise typer.Exit(EXIT_NOTHING_FOUND)


__all__ = ["KOpt", "SearchOpt", "best_command", "replan_command"]
