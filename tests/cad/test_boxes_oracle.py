"""Blocking by ray envelopes against an exact oracle on random boxes (hypothesis).

For axis-aligned boxes translating along an axis the answer is a formula: box i hits box j
along +x when their shadows across x overlap with an open region (a disc of radius τ fits,
i.e. both overlap widths exceed 2τ) and j reaches more than τ beyond i's near face. Boxes
sit on a coarse integer lattice so that every case is clear of the tolerance's edge.
"""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hyperarc.cad.bodies import Body
from hyperarc.cad.geometry import blocking, model_size
from hyperarc.model.directions import AXES

from .shapes import box


@st.composite
def box_sets(draw):
    """3-4 disjoint boxes with integer corners in [0, 6]^3 (touching allowed)."""
    boxes: list[tuple[tuple[int, ...], tuple[int, ...]]] = []
    for _ in range(draw(st.integers(3, 4))):
        for _attempt in range(20):
            lo = tuple(draw(st.integers(0, 5)) for _ in range(3))
            hi = tuple(low + draw(st.integers(1, 6 - low)) for low in lo)
            overlaps = any(
                all(lo[k] < other_hi[k] and other_lo[k] < hi[k] for k in range(3))
                for other_lo, other_hi in boxes
            )
            if not overlaps:
                boxes.append((lo, hi))
                break
    return boxes


def oracle(boxes, axis: int) -> set[tuple[int, int]]:
    """(i, j): box i hits box j translating along +axis (exact, integer boxes)."""
    others = [k for k in range(3) if k != axis]
    out = set()
    for i, (ilo, ihi) in enumerate(boxes):
        for j, (jlo, jhi) in enumerate(boxes):
            if i == j:
                continue
            shadow = all(min(ihi[k], jhi[k]) - max(ilo[k], jlo[k]) > 0 for k in others)
            if shadow and jhi[axis] > ilo[axis]:
                out.add((i, j))
    return out


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(box_sets())
def test_ray_envelopes_agree_with_the_box_formula(boxes):
    bodies = [Body(f"b{k}", box(lo, hi)) for k, (lo, hi) in enumerate(boxes)]
    length = 5e-4 * model_size(bodies)  # far below the lattice's unit: no borderline case
    found, _ = blocking(bodies, AXES, length, resolution=64)
    for axis, name in enumerate(("+x", "+y", "+z")):
        d = AXES.index(name)
        ours = {(i, j) for dd, i, j in found if dd == d}
        assert ours == oracle(boxes, axis), (name, boxes)
