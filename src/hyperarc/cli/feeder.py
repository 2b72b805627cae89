"""CLI: `hyperarc feeder` (fence parts-feeder design) and `hyperarc configmap` (one fence's map).

Angles on the command line are in degrees (labelled); the JSON output is in radians, with
``*_deg`` companions and ``*_rad`` twins of the radian keys that name no unit. Bad input — a
self-intersecting or degenerate polygon, a fence too short to ever rotate the part, impossible
angle limits — is one line on stderr and exit status 2, with no output file written.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import JsonOpt, print_json, with_radian_keys
from hyperarc.errors import InputError

if TYPE_CHECKING:
    from hyperarc.manipulation.fences import Conveyor, Fence, FenceMap
    from hyperarc.manipulation.fences.feeder import FeederDesign
    from hyperarc.manipulation.geometry import Part

_CONVEYOR_FLAGS = {
    "friction_angle": "--friction-angle",
    "min_fence_angle": "--min-angle",
    "max_fence_angle": "--max-angle",
}

DEFAULT_LENGTH_RADII = 10.0
# Candidate push angles accepted by --angles: one per 0.1 degree at most.
MAX_CANDIDATE_ANGLES = 3600

# Arguments and options shared by the part commands (feeder, configmap, simulate).
PartFileArg = Annotated[
    Path, typer.Argument(metavar="PART.yaml", help="Part file: vertices, optional center_of_mass.")
]
FenceLengthOpt = Annotated[
    float | None,
    typer.Option(
        "--fence-length",
        help=f"Contact length of every fence (default {DEFAULT_LENGTH_RADII:g} part radii).",
    ),
]
IdealOpt = Annotated[
    bool, typer.Option("--ideal", help="Infinitely long fences (ideal push function).")
]
# The design's options (feeder, simulate).
AnglesOpt = Annotated[
    int, typer.Option("--angles", help="Candidate push angles of the design (half per side).")
]
ToleranceOpt = Annotated[
    float, typer.Option("--tolerance", help="Widest final band of the design, degrees.")
]

# The conveyor's options (see `hyperarc.manipulation.fences.Conveyor`), in degrees.
MinAngleOpt = Annotated[
    float, typer.Option("--min-angle", help="Smallest |fence angle to the belt normal|, deg.")
]
MaxAngleOpt = Annotated[
    float, typer.Option("--max-angle", help="Largest |fence angle to the belt normal|, deg.")
]
FrictionAngleOpt = Annotated[
    float, typer.Option("--friction-angle", help="Fence friction angle, deg.")
]
BeltAngleOpt = Annotated[float, typer.Option("--belt-angle", help="Belt direction of motion, deg.")]


def push_angle_option(push_angle: float, conveyor: Conveyor) -> float:
    """--push-angle (degrees) as radians in [0, 2 pi), if the conveyor can use that fence."""
    if not math.isfinite(push_angle):
        raise InputError("--push-angle", None, f"expected degrees, got {push_angle}")
    psi = math.radians(math.fmod(push_angle, 360.0)) % (2 * math.pi)
    if not conveyor.usable(psi):
        low, high = conveyor.delta_limits
        back = math.degrees(conveyor.belt_angle + math.pi) % 360
        raise InputError(
            "--push-angle",
            None,
            f"{push_angle:g} deg is not a usable fence: the push must be {math.degrees(low):.3g}-"
            f"{math.degrees(high):.3g} deg either side of the reversed belt direction "
            f"({back:g} deg)",
        )
    return psi


def check_candidate_angles(angles: int) -> None:
    """--angles: at least one candidate per side, at most one per 0.1 degree."""
    if angles < 2:
        raise InputError("--angles", None, f"expected at least 2 (one per side), got {angles}")
    if angles > MAX_CANDIDATE_ANGLES:
        # Memory grows by about 0.1 MB per candidate.
        raise InputError(
            "--angles",
            None,
            f"expected at most {MAX_CANDIDATE_ANGLES} (one per 0.1 deg), got {angles}",
        )


def _conveyor(belt: float, friction: float, min_angle: float, max_angle: float) -> Conveyor:
    from hyperarc.manipulation.fences import Conveyor

    for flag, value in (
        ("--belt-angle", belt),
        ("--friction-angle", friction),
        ("--min-angle", min_angle),
        ("--max-angle", max_angle),
    ):
        if not math.isfinite(value):
            raise InputError(flag, None, f"expected a finite number of degrees, got {value}")
    conveyor = Conveyor(
        # Reduce whole turns in degrees first: radians of a huge angle lose the remainder.
        belt_angle=math.radians(math.fmod(belt, 360.0)),
        friction_angle=math.radians(friction),
        min_fence_angle=math.radians(min_angle),
        max_fence_angle=math.radians(max_angle),
    )
    conveyor.check(_CONVEYOR_FLAGS)
    return conveyor


def fence_length_option(
    part: Part, fence_length: float | None, ideal: bool, friction_angle: float = 0.0
) -> float | None:
    """--fence-length / --ideal: None for ideal fences, else the length given or the default
    (`DEFAULT_LENGTH_RADII` part radii), long enough to turn the part at that friction."""
    from hyperarc.manipulation.fences.feeder import check_fence_length

    if ideal:
        if fence_length is not None:
            raise InputError("--ideal", None, "uses infinitely long fences; drop --fence-length")
        return None
    length = DEFAULT_LENGTH_RADII * part.radius if fence_length is None else fence_length
    check_fence_length(part, length, "--fence-length", friction_angle)
    return length


def check_tolerance_option(tolerance: float) -> None:
    """--tolerance: the widest final band, in degrees."""
    if not (math.isfinite(tolerance) and 0 < tolerance < 360):
        raise InputError("--tolerance", None, f"expected degrees in (0, 360), got {tolerance}")


def _print_design(design: FeederDesign) -> None:
    part = design.part
    typer.echo(
        f"part {part.name}: {len(part.vertices)} vertices, hull {len(part.hull)}, "
        f"radius {part.radius:.4g}"
    )
    if part.symmetry_order > 1:
        typer.echo(
            f"  aligned up to its {part.symmetry_order}-fold symmetry "
            f"(period {math.degrees(part.period):.4g} deg)"
        )
    typer.echo(f"feeder: {len(design.fences)} fences")
    for k, f in enumerate(design.fences, 1):
        length = "ideal" if f.length is None else f"{f.length:.4g}"
        typer.echo(
            f"  {k}. {f.side:5s} side  push angle {math.degrees(f.push_angle):7.2f} deg  "
            f"length {length}"
        )
    lo, hi = design.final_orientation
    typer.echo(
        f"final orientation: [{math.degrees(lo):.3f}, {math.degrees(hi):.3f}] deg "
        f"(width {math.degrees(hi - lo):.3f} deg, tolerance {math.degrees(design.tolerance):g} deg)"
    )
    typer.echo(
        f"guaranteed for every initial orientation except {100 * design.excluded_fraction:.2g} % "
        f"next to the first fence's unstable orientations"
    )
    typer.echo(
        f"search: {len(design.search.nodes)} nodes, {design.search.expanded} expanded, "
        f"{design.seconds:.3f} s"
    )


def _draw(design: FeederDesign, folder: Path) -> list[str]:
    from hyperarc.drawing.feeder import feeder_pictures

    written = []
    for picture in feeder_pictures(design):
        target = folder / picture.file
        picture.draw(target)
        written.append(str(target))
    return written


@app.command("feeder")
def feeder_command(
    part_file: PartFileArg,
    fence_length: FenceLengthOpt = None,
    angles: AnglesOpt = 180,
    tolerance: ToleranceOpt = 5.0,
    ideal: IdealOpt = False,
    as_json: JsonOpt = False,
    draw: Annotated[
        Path | None, typer.Option("--draw", metavar="DIR", help="Write pictures into DIR.")
    ] = None,
    max_fences: Annotated[int, typer.Option("--max-fences", help="Longest sequence searched.")] = 8,
    min_angle: MinAngleOpt = 10.0,
    max_angle: MaxAngleOpt = 75.0,
    friction_angle: FrictionAngleOpt = 0.0,
    belt_angle: BeltAngleOpt = 0.0,
) -> None:
    """Design the shortest fence sequence aligning PART from any orientation (seed Figs. 11-12)."""
    from hyperarc.fileio.output import ensure_directory
    from hyperarc.manipulation.fences.feeder import design_feeder
    from hyperarc.readwrite.part_file import load_part

    part = load_part(part_file)
    conveyor = _conveyor(belt_angle, friction_angle, min_angle, max_angle)
    length = fence_length_option(part, fence_length, ideal, conveyor.friction_angle)
    check_candidate_angles(angles)
    check_tolerance_option(tolerance)
    if max_fences < 1:
        raise InputError("--max-fences", None, f"expected at least 1, got {max_fences}")
    if draw is not None and draw.exists() and not draw.is_dir():
        raise InputError(str(draw), None, "expected a folder for the drawings, found a file")
    design = design_feeder(
        part,
        conveyor,
        fence_length=length,
        angles=angles,
        tolerance=math.radians(tolerance),
        max_fences=max_fences,
    )
    # The folder is made only once there is a design to draw (no empty folder on failure).
    folder = ensure_directory(draw) if draw is not None else None
    written = _draw(design, folder) if folder is not None else []
    if as_json:
        out = with_radian_keys(design.as_dict())
        out["drawings"] = written
        print_json(out)
        return
    _print_design(design)
    for w in written:
        typer.echo(f"wrote {w}")


def _configmap_record(
    name: str, push_angle: float, fence: Fence, fmap: FenceMap, out: Path | None
) -> dict[str, object]:
    """`configmap --json`: the fence and its map's labelled bands, in degrees (keys say so)."""
    from hyperarc.configmap.bounding import CircleSet
    from hyperarc.manipulation.fences import symbolic_fence_map

    symbolic = symbolic_fence_map(fmap)

    def arcs_deg(band_set: object) -> list[list[float]]:
        assert isinstance(band_set, CircleSet)  # a fence map's bands are arcs of the circle
        return [[round(math.degrees(a), 6), round(math.degrees(b), 6)] for a, b in band_set.arcs()]

    d_lo, d_hi = fmap.family.distance_bounds[0]
    return {
        "part": name,
        "push_angle_deg": push_angle,
        "side": fence.side,
        "fence_length": fence.length,
        "push_distance": [round(float(d_lo), 9), round(float(d_hi), 9)],
        "period_deg": round(math.degrees(fmap.period), 9),
        "input_bands": [
            {
                "label": band.label,
                "arcs_deg": arcs_deg(band.set),
                "outputs": sorted(str(j) for i, j in symbolic.pairs if i == band.label),
            }
            for band in symbolic.inputs
        ],
        "output_bands": [
            {"label": band.label, "arcs_deg": arcs_deg(band.set)} for band in symbolic.outputs
        ],
        "drawing": None if out is None else str(out),
    }


