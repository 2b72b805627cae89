"""CLI: `hyperarc simulate` — verify a fence map and a feeder design by simulation.

Designs the feeder as `hyperarc feeder` does (same defaults), then runs the Monte Carlo checks of
`hyperarc.manipulation.fences.verify`: one fence (the design's first, or ``--push-angle``) on random
inputs and supports, and the whole feeder. Exit status 0 when every sample lies inside its
predicted band, 1 when some do not (the report names them), 2 for bad input.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import JsonOpt, print_json, terminal_progress
from hyperarc.cli.feeder import AnglesOpt, FenceLengthOpt, IdealOpt, PartFileArg, ToleranceOpt
from hyperarc.cli.parallel import (
    DashboardOpt,
    SchedulerOpt,
    VerboseOpt,
    WorkersOpt,
    check_dask_options,
    optional_dask_client,
)
from hyperarc.errors import InputError
from hyperarc.limits import MAX_SAMPLES

if TYPE_CHECKING:
    from hyperarc.manipulation.fences import Conveyor, Fence
    from hyperarc.manipulation.fences.feeder import FeederDesign
    from hyperarc.manipulation.fences.verify import Containment
    from hyperarc.manipulation.geometry import Part


@dataclass(frozen=True)
class _Run:
    """What one `simulate` run checked and found (the JSON record and the report read it)."""

    part: Part
    seed: int
    length: float | None
    conveyor: Conveyor
    fence: Fence
    design: FeederDesign | None
    no_design: str  # why there is no design ("" when there is one)
    one: Containment
    whole: Containment | None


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
    angles: AnglesOpt = 180,
    tolerance: ToleranceOpt = 5.0,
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
    as_json: JsonOpt = False,
    scheduler: SchedulerOpt = None,
    workers: WorkersOpt = None,
    dashboard: DashboardOpt = False,
    verbose: VerboseOpt = False,
) -> None:
    """Check a fence's configuration map and the designed feeder by quasi-static simulation."""
    from hyperarc.readwrite.part_file import load_part
    from hyperarc.sensorless.angles import with_radian_keys
    from hyperarc.sensorless.feeder import fence_length_of, push_angle_of

    check_dask_options(scheduler, workers)
    part = load_part(part_file)
    _check_run_options(samples, seed, step, angles, tolerance)
    # Checked frictionless here; design_feeder checks it again at the friction angle.
    length = fence_length_of(part, fence_length, ideal)
    if draw is not None:
        _check_picture_target(draw)
    conveyor = _conveyor(friction_angle)
    psi = None if push_angle is None else push_angle_of(push_angle, conveyor)
    design, no_design = _design(part, conveyor, length, angles, tolerance)
    fence = _checked_fence(psi, design, conveyor, length)
    # Seeded chunks: the same counts here, on one Dask worker or on many.
    with optional_dask_client(scheduler, workers, dashboard=dashboard, verbose=verbose) as client:
        one, whole = _simulate(
            part, fence, conveyor, design, samples, seed, step * part.radius, client
        )
    run = _Run(part, seed, length, conveyor, fence, design, no_design, one, whole)
    drawing = draw if design is not None else None
    if drawing is not None and design is not None:
        _draw(drawing, part, design)
    if as_json:
        print_json(with_radian_keys(_record(run, drawing)))
    else:
        _print(run, drawing)
    if one.outside > 0 or (whole is not None and whole.outside > 0):
        raise typer.Exit(1)


def _check_run_options(samples: int, seed: int, step: float, angles: int, tolerance: float) -> None:
    """The sampling and design options, checked before any work (in this order)."""
    if not 1 <= samples <= MAX_SAMPLES:
        raise InputError("--samples", None, f"expected 1..{MAX_SAMPLES}, got {samples}")
    if seed < 0:
        raise InputError("--seed", None, f"expected a non-negative integer, got {seed}")
    if not (math.isfinite(step) and 0 < step <= 0.2):
        raise InputError("--step", None, f"expected a step in (0, 0.2] part radii, got {step}")
    from hyperarc.manipulation.fences.feeder import check_candidate_angles

    check_candidate_angles(angles)
    if not (math.isfinite(tolerance) and 0 < tolerance < 360):
        raise InputError("--tolerance", None, f"expected degrees in (0, 360), got {tolerance}")


def _check_picture_target(draw: Path) -> None:
    """--draw: a picture suffix, in a folder that exists (before the simulation, not after)."""
    if draw.suffix.lower() not in (".png", ".svg", ".pdf"):
        raise InputError("--draw", None, "expected a picture file name ending .png, .svg or .pdf")
    folder = draw.parent if str(draw.parent) else Path(".")
    if not folder.is_dir():
        raise InputError(str(draw), None, f"output folder '{folder}' does not exist")


