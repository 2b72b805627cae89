"""Squeeze and push-grasp plans: search vs Goldberg's algorithm, and simulation of the plans."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hyperarc.errors import InputError
from hyperarc.manipulation import grasp as sq
from hyperarc.manipulation.geometry import (
    convex_hull,
    diameter_function,
    part_from_vertices,
    radius_function,
)
from hyperarc.manipulation.grasp import goldberg_plan
from hyperarc.manipulation.grasp.plans import MIN_ROTATION_MARGIN, _clearance
from hyperarc.readwrite.part_file import load_part

PARTS = sorted((Path(__file__).parents[2] / "examples" / "parts").glob("*.yaml"))
DENSE = np.linspace(0.0, 2 * math.pi, 361)[:-1] + 1.234e-4  # off any symmetric boundary


def test_there_are_example_parts() -> None:
    assert any(p.name.startswith("squeeze_") for p in PARTS)


@pytest.mark.parametrize("action", sq.ACTIONS)
@pytest.mark.parametrize("path", PARTS, ids=[p.stem for p in PARTS])
def test_search_plan_length_equals_goldberg(path: Path, action: str) -> None:
    part = load_part(path)
    reference = goldberg_plan(sq.action_function(part, action))
    assert reference is not None
    assert sq.orienting_plan(part, action).length == reference.length


@pytest.mark.parametrize("action", sq.ACTIONS)
@pytest.mark.parametrize("path", PARTS, ids=[p.stem for p in PARTS])
def test_plans_simulated_from_dense_orientations_end_as_promised(path: Path, action: str) -> None:
    part = load_part(path)
    plan = sq.orienting_plan(part, action)
    final = sq.simulate_plan(part, plan, DENSE)
    assert sq.orientation_error(final, plan.final_orientation, plan.period).max() < 1e-6
    # Goldberg's own plan, run through the same mechanics, also orients the part
    f = sq.action_function(part, action)
    ref = goldberg_plan(f)
    assert ref is not None
    ref_plan = sq.OrientingPlan(action, ref.rotations, ref.final_orientation, f.period, ())
    final = sq.simulate_plan(part, ref_plan, DENSE)
    assert sq.orientation_error(final, ref.final_orientation, f.period).max() < 1e-6


def test_rectangle_diameter_maxima_are_the_diagonals() -> None:
    a, b = 3.0, 1.0
    part = part_from_vertices([[0, 0], [a, 0], [a, b], [0, b]])
    f = sq.squeeze_function(part)
    assert f.period == pytest.approx(math.pi)
    diagonal = math.atan2(b, a)
    # the width is largest when a diagonal lies along the squeeze axis
    assert sorted(f.boundaries) == pytest.approx(sorted([diagonal, math.pi - diagonal]))
    # the wide step ends with the long sides against the jaws (width b)
    wide = max(range(f.size), key=lambda k: f.widths()[k])
    assert diameter_function(part, f.values[wide]) == pytest.approx(b)
    assert sq.orienting_plan(part, "squeeze").length == 2


def test_square_is_oriented_by_one_squeeze_up_to_its_symmetry() -> None:
    part = part_from_vertices([[0, 0], [1, 0], [1, 1], [0, 1]])
    plan = sq.orienting_plan(part, "squeeze")
    assert plan.period == pytest.approx(math.pi / 2)
    assert plan.length == 1


def test_push_grasp_breaks_the_squeeze_ambiguity_of_an_asymmetric_part() -> None:
    part = load_part(PARTS[0] if PARTS[0].name.startswith("squeeze_") else
                             next(p for p in PARTS if p.name.startswith("squeeze_")))  # fmt: skip
    assert sq.squeeze_function(part).period == pytest.approx(math.pi)
    assert sq.push_grasp_function(part).period == pytest.approx(2 * math.pi)


@pytest.mark.parametrize("action", sq.ACTIONS)
def test_step_function_agrees_with_the_descent_of_the_mechanics(action: str) -> None:
    rng = np.random.default_rng(7)
    angles = np.sort(rng.uniform(0, 2 * math.pi, 14))
    radii = 1.0 + rng.uniform(0, 0.6, 14)
    part = part_from_vertices(np.c_[radii * np.cos(angles), radii * np.sin(angles)].tolist())
    f = sq.action_function(part, action)
    simulated = sq.simulate_action(part, action, DENSE)
    predicted = np.array([f(t) for t in DENSE])
    assert sq.orientation_error(simulated, 0.0, f.period).shape == DENSE.shape
    assert np.abs((simulated - predicted + f.period / 2) % f.period - f.period / 2).max() < 1e-6


@settings(max_examples=40, deadline=None)
@given(
    st.lists(
        st.tuples(st.floats(-5, 5, allow_nan=False), st.floats(-5, 5, allow_nan=False)),
        min_size=3,
        max_size=12,
        unique=True,
    ),
    st.sampled_from(sq.ACTIONS),
)
def test_search_equals_goldberg_on_random_convex_parts(points, action) -> None:
    try:
        part = part_from_vertices(convex_hull(np.array(points)).tolist())
        f = sq.action_function(part, action)
    except (ValueError, InputError):
        return  # degenerate hull (collinear or a push stable exactly at a squeeze maximum)
    if min(f.widths()) < 1e-6:
        return  # near-degenerate steps: both methods are within the angle tolerance
    reference = goldberg_plan(f)
    assert reference is not None
    try:
        plan = sq.orienting_plan(part, action)
    except ValueError as refusal:
        # A deliberate refusal: the shortest plan turns the gripper to within the margin of a
        # critical rotation. Only right if Goldberg's shortest plan needs such a turn too
        # (hypothesis found a triangle with a 1e-6 rad corner where both do).
        assert "no robust" in str(refusal)
        margin = min(_clearance(f, r) for r in reference.rotations)
        assert margin < MIN_ROTATION_MARGIN, (margin, str(refusal))
        return
    assert plan.length == reference.length


def test_diameter_has_period_pi_and_radius_period_two_pi() -> None:
    part = part_from_vertices([[0, 0], [4, 0], [1, 2.5]])
    t = np.linspace(0, 2 * math.pi, 50)
    assert np.allclose(diameter_function(part, t), diameter_function(part, t + math.pi))
    assert not np.allclose(radius_function(part, t), radius_function(part, t + math.pi))
    # the diameter is the sum of the radii of opposite jaws
    opposite = radius_function(part, t) + radius_function(part, t + math.pi)
    assert np.allclose(diameter_function(part, t), opposite)


@pytest.mark.parametrize("action", sq.ACTIONS)
def test_one_candidate_rotation_stands_for_its_whole_group(action: str) -> None:
    """Grouping: any rotation gives the code set of the candidate between the same criticals."""
    part = load_part(next(p for p in PARTS if p.stem == "squeeze_house"))
    f = sq.action_function(part, action)
    candidates = sorted(sq.candidate_rotations(f))
    crit = sorted({(v - b) % f.period for v in f.values for b in f.boundaries})
    rng = np.random.default_rng(5)
    states = frozenset(range(f.size))
    for beta in rng.uniform(0, f.period, 200):
        if min(abs(sq.circular_difference(beta, c, f.period)) for c in crit) < 1e-7:
            continue
        # the candidate lying between the same two critical rotations
        above = [c for c in crit if c > beta]
        hi = above[0] if above else crit[0] + f.period
        below = [c for c in crit if c < beta]
        lo = below[-1] if below else crit[-1] - f.period
        match = [
            c for c in candidates if lo < c < hi or lo < c + f.period < hi or lo < c - f.period < hi
        ]
        assert len(match) == 1
        for subset in (states, frozenset({0, f.size - 1}), frozenset({f.size // 2})):
            assert sq.transition(f, subset, beta) == sq.transition(f, subset, match[0])


@pytest.mark.parametrize("action", sq.ACTIONS)
def test_plan_search_states_are_code_set_states(action: str) -> None:
    """`act` is `transition` on configmap's `CodeSetState`; its set is the stable orientations
    of its codes, as points on the step function's circle."""
    from hyperarc.configmap import CodeSetState

    part = load_part(next(p for p in PARTS if p.stem == "l_bracket"))
    f = sq.action_function(part, action)
    everything = frozenset(range(f.size))
    start = CodeSetState(f.orientations(everything), everything)
    for rotation in sq.candidate_rotations(f):
        state = sq.act(f, start, rotation)
        assert state.codes == sq.transition(f, everything, rotation)
        assert state.set.period == f.period
        for k in range(f.size):
            assert state.set.contains(f.values[k]) == (k in state.codes)
        assert state.set.measure() == 0.0


def test_a_needle_corner_is_refused_only_when_goldbergs_plan_needs_it_too() -> None:
    """The example hypothesis found: a right triangle with a 1e-6 rad corner."""
    part = part_from_vertices(convex_hull(np.array([(0.0, 0.0), (0.0, 1.0), (1e-6, 0.0)])).tolist())
    f = sq.action_function(part, "push-grasp")
    reference = goldberg_plan(f)
    assert reference is not None and reference.length == 2
    assert min(_clearance(f, r) for r in reference.rotations) < MIN_ROTATION_MARGIN
    with pytest.raises(ValueError, match="no robust push-grasp plan"):
        sq.orienting_plan(part, "push-grasp")
