"""Configuration maps of compliant peg moves (seed section V, Fig. 9).

Rectangularisation (seed section V): one output band per outcome (its hull of final x), and
input bands where the set of reachable outcome labels is constant; the band ends are located by
bisection to ``1e-9``.
Sequences: before each later move the peg is lifted straight up to that move's start height,
unless it is already inserted, in which case it stays (insertion absorbs). So the state between
moves is the final x, and ``|x| <= c`` means inserted. The map of a later move is its "sequel
map"; a sequence's map is the seed's product of the first move's map and the sequel maps.

The executions behind the maps are `hyperarc.manipulation.peg.motion`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hyperarc.configmap.bounding import IntervalSet
from hyperarc.configmap.discrete import Grid, GridMap
from hyperarc.configmap.symbolic import Band as LabelledBand
from hyperarc.configmap.symbolic import SymbolicMap
from hyperarc.manipulation.peg.motion import (
    INSERTED,
    LABELS,
    WALL_TOP,
    CompliantMove,
    FinalSet,
    PegSetup,
    boundary_geometry,
    final_positions,
)

# --------------------------------------------------------------------------------------------
# Rectangular (symbolic) maps
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Band:
    """An interval ``[low, high]`` of x with a label."""

    low: float
    high: float
    label: str

    def meets(self, low: float, high: float) -> bool:
        return self.low <= high and low <= self.high


@dataclass(frozen=True)
class InputBand:
    """An input band and the labels of the output bands it maps into (its code set)."""

    low: float
    high: float
    outputs: frozenset[str]

    @property
    def label(self) -> str:
        return "+".join(x for x in LABELS if x in self.outputs)


@dataclass(frozen=True)
class PegMap:
    """Rectangular configuration map of one move: input bands -> code sets of output bands."""

    input_bands: tuple[InputBand, ...]
    output_bands: tuple[Band, ...]

    def output(self, label: str) -> Band:
        return next(b for b in self.output_bands if b.label == label)

    def image(self, low: float, high: float) -> tuple[Band, ...]:
        """Output bands reachable from any start in ``[low, high]`` (the seed's code-set rule)."""
        codes: set[str] = set()
        for band in self.input_bands:
            if band.low <= high and low <= band.high:
                codes |= band.outputs
        return tuple(b for b in self.output_bands if b.label in codes)

    def structure(self) -> tuple[str, ...]:
        """The band structure: the code-set labels of the input bands, left to right."""
        return tuple(band.label for band in self.input_bands)


def _bisect_change(
    setup: PegSetup, move: CompliantMove, a: float, b: float, labels_a: frozenset[str]
) -> float:
    """The x0 in (a, b) where the reachable labels stop being `labels_a` (to 1e-9)."""
    while b - a > 1e-9:
        mid = 0.5 * (a + b)
        if final_positions(setup, move, mid).labels == labels_a:
            a = mid
        else:
            b = mid
    return 0.5 * (a + b)


def peg_map(setup: PegSetup, move: CompliantMove, grid: int = 121) -> PegMap:
    """The rectangularised configuration map x0 -> final x of one compliant move (Fig. 9)."""
    span = setup.half_span
    # a start on a wall is pressed against it: keep the grid strictly inside the workspace
    inside = (-span + 1e-7, span - 1e-7)
    xs_set = set(np.linspace(*inside, grid).tolist())
    # The reachable set changes where a cone edge's sight line crosses a C-space vertex; a
    # band between two such starts can be narrower than the grid, so sample either side of
    # each of them too (else a grid cell holding two changes loses the band between them).
    z0 = move.start_height
    for vx, vz in boundary_geometry(setup).vertices:
        if abs(vz) < WALL_TOP / 2:
            for theta in (move.direction - move.cone, move.direction + move.cone):
                x = vx - (z0 - vz) * math.tan(theta)  # start whose ray hits the vertex
                xs_set.update(v for v in (x - 1e-7, x + 1e-7) if inside[0] <= v <= inside[1])
    xs = np.array(sorted(xs_set))
    finals = [final_positions(setup, move, float(x)) for x in xs]
    bands: list[InputBand] = []
    start = -span
    hull: dict[str, list[float]] = {}

    def extend(fs: FinalSet) -> None:
        for a, b, label in fs.intervals:
            lo_hi = hull.setdefault(label, [a, b])
            lo_hi[0], lo_hi[1] = min(lo_hi[0], a), max(lo_hi[1], b)

    for k, fs in enumerate(finals):
        extend(fs)
        if k + 1 < len(finals) and finals[k + 1].labels != fs.labels:
            edge = _bisect_change(setup, move, float(xs[k]), float(xs[k + 1]), fs.labels)
            extend(final_positions(setup, move, edge - 1e-9))
            extend(final_positions(setup, move, edge + 1e-9))
            bands.append(InputBand(start, edge, fs.labels))
            start = edge
    bands.append(InputBand(start, span, finals[-1].labels))
    outputs = tuple(Band(hull[x][0], hull[x][1], x) for x in LABELS if x in hull)
    return PegMap(tuple(bands), outputs)


def sequel_map(setup: PegSetup, first: PegMap) -> PegMap:
    """The map of a move made after another: an inserted peg (``|x| <= c``) stays where it is."""
    c = setup.clearance
    bands: list[InputBand] = []
    gap = 1e-10  # resting positions outside the clearance are never this close to it
    for band in first.input_bands:
        for lo, hi in ((band.low, min(band.high, -c - gap)), (max(band.low, c + gap), band.high)):
            if hi - lo > 1e-12 and not (lo >= -c - 1e-12 and hi <= c + 1e-12):
                bands.append(InputBand(lo, hi, band.outputs))
    bands.append(InputBand(-c, c, frozenset({INSERTED})))
    bands.sort(key=lambda b: b.low)
    outputs = []
    for out in first.output_bands:
        if out.label == INSERTED:
            out = Band(min(out.low, -c), max(out.high, c), INSERTED)
        outputs.append(out)
    if not any(b.label == INSERTED for b in outputs):
        outputs.append(Band(-c, c, INSERTED))
    return PegMap(tuple(bands), tuple(sorted(outputs, key=lambda b: LABELS.index(b.label))))


def rectangular_product(first: PegMap, second: PegMap) -> PegMap:
    """Product M1 M2 of rectangular maps by the seed's code-set rule.

    An input band of M1 maps to the output bands of M2 whose input bands meet one of its own
    output bands (``C_j = {k : A2_j meets B1_k}``).
    """
    bands = []
    for band in first.input_bands:
        codes: set[str] = set()
        for out in first.output_bands:
            if out.label in band.outputs:
                codes |= {b.label for b in second.image(out.low, out.high)}
        bands.append(InputBand(band.low, band.high, frozenset(codes)))
    # neighbouring bands with the same code set are one band of the product
    merged: list[InputBand] = []
    for band in bands:
        if merged and merged[-1].outputs == band.outputs:
            merged[-1] = InputBand(merged[-1].low, band.high, band.outputs)
        else:
            merged.append(band)
    used = set().union(*(b.outputs for b in merged))
    return PegMap(tuple(merged), tuple(b for b in second.output_bands if b.label in used))


# --------------------------------------------------------------------------------------------
# Discretised maps
# --------------------------------------------------------------------------------------------


def position_grid(setup: PegSetup, cells: int) -> Grid:
    """Cells over the workspace ``[-L, L]``: the grid of both the input and the output x."""
    return Grid(-setup.half_span, setup.half_span + 1e-9, cells)


def grid_map(
    setup: PegSetup, move: CompliantMove, cells: int = 60, per_cell: int = 5, sequel: bool = False
) -> GridMap:
    """The discretised map (`configmap.discrete.GridMap`) straight from the mechanics.

    Each input cell is sampled at `per_cell` starts and marks the cells of all their final
    positions. With `sequel`, a start inside the clearance counts as inserted and stays.
    """
    grid = position_grid(setup, cells)
    c = setup.clearance
    span = setup.half_span

    def outcomes(lo: float, hi: float) -> IntervalSet:
        pieces: list[tuple[float, float]] = []
        for x in np.linspace(max(lo, -span + 1e-7), min(hi, span - 1e-7), per_cell):
            if sequel and abs(x) <= c:
                pieces.append((float(x), float(x)))
            else:
                pieces += [(a, b) for a, b, _ in final_positions(setup, move, float(x)).intervals]
        return IntervalSet.of(*pieces)

    return GridMap.from_function(grid, grid, outcomes)


def to_symbolic(symbolic: PegMap) -> SymbolicMap:
    """The map as a `configmap.symbolic.SymbolicMap`: input bands A0.. paired with their codes."""
    inputs = tuple(
        LabelledBand(f"A{k}", IntervalSet.of((b.low, b.high)))
        for k, b in enumerate(symbolic.input_bands)
    )
    outputs = tuple(
        LabelledBand(b.label, IntervalSet.of((b.low, b.high))) for b in symbolic.output_bands
    )
    pairs = frozenset(
        (f"A{k}", label) for k, b in enumerate(symbolic.input_bands) for label in b.outputs
    )
    return SymbolicMap(inputs, outputs, pairs)
