"""Directions from the geometry (``--directions auto``): the axes and what the contacts suggest.

Wilson and Latombe's non-directional blocking graph (Artificial Intelligence 71, 1994)
partitions the sphere of translation directions by the great circles ``d · n = 0`` of the
contact normals n; blocking is constant inside each cell, so the cells' vertices (the cross
products of pairs of normals) and the normals themselves are the candidates worth trying.
Trying them all is wasteful (a tessellated cylinder alone gives hundreds), so a candidate is
kept only where it is needed: for a part that the six axes cannot start to move (every axis
pushes into one of its contacts' normals), the candidates along which it can start to move
are scored by that part's contact area. Candidates are clustered to `ANGLE` (a direction
and its opposite are one family), those near an axis dropped, and the best `MAX_SUGGESTED`
families kept. A shelf in slots inclined 24° is such a part: its slot faces' normals cross
the slot bottom's into the direction it slides out along.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from hyperarc.cad.contacts import NORMAL_SLACK, ContactPatch, pushing_directions
from hyperarc.model.directions import AXIS_DIRECTIONS

# Two candidate directions closer than this are one (radians, ~2 degrees).
ANGLE = np.radians(2.0)
# At most this many suggested families (a direction and its opposite) beyond the axes.
MAX_SUGGESTED = 10
# Per locked part, the normals crossed with each other: the largest this many by area.
CROSSED_NORMALS = 16

_AXES = np.array([v for _, v in AXIS_DIRECTIONS], dtype=float)


def suggested_directions(patches: Sequence[ContactPatch]) -> dict[str, list[float]]:
    """Named extra directions (``n1``: along a contact normal, ``s1``: a slide, the cross
    product of two) for the parts the axes cannot start to move; see the module docstring."""
    scored: list[tuple[float, str, np.ndarray]] = []
    for normals, areas, area in _part_normals(patches).values():
        if not pushing_directions(normals, _AXES).all():
            continue  # some axis already lets this part start to move
        candidates = _candidates(normals, areas)
        forward, backward = _pushing_each(normals, np.array([v for _, v in candidates]))
        for (kind, vector), ahead, back in zip(candidates, forward, backward, strict=True):
            if not ahead:
                scored.append((area, kind, vector))
            elif not back:
                scored.append((area, kind, -vector))
    chosen: list[tuple[str, np.ndarray]] = []
    for _, kind, vector in sorted(scored, key=lambda s: -s[0]):
        if len(chosen) >= MAX_SUGGESTED:
            break
        if _near_any(vector, _AXES) or _near_any(vector, np.array([v for _, v in chosen])):
            continue
        chosen.append((kind, _canonical(vector)))
    named: dict[str, list[float]] = {}
    counts = {"n": 0, "s": 0}
    for kind, vector in chosen:
        counts[kind] += 1
        named[f"{kind}{counts[kind]}"] = [round(float(c), 6) for c in vector]
    return named


def _part_normals(
    patches: Sequence[ContactPatch],
) -> dict[int, tuple[np.ndarray, np.ndarray, float]]:
    """Per body: its contacts' normals pointing out of it (a clearance fit's included: they
    hold the part too), their areas, its contact area."""
    normals: dict[int, list[np.ndarray]] = {}
    areas: dict[int, list[np.ndarray]] = {}
    total: dict[int, float] = {}
    for p in patches:
        held, held_areas = p.blocking_normals
        for body, sign in ((p.first, 1.0), (p.second, -1.0)):
            normals.setdefault(body, []).append(sign * held)
            areas.setdefault(body, []).append(held_areas)
            total[body] = total.get(body, 0.0) + p.area
    return {k: (np.vstack(normals[k]), np.concatenate(areas[k]), total[k]) for k in sorted(normals)}


def _candidates(normals: np.ndarray, areas: np.ndarray) -> list[tuple[str, np.ndarray]]:
    """The normals themselves and the cross products of the largest ones, pairwise."""
    order = np.argsort(-areas)
    out: list[tuple[str, np.ndarray]] = [("n", normals[k]) for k in order]
    top = normals[order[:CROSSED_NORMALS]]
    # All pairs a < b in one call, in the order of the double loop over them (`np.cross`
    # computes each row as it does one pair); each norm as `np.linalg.norm` of the pair's.
    first, second = np.triu_indices(len(top), 1)
    for cross in np.cross(top[first], top[second]):
        norm = float(np.linalg.norm(cross))
        if norm > np.sin(ANGLE):
            out.append(("s", cross / norm))
    return out


# A batched product's rounding may differ from one row's in the last bits: a verdict this
# close to the slack is taken from the row's own product instead.
_ROUNDING = 1e-9
# Products of at most about this many dot products at once: few enough that OpenBLAS keeps
# each on one thread (it splits a product of more than about 65536 * 4 multiply-adds across
# its threads, and their waiting cost more CPU than these thin products: as1_motor's
# suggestions took 0.16 s of CPU in products of 2**20, 0.05 s in products of 2**14).
_CHUNK = 1 << 14


def _pushing_each(normals: np.ndarray, vectors: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For each row v of `vectors`: whether v, and whether -v, pushes into `normals`;
    what ``pushing_directions(normals, v[None, :]).all()`` says for each, in one product."""
    forward = np.zeros(len(vectors), dtype=bool)
    backward = np.zeros(len(vectors), dtype=bool)
    if not len(vectors) or not len(normals):
        return forward, backward
    highest, lowest = np.empty(len(vectors)), np.empty(len(vectors))
    rows = max(1, _CHUNK // len(normals))  # rows per product: its memory stays bounded
    for start in range(0, len(vectors), rows):
        dots = vectors[start : start + rows] @ normals.T
        highest[start : start + rows] = dots.max(axis=1)
        lowest[start : start + rows] = dots.min(axis=1)
    forward = highest > NORMAL_SLACK  # some v . n above the slack
    backward = lowest < -NORMAL_SLACK  # some -v . n above it (negation is exact)
    unsure = np.abs(highest - NORMAL_SLACK) < _ROUNDING
    unsure |= np.abs(lowest + NORMAL_SLACK) < _ROUNDING
    for k in np.flatnonzero(unsure):
        forward[k] = pushing_directions(normals, vectors[k][None, :]).all()
        backward[k] = pushing_directions(normals, -vectors[k][None, :]).all()
    return forward, backward


def _near_any(vector: np.ndarray, others: np.ndarray) -> bool:
    """Whether `vector` or its opposite lies within `ANGLE` of one of `others`."""
    if not len(others):
        return False
    return bool((np.abs(others @ vector) > np.cos(ANGLE)).any())


def _canonical(vector: np.ndarray) -> np.ndarray:
    """The family's name-giving member: its largest component positive."""
    unit = vector / np.linalg.norm(vector)
    return unit if unit[int(np.argmax(np.abs(unit)))] > 0 else -unit


# `suggested_directions` takes the import's internal contact patches: `hyperarc.cad.model`
# calls it for ``directions="auto"``, users see the directions it chose in the model. Not
# offered to users; the limits stay listed.
__all__ = ["ANGLE", "CROSSED_NORMALS", "MAX_SUGGESTED"]
