"""`hyperarc repair`: Replace-Part on a product file (seed section III, Fig. 2; section IV).

The library decides (`hyperarc.repair.plan.repair_report`); this module parses and prints.
"""

from __future__ import annotations

from contextlib import nullcontext
from pathlib import Path
from typing import Annotated

import typer

from hyperarc.cli.app import app
from hyperarc.cli.assembly import ContactsOpt, MaxNodesOpt
from hyperarc.cli.common import (
    EXIT_NOTHING_FOUND,
    AccuracyOpt,
    FullNamesOpt,
    JsonOpt,
    generation_progress,
    open_product,
    print_json,
    terminal_stages,
)
from hyperarc.plans.cost_names import cost_help
from hyperarc.repair.limits import DEFAULT_MAX_STATES

DEFAULT_LIMIT = 10


@app.command("repair")
def repair(
    file: Annotated[
        Path,
        typer.Argument(help="Product: native YAML/JSON file, blocking-graph folder or CAD model."),
    ],
    replace: Annotated[
        str, typer.Option("--replace", help="Defective part(s) to replace: PART[,PART...].")
    ],
    spares: Annotated[
        str | None,
        typer.Option("--spares", help="Parts with new spares at hand besides the targets."),
    ] = None,
    limit: Annotated[
        int | None,
        typer.Option(
            "--limit", help=f"Sequences to list (default {DEFAULT_LIMIT}; 0: counts only)."
        ),
    ] = None,
    best: Annotated[
        bool, typer.Option("--best", help="List only the best sequence under the cost.")
    ] = False,
    as_json: JsonOpt = False,
    draw: Annotated[
        Path | None,
        typer.Option("--draw", help="Folder for pictures of the first listed sequence's trees."),
    ] = None,
    cost: Annotated[str, typer.Option("--cost", help=cost_help("Cost: "))] = "operations",
    direction_change: Annotated[
        float,
        typer.Option("--direction-change", help="Extra cost per change of direction."),
    ] = 0.0,
    accuracy: AccuracyOpt = None,
    name: Annotated[str, typer.Option("--name", help="File-name prefix of the pictures.")] = (
        "repair"
    ),
    fmt: Annotated[str, typer.Option("--format", help="Picture format: png | svg | pdf.")] = "png",
    disassembly: Annotated[
        str | None,
        typer.Option(
            "--disassembly",
            help="Fix the disassembly tree (seed list syntax) and plan the reassembly after it.",
        ),
    ] = None,
    max_states: Annotated[
        int,
        typer.Option("--max-states", help="Memory guard of the exact count and of --best."),
    ] = DEFAULT_MAX_STATES,
    contacts: ContactsOpt = None,
    max_nodes: MaxNodesOpt = None,
    full_names: FullNamesOpt = False,
) -> None:
    """Plan the replacement of defective parts: disassembly, swap, reassembly (seed Fig. 2)."""
    from hyperarc.drawing.repair import check_picture_options
    from hyperarc.repair.plan import repair_report

    check_picture_options(name, fmt)
    assembly = open_product(file, contacts)
    # One line per phase on a terminal (generation, count, listing or best search); none
    # under --json.
    with (
        nullcontext() if as_json else generation_progress() as generating,
        terminal_stages("repair", enabled=not as_json) as stages,
    ):
        report = repair_report(
            assembly,
            replace,
            spares=spares,
            cost=cost,
            direction_change=direction_change,
            best=best,
            limit=DEFAULT_LIMIT if limit is None else limit,
            disassembly=disassembly,
            max_states=max_states,
            max_nodes=max_nodes,
            generation_progress=generating,
            stages=stages,
            accuracy=accuracy,
        )
    drawings = None
    if draw is not None:
        from hyperarc.drawing.repair import draw_sequence

        first = report.sequences[0][0] if report.sequences else None
        drawn = (
            []
            if first is None
            else draw_sequence(report.problem, first, draw, prefix=name, fmt=fmt)
        )
        drawings = [str(p) for p in drawn]
    if as_json:
        print_json(report.as_dict(drawings))
    else:
        typer.echo(report.text(full_names=full_names, drawings=drawings))
    if not report.found:  # a failed search: said why, now exit 1
        raise typer.Exit(EXIT_NOTHING_FOUND)


__all__ = ["DEFAULT_LIMIT", "repair"]
