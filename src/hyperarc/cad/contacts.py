"""Contacts between bodies: touching faces and interference, their normals, local freedom.

The seed's local analysis (section II) asks, per contact, along which directions a part may
start to move: a direction that pushes into the neighbour is blocked. Here a contact of
bodies a and b is made of surface samples (area-weighted random points of each mesh, each
standing for an equal share of its body's area), tested with rays on the other body's mesh.
From a sample p of a with outward normal n, a ray starts at p + 2τ n and runs along -n; its
first hit on b, if it leaves b there, puts p at depth ``t - 2τ`` inside b (τ: the pair's
tolerance, `geometry.body_lengths`). Then p is

* touching: depth within ±τ and b's face opposite (normals within ~25° of opposite);
* overlapping (interference: a press fit, a modelled thread, a sunk part): depth above τ;
* coincident: the ray meets b's surface entering it, right at p, with b's normal along n
  (the same face twice: a duplicated body).

Where that ray runs out of a still inside b, a is immersed in b across its whole thickness
at p, and when b's surface crosses a's face within the sweep's step, p's depth is the
distance to that crossing along the face (`_overlap_depths`): a thin ring whose bore is a
bolt's shank overlaps it by the tessellations' chords, and its rims must not take the depth
of the whole bolt ahead of them (issue 21.3, the push device's ring).

The same holds from b's side. Every sample gives a normal out of a into b (n for a's samples,
-n for b's) with its area. Normals are clustered (bins of ~3°), and a cluster is a sliver and
dropped when it has fewer than `MIN_CONTACT_SAMPLES` samples or is narrower than τ (area /
extent): the rounding of a fillet or a tessellation seam does not lock a joint (issue 18
item 4). A direction d is locally blocked when some kept normal has d·n > `NORMAL_SLACK`.

Each blocked verdict is checked by an infinitesimal swept motion, with the rays `verify`'s
sweeps use: the contact's samples are moved by a small step along d (b's by the opposite
step) and their depth in the other body measured again; d is blocked when the samples that
went deeper by more than τ form more than a sliver. Where the sweep finds d clear, the sweep
wins, and the disagreement is kept for the import's report. For an overlapping pair this is
the overlap region's own shape: a shaft in an undersized bore goes no deeper sliding along
its axis, so the axis stays free, while any radial step presses it further in.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from hyperarc.cad.bodies import Body
from hyperarc.cad.geometry import ScenePool, body_lengths, model_size
from hyperarc.cad.sampling import sample_surface_sorted

# A contact normal blocks a direction when their cosine exceeds this (about 3 degrees).
NORMAL_SLACK = 0.05
# A clearance fit's normal holds a direction when their cosine exceeds this (within 75°):
# a fit holds its part across its axis, and a drafted or tapered bore (normals a few degrees
# off the radial, e.g. a moulded hole's 5°: cosine 0.09 with the axis) must not hold it along
# the axis as well, where a gap, not a touch, is all there is.
FIT_SLACK = 0.26
# A touching sample faces the other body's face when their normals are within ~25 degrees of
# opposite; a coincident one when they are within ~25 degrees of the same.
FACING = -0.9
# A contact (and each kept normal cluster) needs at least this many samples.
MIN_CONTACT_SAMPLES = 3
# Normal clusters: unit normals rounded to 1 / CLUSTER_BINS (about 3 degrees).
CLUSTER_BINS = 20
# The infinitesimal sweep's step, in tolerances: a sample moving along a face inclined by
# more than about 6 degrees (tan = 1 / SWEEP_STEP) goes deeper than the tolerance.
SWEEP_STEP = 10.0
# Surfaces facing each other across a gap up to this fraction of the smaller body's
# bounding-box diagonal (and more than the tolerance) may make a clearance fit: 2 % lets a
# 20 mm shaft 40 mm long (diagonal 45 mm) have up to 0.9 mm of radial play, past any
# ISO 286 running fit, while parts merely standing near each other are further apart.
CLEARANCE_FRACTION = 0.02
# Two gap normals face each other across an axis when their cosine is below this (~14°).
FIT_OPPOSITE = -0.97
# Rays along an overlapping sample's own face (evenly around its normal) that measure how
# far the other body reaches beside it (`_overlap_depths`): the overlap is at most about
# 1 / cos(180° / ACROSS_RAYS) = 8 % thicker than measured in the worst direction between two.
ACROSS_RAYS = 8
# Surface samples of one body, at most.
MAX_BODY_SAMPLES = 40_000
# Samples of one body classified against another, at most (more stand for more area each).
MAX_PAIR_SAMPLES = 10_000
# Samples of a contact's side that the sweeps move, at most.
MAX_SWEEP_SAMPLES = 1_000


@dataclass(frozen=True, eq=False)
class ContactSamples:
    """One side's samples of a contact: points, outward normals, area each, depth now, and
    which depths are measured beside the face (`_overlap_depths`)."""

    points: np.ndarray
    normals: np.ndarray
    area: float
    depth: np.ndarray
    across: np.ndarray


@dataclass(frozen=True, eq=False)
class ContactPatch:
    """Bodies `first` and `second` touch or overlap; `normals` point out of `first`.

    `areas[k]` is the contact area behind `normals[k]` (slivers dropped); `area` the
    contact's area (half of both sides' sampled surface, the fit's included); `depth` how far
    one surface reaches into the other body (area-weighted median over the overlapping
    samples; 0 when they only touch); `coincident` that some faces lie on each other with the
    same normal; `clearance` the gap of the pair's clearance fit (0: no fit measured) and
    `fit_normals` / `fit_areas` that fit's normals out of `first` (module docstring).
    """

    first: int
    second: int
    normals: np.ndarray
    areas: np.ndarray
    samples: int
    area: float
    depth: float
    coincident: bool
    tolerance: float
    sides: tuple[ContactSamples, ContactSamples] = field(repr=False)
    clearance: float = 0.0
    fit_normals: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)), repr=False)
    fit_areas: np.ndarray = field(default_factory=lambda: np.zeros(0), repr=False)

    @property
    def overlapping(self) -> bool:
        return self.depth > 0.0

    @property
    def blocking_normals(self) -> tuple[np.ndarray, np.ndarray]:
        """The normals that hold `first` locally (touching, overlapping and the fit's), with
        their areas."""
        return (
            np.vstack([self.normals, self.fit_normals]),
            np.concatenate([self.areas, self.fit_areas]),
        )


def contact_geometry(
    bodies: Sequence[Body],
    length: float,
    *,
    spacing: float | None = None,
    seed: int = 0,
    scenes: ScenePool | None = None,
) -> tuple[ContactPatch, ...]:
    """Pairs of bodies that touch or overlap (module docstring), with their normals.

    Each surface is sampled at about two points per `spacing` squared (by default the larger
    of four tolerances and 1/250 of the model's size; a small body proportionally finer).
    """
    size = model_size(bodies)
    lengths = body_lengths(bodies, length)
    spacing = spacing or max(4.0 * length, size / 250)
    outward = [_outward_normals(b.mesh) for b in bodies]
    clouds = [
        _surface_samples(b.mesh, spacing * float(lengths[k]) / length, seed + k, outward[k])
        for k, b in enumerate(bodies)
    ]
    scenes = scenes or ScenePool([b.mesh for b in bodies])
    lo = np.array([b.mesh.bounds[0] for b in bodies])
    hi = np.array([b.mesh.bounds[1] for b in bodies])
    gaps = CLEARANCE_FRACTION * np.linalg.norm(hi - lo, axis=1)  # the widest gap of a fit
    patches = []
    for a in range(len(bodies)):
        reach = np.maximum(np.maximum(lengths[a], lengths) * 2, np.minimum(gaps[a], gaps))
        near = np.all((lo[a] - reach[:, None] <= hi) & (lo - reach[:, None] <= hi[a]), axis=1)
        for b in np.flatnonzero(near):
            if b <= a:
                continue
            tol = float(min(lengths[a], lengths[b]))
            widest = max(float(min(gaps[a], gaps[b])), tol)
            patch = _pair_contact(clouds, outward, scenes, int(a), int(b), (tol, widest), lo, hi)
            if patch is not None:
                patches.append(patch)
    return tuple(patches)


def _pair_contact(
    clouds: Sequence[SurfaceSamples],
    outward: Sequence[np.ndarray],
    scenes: ScenePool,
    a: int,
    b: int,
    limits: tuple[float, float],
    lo: np.ndarray,
    hi: np.ndarray,
) -> ContactPatch | None:
    tol, widest = limits
    side_a, deep_a, same_a = _side(clouds[a], outward[b], (scenes(a), scenes(b)), tol, lo[b], hi[b])
    side_b, deep_b, same_b = _side(clouds[b], outward[a], (scenes(b), scenes(a)), tol, lo[a], hi[a])
    fit = _clearance_fit(
        _gap_side(clouds[a], outward[b], scenes(b), tol, widest, lo[b], hi[b]),
        _gap_side(clouds[b], outward[a], scenes(a), tol, widest, lo[a], hi[a]),
        tol,
    )
    count = len(side_a.points) + len(side_b.points)
    points = np.vstack([side_a.points, side_b.points])
    normals = np.vstack([side_a.normals, -side_b.normals])
    weights = np.concatenate(
        [np.full(len(side_a.points), side_a.area), np.full(len(side_b.points), side_b.area)]
    )
    if count >= MIN_CONTACT_SAMPLES:
        kept, areas = normal_clusters(normals, weights, points, tol)
    else:
        kept, areas = np.zeros((0, 3)), np.zeros(0)
    if not len(kept) and fit is None:
        return None  # slivers only (an edge grazing a face), no fit across a gap
    depth = 0.0
    coincident = np.concatenate([same_a, same_b])
    if len(kept):
        depths = np.concatenate([deep_a, deep_b])
        inside = depths > 0
        if not _sliver(points[inside], weights[inside], tol):
            depth = _weighted_median(depths[inside], weights[inside])
    if depth > 0:
        fit = None  # interference (a press fit, a modelled thread): no clearance to measure
    clearance, fit_normals, fit_areas, fit_area, fit_samples = (
        fit if fit is not None else (0.0, np.zeros((0, 3)), np.zeros(0), 0.0, 0)
    )
    return ContactPatch(
        a,
        b,
        kept,
        areas,
        count + fit_samples,
        float((weights.sum() + fit_area) / 2),
        depth,
        depth > 0 and not _sliver(points[coincident], weights[coincident], tol),
        tol,
        (_thinned(side_a), _thinned(side_b)),
        clearance,
        fit_normals,
        fit_areas,
    )


@dataclass(frozen=True, eq=False)
class GapSamples:
    """One side's samples facing the other body across a gap: points, normals out of the
    sampled body, the gap each faces, and the area each stands for."""

    points: np.ndarray
    normals: np.ndarray
    gaps: np.ndarray
    area: float


def _gap_side(
    cloud: SurfaceSamples,
    outward: np.ndarray,
    caster: object,
    tol: float,
    widest: float,
    other_lo: np.ndarray,
    other_hi: np.ndarray,
) -> GapSamples:
    """The samples of one body whose outward ray meets the other body's face (`outward`:
    its faces' outward normals), facing back, after more than `tol` and at most `widest`
    (module docstring)."""
    points, normals, area = cloud.points, cloud.normals, cloud.area
    close = _near(cloud, other_lo, other_hi, widest)
    if len(close) > MAX_PAIR_SAMPLES:
        thinned = close[:: int(np.ceil(len(close) / MAX_PAIR_SAMPLES))]
        area *= len(close) / len(thinned)
        close = thinned
    pts, nrm = points[close], normals[close]
    if not len(pts):
        return GapSamples(pts, nrm, np.zeros(0), area)
    # Only a gap up to `widest` counts: the rays stop there.
    t, face = caster.first_hits(pts, nrm, widest)  # type: ignore[attr-defined]
    hit = face >= 0
    facing = np.zeros(len(pts), dtype=bool)
    facing[hit] = np.einsum("ij,ij->i", outward[face[hit]], nrm[hit]) < FACING
    gap = hit & facing & (t > tol) & (t <= widest)
    return GapSamples(pts[gap], nrm[gap], t[gap], area)


def _clearance_fit(
    side_a: GapSamples, side_b: GapSamples, tol: float
) -> tuple[float, np.ndarray, np.ndarray, float, int] | None:
    """The clearance fit of two sides' gap samples (module docstring): its clearance, its
    normals out of the first body and their areas, its area and its sample count; None when
    the gaps hold the part on no axis."""
    points = np.vstack([side_a.points, side_b.points])
    if len(points) < 2 * MIN_CONTACT_SAMPLES:
        return None
    normals = np.vstack([side_a.normals, -side_b.normals])
    gaps = np.concatenate([side_a.gaps, side_b.gaps])
    weights = np.concatenate(
        [np.full(len(side_a.points), side_a.area), np.full(len(side_b.points), side_b.area)]
    )
    kept, areas = normal_clusters(normals, weights, points, tol)
    if len(kept) < 2:
        return None
    opposed = (kept @ kept.T < FIT_OPPOSITE).any(axis=1)
    if not opposed.any():
        return None  # gaps on one side only: a part beside a wall, not in a fit
    kept, areas = kept[opposed], areas[opposed]
    member = (normals @ kept.T > -FIT_OPPOSITE).any(axis=1)
    clearance = _weighted_median(gaps[member], weights[member])
    return clearance, kept, areas, float(weights[member].sum()), int(member.sum())


def _near(cloud: SurfaceSamples, lo: np.ndarray, hi: np.ndarray, margin: float) -> np.ndarray:
    """Indices of the samples (sorted by x) within `margin` of the box `lo`..`hi`."""
    x, y, z = cloud.columns
    start, stop = np.searchsorted(x, [lo[0] - margin, hi[0] + margin])
    y, z = y[start:stop], z[start:stop]
    inside = (y >= lo[1] - margin) & (y <= hi[1] + margin)
    inside &= (z >= lo[2] - margin) & (z <= hi[2] + margin)
    return start + np.flatnonzero(inside)


def _side(
    cloud: SurfaceSamples,
    outward: np.ndarray,
    casters: tuple[object, object],
    tol: float,
    other_lo: np.ndarray,
    other_hi: np.ndarray,
) -> tuple[ContactSamples, np.ndarray, np.ndarray]:
    """One body's samples in contact with the other body (`outward`: its faces' outward
    normals; `casters`: the sampled body's rays, the other's); their overlap depths;
    coincident ones."""
    own, caster = casters
    points, normals, area = cloud.points, cloud.normals, cloud.area
    # The samples are sorted by x: the other's box is a slice first, then a test.
    close = _near(cloud, other_lo, other_hi, 2 * tol)
    if len(close) > MAX_PAIR_SAMPLES:
        # Every k-th along x: still uniform, each sample standing for more area.
        thinned = close[:: int(np.ceil(len(close) / MAX_PAIR_SAMPLES))]
        area *= len(close) / len(thinned)
        close = thinned
    pts, nrm = points[close], normals[close]
    depth, leaves, face_normals = _depths(pts, nrm, outward, caster, tol)
    facing = np.einsum("ij,ij->i", face_normals, nrm)
    touching = leaves & (np.abs(depth) <= tol) & (facing < FACING)
    # A touch is decided at the face the ray meets; an overlap by how thick it is at p.
    depth, across = _overlap_depths(pts, nrm, depth, leaves & (depth > tol), (own, caster), tol)
    overlapping = leaves & (depth > tol)
    # The same face twice: the ray enters the other body right at the sample.
    coincident = ~leaves & np.isfinite(depth) & (np.abs(depth) <= tol) & (facing > -FACING)
    overlap_depth = np.where(overlapping, depth, 0.0)
    if coincident.any():
        # How deep the duplicate goes: from just inside, the distance to where it is left.
        # Faces that are only flush (side by side, the same plane) give no depth.
        inside = pts[coincident] - 2 * tol * nrm[coincident]
        t, face = caster.first_hits(inside, -nrm[coincident])  # type: ignore[attr-defined]
        overlap_depth[coincident] = np.where(face >= 0, t + 2 * tol, 0.0)
        coincident &= overlap_depth > tol
    member = touching | overlapping | coincident
    samples = ContactSamples(
        pts[member], nrm[member], area, np.maximum(depth[member], 0.0), across[member]
    )
    return samples, overlap_depth[member], coincident[member]


def _thinned(samples: ContactSamples) -> ContactSamples:
    """At most `MAX_SWEEP_SAMPLES` of a contact's samples for the sweeps, evenly taken."""
    count = len(samples.points)
    if count <= MAX_SWEEP_SAMPLES:
        return samples
    step = int(np.ceil(count / MAX_SWEEP_SAMPLES))
    return ContactSamples(
        samples.points[::step],
        samples.normals[::step],
        samples.area * count / len(samples.points[::step]),
        samples.depth[::step],
        samples.across[::step],
    )


def _depths(
    points: np.ndarray, normals: np.ndarray, outward: np.ndarray, caster: object, tol: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Depth of each point inside the other body (`caster` its rays, `outward` its faces'
    outward normals) along -normal, whether the ray leaves it there, and the normal of the
    face hit (zeros: no hit). Depth -inf: nothing hit."""
    if not len(points):
        empty = np.zeros(0)
        return empty, empty.astype(bool), np.zeros((0, 3))
    t, face = caster.first_hits(points + 2 * tol * normals, -normals)  # type: ignore[attr-defined]
    hit = face >= 0
    face_normals = np.zeros_like(normals)
    face_normals[hit] = outward[face[hit]]
    leaves = hit & (np.einsum("ij,ij->i", face_normals, -normals) > 0)
    depth = np.where(hit, t - 2 * tol, -np.inf)
    return depth, leaves, face_normals


def _overlap_depths(
    points: np.ndarray,
    normals: np.ndarray,
    depth: np.ndarray,
    candidates: np.ndarray,
    casters: tuple[object, object],
    tol: float,
) -> tuple[np.ndarray, np.ndarray]:
    """`depth` with the immersed `candidates` measured beside their face, and which they are
    (`casters`: the sampled body's rays, the other body's).

    The ray along -normal measures the other body under a face. When it runs out of the
    sampled body still inside the other one, the body is immersed there across its whole
    thickness; if the other body's surface then crosses the face within the sweep's step
    (`SWEEP_STEP` tolerances), the overlap is a sliver along that crossing and its depth is
    the distance to it along the face (`_beside_depths`). A 1 mm ring whose bore is a bolt's
    shank overlaps it by the two tessellations' chords (~10 µm); its flat faces' rims lie that
    deep inside the shank, while the ray along the axis runs inside the bolt to its far end
    (issue 21.3). A face lying over the other body (a press fit, a modelled thread, a sunk
    part's bottom) keeps the ray's depth, and so does a body sunk through its whole thickness
    further than the step (a fin set into a block: it pushes in when it moves across).
    """
    own, other = casters
    across = np.zeros(len(depth), dtype=bool)
    index = np.flatnonzero(candidates)
    if not len(index):
        return depth, across
    pts, nrm = points[index], normals[index]
    # The sampled body's own thickness along -normal, from just inside its face; only a
    # thickness below depth - 3 tol counts, so the rays stop a tolerance beyond that.
    t, face = own.first_hits(  # type: ignore[attr-defined]
        pts - 2 * tol * nrm, -nrm, reach=depth[index] - 2 * tol
    )
    index = index[(face >= 0) & (depth[index] > t + 3 * tol)]
    if not len(index):
        return depth, across
    beside = _beside_depths(points[index], normals[index], other, SWEEP_STEP * tol)
    near = beside < SWEEP_STEP * tol
    index, beside = index[near], beside[near]
    out = depth.copy()
    out[index] = np.minimum(depth[index], beside)
    across[index] = True
    return out, across


def _beside_depths(
    points: np.ndarray, normals: np.ndarray, other: object, reach: float | None = None
) -> np.ndarray:
    """How far the body of `other` (its rays) reaches from each point along the point's face:
    the nearest of `ACROSS_RAYS` hits square to its normal (inf: none, or none within
    `reach`)."""
    if not len(points):
        return np.zeros(0)
    # Two unit vectors square to each normal: the first from the axis the normal is least
    # along, so the cross product never vanishes.
    helper = np.eye(3)[np.argmin(np.abs(normals), axis=1)]
    u = np.cross(normals, helper)
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    v = np.cross(normals, u)
    angles = np.arange(ACROSS_RAYS) * (2 * np.pi / ACROSS_RAYS)
    rays = np.cos(angles)[:, None, None] * u + np.sin(angles)[:, None, None] * v
    origins = np.broadcast_to(points, rays.shape).reshape(-1, 3)
    t, _ = other.first_hits(origins, rays.reshape(-1, 3), reach)  # type: ignore[attr-defined]
    return np.asarray(t.reshape(ACROSS_RAYS, -1).min(axis=0))


def _sliver(points: np.ndarray, weights: np.ndarray, tol: float) -> bool:
    """Whether samples are too few, or cover a strip narrower than `tol` (area / extent)."""
    if len(points) < MIN_CONTACT_SAMPLES:
        return True
    extent = float(np.linalg.norm(np.ptp(points, axis=0)))
    return bool(weights.sum() < tol * extent)


def _weighted_median(values: np.ndarray, weights: np.ndarray) -> float:
    order = np.argsort(values)
    cumulative = np.cumsum(weights[order])
    return float(values[order][np.searchsorted(cumulative, cumulative[-1] / 2)])


def normal_clusters(
    normals: np.ndarray, weights: np.ndarray, points: np.ndarray, tol: float
) -> tuple[np.ndarray, np.ndarray]:
    """Area-weighted mean normals of the ~3° bins that are more than slivers, and their areas.

    A bin is a sliver when it holds fewer than `MIN_CONTACT_SAMPLES` samples or its area
    divided by the extent of its points is below `tol` (a strip narrower than the tolerance).
    """
    if not len(normals):
        return np.zeros((0, 3)), np.zeros(0)
    side = 2 * CLUSTER_BINS + 1
    keys = np.round(normals * CLUSTER_BINS).astype(np.int64) + CLUSTER_BINS
    code = (keys[:, 0] * side + keys[:, 1]) * side + keys[:, 2]  # one integer per bin
    # Bins numbered in ascending code; each sample's bin, and the samples grouped by bin.
    order = np.argsort(code, kind="stable")
    ordered = code[order]
    starts = np.flatnonzero(np.r_[True, ordered[1:] != ordered[:-1]])
    label = np.empty(len(code), dtype=np.int64)
    label[order] = np.cumsum(np.r_[True, ordered[1:] != ordered[:-1]]) - 1
    bins = len(starts)
    counts = np.bincount(label, minlength=bins)
    areas = np.bincount(label, weights=weights, minlength=bins)
    # bincount adds each bin's terms in sample order, as a running sum would.
    weighted = normals * weights[:, None]
    sums = np.stack(
        [np.bincount(label, weights=weighted[:, k], minlength=bins) for k in range(3)], axis=1
    )
    grouped = points[order]
    extent = np.linalg.norm(
        np.maximum.reduceat(grouped, starts, axis=0) - np.minimum.reduceat(grouped, starts, axis=0),
        axis=1,
    )
    keep = (counts >= MIN_CONTACT_SAMPLES) & (areas >= tol * extent)
    mean = sums[keep] / np.linalg.norm(sums[keep], axis=1, keepdims=True)
    return mean, areas[keep]


def _outward_normals(mesh: object) -> np.ndarray:
    """The mesh's face normals, pointing out of it (`orientation`)."""
    return np.asarray(mesh.face_normals) * orientation(mesh)  # type: ignore[attr-defined]


def orientation(mesh: object) -> float:
    """+1 when the mesh's face normals point outwards, -1 for a closed shell wound inside out
    (negative volume: some CAD tessellations come so), whose normals are then flipped."""
    if getattr(mesh, "is_watertight", False) and float(mesh.volume) < 0:  # type: ignore[attr-defined]
        return -1.0
    return 1.0


@dataclass(frozen=True, eq=False)
class SurfaceSamples:
    """One body's surface samples (sorted by x), their outward normals, the area each
    stands for, and the points' x, y and z as contiguous rows (for `_near`'s box tests)."""

    points: np.ndarray
    normals: np.ndarray
    area: float
    columns: np.ndarray


def _surface_samples(
    mesh: object, spacing: float, seed: int, outward: np.ndarray
) -> SurfaceSamples:
    """Area-weighted surface samples, their outward face normals (`outward`, one row per
    face), and the area each stands for."""
    total = float(mesh.area)  # type: ignore[attr-defined]
    count = int(min(MAX_BODY_SAMPLES, max(200, 2.0 * total / spacing**2)))
    # Sorted by x for `_side`'s box slice; shuffled within equal x by the sampling already.
    points, faces = sample_surface_sorted(mesh, count, seed)
    return SurfaceSamples(points, outward[faces], total / count, np.ascontiguousarray(points.T))


def pushing_directions(
    normals: np.ndarray, vectors: np.ndarray, slack: float = NORMAL_SLACK
) -> np.ndarray:
    """For each direction (rows of `vectors`), whether it pushes into one of `normals`
    (their cosine above `slack`)."""
    if not len(normals):
        return np.zeros(len(vectors), dtype=bool)
    return np.asarray((vectors @ normals.T > slack).any(axis=1))


def swept_clear(
    patch: ContactPatch, bodies: Sequence[Body], scenes: ScenePool, vector: np.ndarray
) -> bool:
    """The infinitesimal swept motion of `first` along `vector` (module docstring): True when
    no more than a sliver of the contact goes deeper into the other body."""
    tol = patch.tolerance
    step = SWEEP_STEP * tol * np.asarray(vector, dtype=float)
    deeper_points, deeper_weights = [], []
    for side, other, sign in ((0, patch.second, 1.0), (1, patch.first, -1.0)):
        samples = patch.sides[side]
        if not len(samples.points):
            continue
        moved = samples.points + sign * step
        outward = _outward_normals(bodies[other].mesh)
        depth, leaves, _ = _depths(moved, samples.normals, outward, scenes(other), tol)
        deeper = leaves & (depth > samples.depth + tol)
        # A depth measured beside the face is measured so again: a ring sliding along its
        # bolt keeps its rims' overlap as thin as it was.
        again = np.flatnonzero(deeper & samples.across)
        beside = _beside_depths(moved[again], samples.normals[again], scenes(other))
        deeper[again] = np.minimum(depth[again], beside) > samples.depth[again] + tol
        deeper_points.append(samples.points[deeper])
        deeper_weights.append(np.full(int(deeper.sum()), samples.area))
    if not deeper_points:
        return True
    return _sliver(np.vstack(deeper_points), np.concatenate(deeper_weights), tol)


@dataclass(frozen=True)
class LocalFreedom:
    """A contact's locally free directions (indices) and those only the sweep freed."""

    free: frozenset[int]
    freed_by_sweep: frozenset[int]


def local_freedom(
    patch: ContactPatch,
    bodies: Sequence[Body],
    scenes: ScenePool,
    vectors: np.ndarray,
) -> LocalFreedom:
    """Free directions of `patch.first` leaving `patch.second`: by the normals, with every
    blocked verdict of the touching ones checked by the sweep (the sweep wins); a clearance
    fit's normals block without the sweep (module docstring)."""
    pushes = pushing_directions(patch.normals, vectors)
    held = pushing_directions(patch.fit_normals, vectors, FIT_SLACK)
    freed = frozenset(
        int(k)
        for k in np.flatnonzero(pushes & ~held)
        if swept_clear(patch, bodies, scenes, vectors[k])
    )
    free = frozenset(int(k) for k in np.flatnonzero(~pushes & ~held)) | freed
    return LocalFreedom(free, freed)


# The contact derivation's types and steps are `hyperarc.cad.model`'s machinery (the import
# calls them; users read `CadContact`): importable by the module's tests, not offered to
# users. The limits stay listed.
__all__ = [
    "ACROSS_RAYS",
    "CLUSTER_BINS",
    "FACING",
    "FIT_SLACK",
    "MAX_BODY_SAMPLES",
    "MAX_PAIR_SAMPLES",
    "MAX_SWEEP_SAMPLES",
    "MIN_CONTACT_SAMPLES",
    "NORMAL_SLACK",
    "SWEEP_STEP",
]
