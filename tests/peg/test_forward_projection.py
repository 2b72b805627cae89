"""Forward projection of the velocity cone: critical-direction intervals vs dense sampling."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from hyperarc.manipulation import peg


def _dense_rests(setup: peg.PegSetup, move: peg.CompliantMove, x0: float, n: int = 1501):
    thetas = np.linspace(move.direction - move.cone, move.direction + move.cone, n)
    return [peg.simulate_direction(setup, x0, move.start_height, float(t)) for t in thetas]


def test_final_set_contains_and_is_filled_by_dense_samples() -> None:
    setup = peg.PegSetup()
    for move in (peg.CompliantMove(), peg.CompliantMove(math.radians(30), math.radians(10), 0.5)):
        for x0 in (-2.0, -0.6, -0.3, 0.0, 0.2, 0.45, 0.9, 2.95):
            final = peg.final_positions(setup, move, x0)
            rests = _dense_rests(setup, move, x0)
            # every sampled outcome lies in an interval of the same label
            for r in rests:
                assert any(
                    a - 1e-9 <= r.x <= b + 1e-9 and lab == r.label for a, b, lab in final.intervals
                )
            # and every interval is filled by the samples up to their spacing
            xs = np.array(sorted(r.x for r in rests))
            for a, b, _ in final.intervals:
                inside = xs[(xs >= a - 1e-9) & (xs <= b + 1e-9)]
                assert inside.size > 0
                assert inside.min() - a < 2e-3 and b - inside.max() < 2e-3
                gaps = np.diff(inside)
                assert gaps.size == 0 or gaps.max() < 2e-3


@settings(max_examples=12, deadline=None)
@given(
    hole=st.floats(1.1, 2.5),
    chamfer=st.floats(0.0, 0.5),
    mu=st.floats(0.0, 1.2),
    cone=st.floats(1.0, 25.0),
    direction=st.floats(-35.0, 35.0),
    height=st.floats(0.3, 3.0),
    seed=st.integers(0, 2**16),
)
def test_random_setups_every_execution_lies_in_the_rectangular_map(
    hole, chamfer, mu, cone, direction, height, seed
) -> None:
    try:
        setup = peg.PegSetup(hole_width=hole, chamfer=chamfer, mu=mu)
        move = peg.CompliantMove(math.radians(direction), math.radians(cone), height)
    except ValueError:
        return  # an invalid combination (the constructors name the parameter)
    symbolic = peg.peg_map(setup, move, grid=61)
    # the input bands partition the workspace
    assert peg.ends(symbolic.inputs[0])[0] == -setup.half_span
    assert peg.ends(symbolic.inputs[-1])[1] == setup.half_span
    for left, right in zip(symbolic.inputs, symbolic.inputs[1:], strict=False):
        assert peg.ends(left)[1] == peg.ends(right)[0]
        assert symbolic.codes(left) != symbolic.codes(right)
    rng = np.random.default_rng(seed)
    for x0, u in zip(rng.uniform(-2.99, 2.99, 60), rng.uniform(-1, 1, 60), strict=True):
        rest = peg.simulate_direction(setup, x0, height, move.direction + u * move.cone)
        band = next(b for b in symbolic.inputs if b.set.contains(x0))
        low, high = peg.ends(band)
        near_end = min(abs(x0 - low), abs(x0 - high)) < 1e-6
        assert near_end or rest.label in symbolic.codes(band)
        out_low, out_high = peg.ends(symbolic.output(rest.label))
        assert out_low - 1e-9 <= rest.x <= out_high + 1e-9


def test_output_band_reaches_the_starts_whose_friction_cone_edge_meets_a_vertex() -> None:
    """A found case: with ``mu`` below the cone's half-angle the peg sticks on the surface only
    for directions within ``atan(mu)`` of its normal, so the highest missed-left rest comes from
    the start whose ray at ``atan(mu)`` meets the hole's corner. The map sampled only the cone
    edges' rays and ended the missed-left band at -0.66773 while a peg rests at -0.66445."""
    setup = peg.PegSetup(hole_width=2.328125, chamfer=0.0, mu=0.03125)
    move = peg.CompliantMove(0.0, math.radians(2.0), 1.0)
    symbolic = peg.peg_map(setup, move, grid=61)
    rest = peg.simulate_direction(setup, -0.7, 1.0, math.atan(setup.mu) * 0.999)
    assert rest.label == peg.MISSED_LEFT and rest.contacts[-1][0] == "stick"
    for x0 in np.linspace(-0.72, -0.66, 241):
        for theta in np.linspace(-move.cone, move.cone, 41):
            rest = peg.simulate_direction(setup, float(x0), 1.0, float(theta))
            low, high = peg.ends(symbolic.output(rest.label))
            assert low - 1e-9 <= rest.x <= high + 1e-9, (x0, theta, rest)
