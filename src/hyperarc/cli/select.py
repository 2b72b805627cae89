"""`hyperarc best` and `hyperarc replan`: the cheapest plans under a cost (seed section II).

The library reads and decides (`hyperarc.assembling.best_product_plans`) and writes the text
(`Selection.text`); this module parses and prints.
"""

from __future__ import annotations

from typing import Any

import typer

from hyperarc.cli.common import EXIT_NOTHING_FOUND, Displays, print_report, reading
from hyperarc.cli.options import REQUIRED, Opt, Parsed, command
from hyperarc.terminal import generation_progress

#: What `best` and `replan` both take after their own options.
SEARCH = "cost k search as_json contacts max_nodes time_limit full_names"
STATE = Opt(str, REQUIRED, "Subassemblies on hand, e.g. 'FP,M,A,B' (parts of one joined by +).")


@command("best", f"file {SEARCH} reversible_only accuracy")
def best_command(args: Parsed) -> None:
    """The cheapest plan (or the k cheapest) with its cost per operation (exit 1 if none)."""
    _choose(args, reversible_only=args.reversible_only)


@command("replan", f"file state {SEARCH} accuracy", state=STATE)
def replan_command(args: Parsed) -> None:
    """The cheapest plan to finish the product from the subassemblies on hand (exit 1 if
    none: the reason names the loose parts and the subassemblies no split gets past)."""
    _choose(args, state=args.state)


def _choose(args: Parsed, **options: Any) -> None:
    """Make the one library call (`best_product_plans`) and print its report."""
    from hyperarc.assembling import best_product_plans

    # No progress line under --json (scripts read the one JSON document).
    with Displays(enabled=not args.as_json) as shown:
        selection = best_product_plans(
            args.file,
            args.cost,
            progress=shown.later(generation_progress),
            **reading(args.file, args.contacts, as_json=args.as_json),
            **args.pick("k search max_nodes time_limit accuracy"),
            **options,
        )
    print_report(selection, args.as_json, source=str(args.file), full_names=args.full_names)
    if not selection.plans:  # nothing found: said above; the status says it (cli docstring)
        raise typer.Exit(EXIT_NOTHING_FOUND)


__all__ = ["best_command", "replan_command"]
