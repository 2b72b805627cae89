"""CLI: `hyperarc orient` — the shortest sensorless plan that orients a polygonal part.

By parallel-jaw squeezes or push-grasps (Goldberg 1993, seed section V) or by fences on a
conveyor (exactly `hyperarc feeder`): one library call,
`hyperarc.sensorless.orienting.orient_part`, whose report this module prints.
"""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import JsonOpt, print_report, terminal_progress
from hyperarc.errors import InputError


class OrientBy(StrEnum):
    squeeze = "squeeze"
    push_grasp = "push-grasp"
    fence = "fence"


@app.command("orient")
def orient_command(
    part_file: Annotated[Path, typer.Argument(metavar="PART.yaml", help="Part file.")],
    by: Annotated[OrientBy, typer.Option("--by", help="Operation family.")] = OrientBy.squeeze,
    as_json: JsonOpt = False,
    draw: Annotated[
        Path | None, typer.Option("--draw", help="Folder for the plan picture.")
    ] = None,
) -> None:
    """Shortest sensorless plan orienting a polygonal part (Goldberg 1993; seed section V)."""
    from hyperarc.readwrite.part_file import load_part
    from hyperarc.sensorless.orienting import orient_part

    part = load_part(part_file)
    label = f"orienting by {by.value}: nodes expanded"
    try:
        with terminal_progress(label, enabled=not as_json) as progress:
            report = orient_part(part, by.value, draw=draw, progress=progress)
    except ValueError as exc:  # no plan: named with the part's file
        if isinstance(exc, InputError):
            raise
        raise InputError(str(part_file), None, str(exc)) from exc
    print_report(report, as_json)


__all__ = ["OrientBy", "orient_command"]
