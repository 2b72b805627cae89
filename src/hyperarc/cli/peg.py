"""CLI: `hyperarc peg` (peg-insertion configuration map).

`peg` prints the rectangularised map of one compliant move (seed section V, Figs. 8-9) and, with
``--plan``, the shortest sequence of moves found by the configuration-map search.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import (
    JsonOpt,
    print_json,
    terminal_progress,
)
from hyperarc.errors import InputError, ParameterError
from hyperarc.sensorless.angles import PEG_RADIAN_KEYS, json_degrees, with_radian_keys

if TYPE_CHECKING:
    from hyperarc.manipulation import peg as pegmod

_FLAG_OF_FIELD = {
    "width": "--width",
    "hole": "--hole",
    "depth": "--depth",
    "chamfer": "--chamfer",
    "mu": "--mu",
    "span": "--span",
    "cone": "--cone",
    "direction": "--direction",
    "height": "--height",
}


# The library's parameters (`PegSetup`, `CompliantMove`) as this command's flags.
_FLAG_OF_PARAMETER = {
    "peg_width": "--width",
    "hole_width": "--hole",
    "hole_depth": "--depth",
    "chamfer": "--chamfer",
    "mu": "--mu",
    "half_span": "--span",
    "cone": "--cone",
    "direction": "--direction",
    "start_height": "--height",
}


def _check_finite(**values: float) -> None:
    for name, value in values.items():
        if not math.isfinite(value):
            raise InputError(_FLAG_OF_FIELD[name], None, f"expected a finite number, got {value}")


def _rounded(x: float) -> float:
    """A length in the JSON: band ends are found by bisection to 1e-9, so digits past 1e-8
    are noise (0.250000001 beside an inserted band ending at 0.25)."""
    return round(float(x), 8)


def peg_report(
    setup: pegmod.PegSetup, move: pegmod.CompliantMove, symbolic: pegmod.PegMap
) -> dict[str, Any]:
    """The JSON object of `hyperarc peg` (keys as the issue spells them, plus context)."""
    from hyperarc.manipulation import peg as pegmod

    return {
        "setup": {
            "peg_width": setup.peg_width,
            "hole_width": setup.hole_width,
            "hole_depth": setup.hole_depth,
            "chamfer": setup.chamfer,
            "mu": setup.mu,
            "half_span": setup.half_span,
            "clearance": setup.clearance,
        },
        "move": {
            "direction": move.direction,
            "direction_deg": json_degrees(move.direction),
            "cone": move.cone,
            "cone_deg": json_degrees(move.cone),
            "start_height": move.start_height,
        },
        "input_bands": [
            {
                "interval": [_rounded(x) for x in pegmod.ends(b)],
                "label": f"A{k + 1}",
                "code": symbolic.code(b),
                "outputs": [x for x in pegmod.LABELS if x in symbolic.codes(b)],
            }
            for k, b in enumerate(symbolic.inputs)
        ],
        "output_bands": [
            {"interval": [_rounded(x) for x in pegmod.ends(b)], "label": b.label}
            for b in symbolic.outputs
        ],
    }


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
    from hyperarc.fileio.output import ensure_directory, write_with
    from hyperarc.manipulation import peg as pegmod

    _check_finite(
        width=width, hole=hole, depth=depth, chamfer=chamfer, mu=mu, cone=cone,
        direction=direction, height=height, span=span,
    )  # fmt: skip
    try:
        setup = pegmod.PegSetup(width, hole, depth, chamfer, mu, span)
        move = pegmod.CompliantMove(math.radians(direction), math.radians(cone), height)
    except ParameterError as exc:
        raise InputError(_FLAG_OF_PARAMETER[exc.parameter or ""], None, exc.message) from exc
    folder = ensure_directory(draw) if draw is not None else None
    symbolic = pegmod.peg_map(setup, move)
    report = peg_report(setup, move, symbolic)
    found: pegmod.InsertionPlan | None = None
    if plan:
        candidates = pegmod.candidate_moves(
            [-40, -30, -20, -10, 0, 10, 20, 30, 40], [0.5, 1.0, height], move.cone
        )
        with terminal_progress("peg plan: building the candidates' maps") as progress:
            found = pegmod.plan_insertion(setup, candidates, max_moves=3, progress=progress)
        report["plan"] = {
            "moves": [
                {"direction": m.direction, "direction_deg": json_degrees(m.direction),
                 "start_height": m.start_height}
                for m in found.moves
            ],
            "inserted_from": [[_rounded(a), _rounded(b)] for a, b in found.inserted_from],
            "covers_workspace": found.covered >= 2 * span - 1e-6,
        }  # fmt: skip
    if folder is not None:
        from hyperarc.drawing import peg as pegdraw

        write_with(folder / "peg_cspace.png", lambda p: pegdraw.draw_cspace(setup, move, p))
        write_with(folder / "peg_map.png", lambda p: pegdraw.draw_map(setup, move, symbolic, p))
        report["drawings"] = [str(folder / "peg_cspace.png"), str(folder / "peg_map.png")]
    if as_json:
        print_json(with_radian_keys(report, PEG_RADIAN_KEYS))
        return
    typer.echo(
        f"peg w={width:g} in hole W={hole:g} (clearance {setup.clearance:g}, chamfer {chamfer:g}),"
        f" mu={mu:g}; move {direction:g} deg +- {cone:g} deg from z0={height:g}"
    )
    typer.echo("output bands:")
    for b in report["output_bands"]:
        typer.echo(f"  {b['label']:<13} [{b['interval'][0]:+.4f}, {b['interval'][1]:+.4f}]")
    typer.echo("input bands:")
    for b in report["input_bands"]:
        lo, hi = b["interval"]
        typer.echo(f"  {b['label']:<4} [{lo:+.4f}, {hi:+.4f}] -> {', '.join(b['outputs'])}")
    if found is not None:
        steps = ", ".join(
            f"{math.degrees(m.direction):+.0f} deg from z0={m.start_height:g}" for m in found.moves
        )
        ranges = ", ".join(f"[{a:+.3f}, {b:+.3f}]" for a, b in found.inserted_from) or "nowhere"
        typer.echo(f"plan ({len(found.moves)} moves): {steps}; inserts from {ranges}")
    for path in report.get("drawings", []):
        typer.echo(f"wrote {path}")


__all__ = ["peg_command", "peg_report"]