def _conveyor(friction_angle: float) -> Conveyor:
    """The default belt with the fence friction angle (degrees) of --friction-angle."""
    from hyperarc.manipulation.fences import Conveyor

    if not math.isfinite(friction_angle):
        raise InputError("--friction-angle", None, f"expected degrees, got {friction_angle}")
    conveyor = Conveyor(friction_angle=math.radians(friction_angle))
    conveyor.check({"friction_angle": "--friction-angle"})
    return conveyor


def _design(
    part: Part, conveyor: Conveyor, length: float | None, angles: int, tolerance: float
) -> tuple[FeederDesign | None, str]:
    """The feeder `hyperarc feeder` would design, or None and the reason there is none."""
    from hyperarc.manipulation.fences.feeder import NoDesign, design_feeder

    try:
        design = design_feeder(
            part,
            conveyor,
            fence_length=length,
            angles=angles,
            tolerance=math.radians(tolerance),
        )
    except NoDesign as exc:
        return None, str(exc)
    return design, ""


def _checked_fence(
    psi: float | None, design: FeederDesign | None, conveyor: Conveyor, length: float | None
) -> Fence:
    """The one fence checked alone: --push-angle, else the design's first, else a middle one."""
    from hyperarc.manipulation.fences import Fence

    if psi is not None:
        return Fence(psi, conveyor.side(psi), length)
    if design is not None and design.fences:
        return design.fences[0]
    return Fence(conveyor.push_angle("left", sum(conveyor.delta_limits) / 2), "left", length)


def _simulate(
    part: Part,
    fence: Fence,
    conveyor: Conveyor,
    design: FeederDesign | None,
    samples: int,
    seed: int,
    step_length: float,
    client: Any,
) -> tuple[Containment, Containment | None]:
    """The Monte Carlo checks: the one fence (seed), then the whole feeder (seed + 1)."""
    from hyperarc.montecarlo import check_feeder_chunked, check_fence_chunked

    with terminal_progress(f"simulating one fence: chunks of {samples} samples") as progress:
        one = check_fence_chunked(
            part,
            fence,
            conveyor,
            samples=samples,
            seed=seed,
            step=step_length,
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
                client=client,
                progress=bar,
            )
    return one, whole


def _draw(draw: Path, part: Part, design: FeederDesign) -> None:
    """The feeder layout with simulated parts (refused when no fence is needed)."""
    if not design.fences:
        raise InputError(
            "--draw", None, "the part is aligned by its symmetry alone: no fence to draw"
        )
    from hyperarc.drawing.feeder import draw_feeder

    draw_feeder(
        draw, part, design.fences, design.conveyor, final_orientation=design.final_orientation
    )


def _record(run: _Run, drawing: Path | None) -> dict[str, Any]:
    """`simulate --json`: the run's totals, the one-fence check and the feeder check."""
    from hyperarc.manipulation.fences.verify import DEFAULT_TOLERANCE

    out: dict[str, Any] = {
        "part": run.part.name,
        "seed": run.seed,
        "fence_length": run.length,
        "friction_angle": run.conveyor.friction_angle,
        "tolerance_rad": DEFAULT_TOLERANCE,
        "samples": run.one.samples + (run.whole.samples if run.whole else 0),
        "inside": run.one.inside + (run.whole.inside if run.whole else 0),
        "outside": run.one.outside + (run.whole.outside if run.whole else 0),
        "fence": {**run.fence.as_dict(), **run.one.as_dict()},
        "feeder": None,
    }
    if run.whole is not None and run.design is not None:
        out["feeder"] = {
            "fences": [f.as_dict() for f in run.design.fences],
            "final_orientation": list(run.design.final_orientation),
            **run.whole.as_dict(),
        }
    else:
        out["no_design"] = run.no_design
    if drawing is not None:
        out["drawing"] = str(drawing)
    return out


def _print(run: _Run, drawing: Path | None) -> None:
    """The human-readable report: one line per check, one per sample outside its band."""
    fence, one, whole, design = run.fence, run.one, run.whole, run.design
    length = "ideal" if run.length is None else f"{run.length:.4g}"
    typer.echo(
        f"part {run.part.name}: simulated with random supports (seed {run.seed}), "
        f"fence length {length}"
    )
    typer.echo(
        _counts(
            f"one fence ({fence.side}, push angle {math.degrees(fence.push_angle):.2f} deg)", one
        )
    )
    if whole is not None and design is not None:
        lo, hi = (math.degrees(v) for v in design.final_orientation)
        typer.echo(
            _counts(f"feeder ({len(design.fences)} fences, final [{lo:.2f}, {hi:.2f}] deg)", whole)
        )
    else:
        typer.echo(f"feeder: not checked ({run.no_design})")
    for result in (one, whole):
        for miss in result.misses if result else ():
            typer.echo(
                f"  outside: sample {miss.sample} stage {miss.stage} theta0 {miss.theta0:.6f} "
                f"-> {miss.outcome:.6f}, band [{miss.band[0]:.6f}, {miss.band[1]:.6f}], "
                f"off by {miss.excess:.3g} rad"
            )
    if drawing is not None:
        typer.echo(f"wrote {drawing}")


__all__ = ["simulate_command"]
