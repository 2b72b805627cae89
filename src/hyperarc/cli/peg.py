"""CLI: `hyperarc peg` (peg-insertion configuration map).

`peg` prints the rectangularised map of one compliant move (seed section V, Figs. 8-9) and, with
``--plan``, the shortest sequence of moves found by the configuration-map search: one library
call, `hyperarc.sensorless.peg.peg_map_report`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import JsonOpt, print_report, terminal_progress


@app.command("peg")
def peg_command(
    width: Annotated[float, typer.Option("--width", help="Peg width w.")] = 1.0,
    hole: Annotated[float, typer.Option("--hole", help="Hole width W (> w).")] = 1.5,
    depth: Annotated[float, typer.Option("--depth", help="Hole depth D.")] = 1.0,
    chamfer: Annotated[float, typer.Option("--chamfer", help="45-degree chamfer size.")] = 0.25,
    mu: Annotated[float, typer.Option("--mu", help="Friction coefficient peg/surface.")] = 0.3,
    cone: Annotated[
        float, typer.Option("--cone", help="Velocity-cone half-angle, DEGREES.")
    ] = 10.0,
    direction: Annotated[
        float,
        typer.Option(
            "--direction", help="Commanded direction from straight down, DEGREES (+: +x)."
        ),
    ] = 0.0,
    height: Annotated[float, typer.Option("--height", help="Start height z0.")] = 1.5,
    span: Annotated[float, typer.Option("--span", help="Walls at x = +-span (C-space).")] = 3.0,
    plan: Annotated[
        bool, typer.Option("--plan", help="Also search for the shortest inserting sequence.")
    ] = False,
    as_json: JsonOpt = False,
    draw: Annotated[
        Path | None, typer.Option("--draw", help="Folder for the Fig. 8 / Fig. 9 pictures.")
    ] = None,
) -> None:
    """Configuration map of a compliant peg-insertion move (seed figures 8 and 9)."""
    from hyperarc.sensorless.peg import peg_map_report

    label = "peg plan: building the candidates' maps"
    with terminal_progress(label, enabled=plan and not as_json) as progress:
        report = peg_map_report(
            width=width, hole=hole, depth=depth, chamfer=chamfer, mu=mu, cone=cone,
            direction=direction, height=height, span=span, plan=plan, draw=draw,
            progress=progress,
        )  # fmt: skip
    print_report(report, as_json)


__all__ = ["peg_command"]
