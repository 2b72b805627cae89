"""`hyperarc best` and `hyperarc replan`: the cheapest plans under a cost (seed section II).

The library decides (`hyperarc.plans.select`); this module parses and prints.
"""

from __future__ import annotations

from contextlib import nullcontext
from pathlib import Path
from typing import Annotated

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
        typer.echo(selection.text(source=str(file), full_names=full_names))
    if not selection.plans:  # nothing found: said above; the status says it (cli docstring)
        raise typer.Exit(EXIT_NOTHING_FOUND)


__all__ = ["CostOpt", "KOpt", "SearchOpt", "best_command", "replan_command"]
