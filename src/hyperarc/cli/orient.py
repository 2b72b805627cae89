"""CLI: `hyperarc orient` — the shortest sensorless plan that orients a polygonal part.

By parallel-jaw squeezes or push-grasps (Goldberg 1993, seed section V; the planner is
`hyperarc.manipulation.grasp`) or by fences on a conveyor (exactly `hyperarc feeder`).
"""

from __future__ import annotations

import math
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import (
    JsonOpt,
    print_json,
)
from hyperarc.errors import InputError
from hyperarc.sensorless.angles import ORIENT_RADIAN_KEYS, json_degrees, with_radian_keys

if TYPE_CHECKING:
    from hyperarc.manipulation import grasp as sq
    from hyperarc.manipulation.geometry import Part


class OrientBy(StrEnum):
    squeeze = "squeeze"
    push_grasp = "push-grasp"
    fence = "fence"


def orient_report(part: Part, by: str, plan: sq.OrientingPlan) -> dict[str, Any]:
    from hyperarc.manipulation import grasp as sq

    reference = sq.goldberg_plan(sq.action_function(part, by))
    angles, total = [], 0.0
    for r in plan.rotations:
        total = (total + r) % (2 * math.pi)
        angles.append(total)
    # Angles in radians, as in every JSON output; each has a rounded `_deg` companion.
    return {
        "by": by,
        "plan_length": plan.length,
        "rotations": list(plan.rotations),
        "rotations_deg": [json_degrees(r) for r in plan.rotations],
        "gripper_angles": angles,
        "gripper_angles_deg": [json_degrees(a) for a in angles],
        "final_orientation": plan.final_orientation,
        "final_orientation_deg": json_degrees(plan.final_orientation),
        "symmetry_period": plan.period,
        "symmetry_period_deg": json_degrees(plan.period),
        "code_sets": [sorted(c) for c in plan.code_sets],
        "goldberg_length": None if reference is None else reference.length,
    }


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
    from hyperarc.fileio.output import ensure_directory, write_with
    from hyperarc.manipulation import grasp as sq
    from hyperarc.readwrite.part_file import load_part

    if by is OrientBy.fence:
        _orient_by_fence(part_file, as_json, draw)
        return
    part = load_part(part_file)
    folder = ensure_directory(draw) if draw is not None else None
    try:
        plan = sq.orienting_plan(part, by.value)
    except ValueError as exc:
        raise InputError(str(part_file), None, str(exc)) from exc
    report = {"part": part.name, **orient_report(part, by.value, plan)}
    if folder is not None:
        from hyperarc.drawing import grasp as graspdraw

        target = folder / f"squeeze_plan_{by.value}.png"
        write_with(target, lambda p: graspdraw.draw_squeeze_plan(part, plan, p))
        report["drawings"] = [str(target)]
    if as_json:
        print_json(with_radian_keys(report, ORIENT_RADIAN_KEYS))
        return
    typer.echo(
        f"{part.name}: {plan.length} {by.value} action(s) orient the part up to a symmetry of "
        f"{math.degrees(plan.period):g} deg (Goldberg's algorithm: {report['goldberg_length']})"
    )
    for k, (rot, ang) in enumerate(zip(plan.rotations, report["gripper_angles"], strict=True)):
        typer.echo(
            f"  {k + 1}. turn the gripper by {math.degrees(rot):7.2f} deg "
            f"(to {math.degrees(ang):7.2f} deg), {by.value}"
        )
    typer.echo(
        f"final orientation: {math.degrees(plan.final_orientation):.2f} deg (part vs gripper)"
    )
    for path in report.get("drawings", []):
        typer.echo(f"wrote {path}")


def _orient_by_fence(part_file: Path, as_json: bool, draw: Path | None) -> None:
    """Delegate to the fence-feeder design of issue 4: exactly `hyperarc feeder PART.yaml`."""
    from hyperarc.cli.feeder import feeder_command

    feeder_command(part_file=part_file, as_json=as_json, draw=draw)


__all__ = ["OrientBy", "orient_command", "orient_report"]
