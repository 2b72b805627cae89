"""`hyperarc repair`: Replace-Part on a product file (seed section III, Fig. 2; section IV).

The library decides (`hyperarc.repair.plan.repair_report`); this module parses and prints.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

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
    generation_progress,
    open_product,
    print_report,
    terminal_stages,
)
from hyperarc.repair.limits import DEFAULT_LIMIT, DEFAULT_MAX_STATES


@app.command("repair")
def repair(
    file: FileArg,
    replace: Annotated[
        str, typer.Option("--replace", help="Defective part(s) to replace: PART[,PART...].")
    ],
    spares: Annotated[
        str | None,
        typer.Option("--spares", help="Parts with new spares at hand besides the targets."),
    ] = None,
    limit: Annotated[
        int, typer.Option("--limit", help="Sequences to list (0: counts only).")
    ] = DEFAULT_LIMIT,
    best: Annotated[
        bool, typer.Option("--best", help="List only the best sequence under the cost.")
    ] = False,
    as_json: JsonOpt = False,
    draw: Annotated[
        Path | None,
        typer.Option("--draw", help="Folder for pictures of the first listed sequence's trees."),
    ] = None,
    cost: CostOpt = "operations",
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

    check_picture_options(name, fmt)  # before the work
    assembly = open_product(file, contacts, as_json=as_json)
    # One line per phase on a terminal (generation, count, listing or best search); none
    # under --json.
    with (
        generation_progress(enabled=not as_json) as generating,
        terminal_stages("repair", enabled=not as_json) as stages,
    ):
        report = repair_report(
            assembly,
            replace,
            spares=spares,
            cost=cost,
            direction_change=direction_change,
            best=best,
            limit=limit,
            disassembly=disassembly,
            max_states=max_states,
            max_nodes=max_nodes,
            generation_progress=generating,
            stages=stages,
            accuracy=accuracy,
        )
        drawings = None
        if draw is not None:  # Graphviz takes seconds on a large tree: its own stage line
            from hyperarc.drawing.repair import draw_report

            drawn = None if stages is None else stages("drawing the trees")
            drawings = draw_report(report, draw, prefix=name, fmt=fmt, progress=drawn)
    document = report.as_dict(drawings) if as_json else None
    print_report(report, as_json, document, full_names=full_names, drawings=drawings)
    if not report.found:  # a failed search: said why, now exit 1
        raise typer.Exit(EXIT_NOTHING_FOUND)


__all__ = ["repair"]
