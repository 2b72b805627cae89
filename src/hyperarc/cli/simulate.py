"""CLI: `hyperarc simulate` — verify a fence map and a feeder design by simulation.

Designs the feeder as `hyperarc feeder` does (same defaults), then runs the Monte Carlo checks of
`hyperarc.manipulation.fences.verify`: one fence (the design's first, or ``--push-angle``) on random
inputs and supports, and the whole feeder. Exit status 0 when every sample lies inside its
predicted band, 1 when some do not (the report names them), 2 for bad input.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from hyperarc.cli.app import app
from hyperarc.cli.batch import (
    SchedulerOpt,
    WorkersOpt,
    check_dask_options,
    optional_dask_client,
)
from hyperarc.cli.common import terminal_progress
from hyperarc.cli.feeder import (
    DEFAULT_LENGTH_RADII,
    FenceLengthOpt,
    IdealOpt,
    PartFileArg,
    check_candidate_angles,
    push_angle_option,
)
from hyperarc.errors import InputError

if TYPE_CHECKING:
    from hyperarc.manipulation.fences.verify import Containment

MAX_SAMPLES = 1_000_000


def _counts(label: str, result: Containment) -> str:
    text = f"{label}: {result.samples} samples, {result.inside} inside, {result.outside} outside"
    if result.excluded:
        text += f", {result.excluded} excluded (next to an unstable orientation)"
    return text


@app.command("simulate")
def simulate_command(
    part_file: PartFileArg,
    samples: Annotated[
        int, typer.Option("--samples", help="Monte Carlo samples per check.")
    ] = 1000,
    seed: Annotated[int, typer.Option("--seed", help="Random seed (inputs and supports).")] = 0,
    fence_length: FenceLengthOpt = None,
    ideal: IdealOpt = False,
    angles: Annotated[
        int, typer.Option("--angles", help="Candidate push angles for the design.")
    ] = 180,
    tolerance: Annotated[
        float, typer.Option("--tolerance", help="Widest final band of the design, degrees.")
    ] = 5.0,
    push_angle: Annotated[
        float | None,
        typer.Option(
            "--push-angle", help="Push angle of the one-fence check, degrees (default: fence 1)."
        ),
    ] = None,
    step: Annotated[
        float, typer.Option("--step", help="Integration step, in part radii of push distance.")
    ] = 0.02,
    friction_angle: Annotated[
        float,
        typer.Option(
            "--friction-angle",
            help="Fence friction angle, deg: limits the design's fences and is simulated.",
        ),
    ] = 0.0,
    draw: Annotated[
        Path | None,
        typer.Option("--draw", metavar="FILE.png", help="Draw the feeder with simulated parts."),
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
    scheduler: SchedulerOpt = None,
    workers: WorkersOpt = None,
) -> None:
    """Check a fence's configuration map and the designed feeder by quasi-static simulation."""
    from hyperarc.manipulation.fences import Conveyor, Fence
    from hyperarc.manipulation.fences.feeder import NoDesign, check_fence_length, design_feeder
    from hyperarc.manipulation.fences.verify import DEFAULT_TOLERANCE
    from hyperarc.montecarlo import check_feeder_chunked, check_fence_chunked
    from hyperarc.readwrite.part_file import load_part

    check_dask_options(scheduler, workers)
    part = load_part(part_file)
    if not 1 <= samples <= MAX_SAMPLES:
        raise InputError("--samples", None, f"expected 1..{MAX_SAMPLES}, got {samples}")
    if seed < 0:
        raise InputError("--seed", None, f"expected a non-negative integer, got {seed}")
    if not (math.isfinite(step) and 0 < step <= 0.2):
        raise InputError("--step", None, f"expected a step in (0, 0.2] part radii, got {step}")
    check_candidate_angles(angles)
    if not (math.isfinite(tolerance) and 0 < tolerance < 360):
        raise InputError("--tolerance", None, f"expected degrees in (0, 360), got {tolerance}")
    if ideal:
        if fence_length is not None:
            raise InputError("--ideal", None, "uses infinitely long fences; drop --fence-length")
        length = None
    else:
        length = DEFAULT_LENGTH_RADII * part.radius if fence_length is None else fence_length
        check_fence_length(part, length, source="--fence-length")
    if draw is not None:
        if draw.suffix.lower() not in (".png", ".svg", ".pdf"):
            raise InputError(
                "--draw", None, "expected a picture file name ending .png, .svg or .pdf"
            )
        folder = draw.parent if str(draw.parent) else Path(".")
        if not folder.is_dir():  # fail before the simulation, not after it
            raise InputError(str(draw), None, f"output folder '{folder}' does not exist")
    if not math.isfinite(friction_angle):
        raise InputError("--friction-angle", None, f"expected degrees, got {friction_angle}")
    conveyor = Conveyor(friction_angle=math.radians(friction_angle))
    conveyor.check({"friction_angle": "--friction-angle"})
    mu = math.tan(conveyor.friction_angle)
    if push_angle is not None:
        psi = push_angle_option(push_angle, conveyor)
    step_length = step * part.radius
    try:
        design = design_feeder(
            part,
            conveyor,
            fence_length=length,
            angles=angles,
            tolerance=math.radians(tolerance),
        )
    except NoDesign as exc:
        design = None
        no_design = str(exc)
    if push_angle is not None:
        fence = Fence(psi, conveyor.side(psi), length)
    elif design is not None and design.fences:
        fence = design.fences[0]
    else:
        fence = Fence(conveyor.push_angle("left", sum(conveyor.delta_limits) / 2), "left", length)
    # Seeded chunks: the same counts here, on one Dask worker or on many.
    with optional_dask_client(scheduler, workers) as client:
        with terminal_progress(f"simulating one fence: chunks of {samples} samples") as progress:
            one = check_fence_chunked(
                part,
                fence,
                conveyor,
                samples=samples,
                seed=seed,
                step=step_length,
                fence_friction=mu,
                client=client,
                progress=progress,
            )
        whole = None
        if design is not None:
            with terminal_progress(f"simulating the feeder: chunks of {samples} samples") as bar:
                whole = check_feeder_chunked(
                    design,
                    samples=samples,
                    seed=seed + 1,
                    step=step_length,
                    fence_friction=mu,
                    client=client,
                    progress=bar,
                )
    if draw is not None and design is not None and not design.fences:
        raise InputError(
            "--draw", None, "the part is aligned by its symmetry alone: no fence to draw"
        )
    if draw is not None and design is not None:
        from hyperarc.drawing.feeder import draw_feeder

        draw_feeder(
            draw, part, design.fences, design.conveyor, final_orientation=design.final_orientation
        )
    failed = one.outside > 0 or (whole is not None and whole.outside > 0)
    if as_json:
        out: dict[str, Any] = {
            "part": part.name,
            "seed": seed,
            "fence_length": length,
            "friction_angle": conveyor.friction_angle,
            "tolerance_rad": DEFAULT_TOLERANCE,
            "samples": one.samples + (whole.samples if whole else 0),
            "inside": one.inside + (whole.inside if whole else 0),
            "outside": one.outside + (whole.outside if whole else 0),
            "fence": {**fence.as_dict(), **one.as_dict()},
            "feeder": None,
        }
        if whole is not None and design is not None:
            out["feeder"] = {
                "fences": [f.as_dict() for f in design.fences],
                "final_orientation": list(design.final_orientation),
                **whole.as_dict(),
            }
        else:
            out["no_design"] = no_design
        if draw is not None and design is not None:
            out["drawing"] = str(draw)
        typer.echo(json.dumps(out))
    else:
        side = fence.side
        typer.echo(
            f"part {part.name}: simulated with random supports (seed {seed}), "
            f"fence length {'ideal' if length is None else f'{length:.4g}'}"
        )
        typer.echo(
            _counts(f"one fence ({side}, push angle {math.degrees(fence.push_angle):.2f} deg)", one)
        )
        if whole is not None and design is not None:
            lo, hi = (math.degrees(v) for v in design.final_orientation)
            typer.echo(
                _counts(
                    f"feeder ({len(design.fences)} fences, final [{lo:.2f}, {hi:.2f}] deg)", whole
                )
            )
        else:
            typer.echo(f"feeder: not checked ({no_design})")
        for result in (one, whole):
            for miss in result.misses if result else ():
                typer.echo(
                    f"  outside: sample {miss.sample} stage {miss.stage} theta0 {miss.theta0:.6f} "
                    f"-> {miss.outcome:.6f}, band [{miss.band[0]:.6f}, {miss.band[1]:.6f}], "
                    f"off by {miss.excess:.3g} rad"
                )
        if draw is not None and design is not None:
            typer.echo(f"wrote {draw}")
    if failed:
        raise typer.Exit(1)