@app.command("configmap")
def configmap_command(
    part_file: PartFileArg,
    push_angle: Annotated[
        float,
        typer.Option("--push-angle", help="The fence's push angle in the belt frame, degrees."),
    ],
    out: Annotated[
        Path | None, typer.Option("--out", help="Picture to write (PNG, SVG or PDF).")
    ] = None,
    fence_length: Annotated[
        float | None,
        typer.Option(
            "--fence-length", help=f"Contact length (default {DEFAULT_LENGTH_RADII:g} part radii)."
        ),
    ] = None,
    ideal: Annotated[bool, typer.Option("--ideal", help="An infinitely long fence.")] = False,
    cells: Annotated[
        int, typer.Option("--cells", help="Orientation cells per period in the picture.")
    ] = 360,
    min_angle: MinAngleOpt = 10.0,
    max_angle: MaxAngleOpt = 75.0,
    friction_angle: FrictionAngleOpt = 0.0,
    belt_angle: BeltAngleOpt = 0.0,
    as_json: Annotated[
        bool, typer.Option("--json", help="Print the map's bands as one JSON object.")
    ] = False,
) -> None:
    """Draw one fence's configuration map: input vs output orientation (seed Fig. 10)."""
    from matplotlib.backend_bases import FigureCanvasBase

    from hyperarc.drawing.configmap import draw_fence_map
    from hyperarc.manipulation.fences import Fence, fence_family
    from hyperarc.readwrite.part_file import load_part

    if out is None and not as_json:
        raise InputError("--out", None, "expected a picture file to write (or --json)")
    formats = FigureCanvasBase.get_supported_filetypes()
    suffix = "png" if out is None else out.suffix.lower().lstrip(".")
    if out is not None and suffix not in formats:
        raise InputError(
            str(out),
            None,
            f"unknown picture format '{out.suffix or '(none)'}' "
            f"(expected one of {', '.join(sorted(formats))})",
        )
    part = load_part(part_file)
    conveyor = _conveyor(belt_angle, friction_angle, min_angle, max_angle)
    length = fence_length_option(part, fence_length, ideal, conveyor.friction_angle)
    psi = push_angle_option(push_angle, conveyor)
    if not 8 <= cells <= 4000:
        raise InputError("--cells", None, f"expected 8..4000 cells, got {cells}")
    fence = Fence(psi, conveyor.side(psi), length)
    fmap = fence_family(part, conveyor, [fence]).fence_map(0)
    if out is not None:
        draw_fence_map(fmap, out, cells=cells)
    d_lo, d_hi = fmap.family.distance_bounds[0]
    if as_json:
        print_json(_configmap_record(part.name, push_angle, fence, fmap, out))
        return
    typer.echo(
        f"wrote {out}: {part.name}, push angle {push_angle:g} deg ({fence.side} side), "
        f"push distance {d_lo:.4g}..{d_hi:.4g}"
    )


__all__ = [
    "DEFAULT_LENGTH_RADII",
    "MAX_CANDIDATE_ANGLES",
    "AnglesOpt",
    "BeltAngleOpt",
    "FenceLengthOpt",
    "FrictionAngleOpt",
    "IdealOpt",
    "MaxAngleOpt",
    "MinAngleOpt",
    "PartFileArg",
    "ToleranceOpt",
    "check_candidate_angles",
    "check_tolerance_option",
    "configmap_command",
    "feeder_command",
    "fence_length_option",
    "push_angle_option",
]
