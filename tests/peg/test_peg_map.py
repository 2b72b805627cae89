"""Peg insertion: mechanics, band structure of the map, products and the insertion search."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hyperarc.configmap.discrete import Grid, compose
from hyperarc.configmap.symbolic import product, rectangular_product
from hyperarc.errors import ParameterError
from hyperarc.manipulation import peg

SETUP = peg.PegSetup()
MOVE = peg.CompliantMove()
TILT_RIGHT = peg.CompliantMove(math.radians(30), math.radians(10), 0.5)
TILT_LEFT = peg.CompliantMove(math.radians(-30), math.radians(10), 0.5)


@pytest.fixture(scope="module")
def default_map() -> peg.PegMap:
    return peg.peg_map(SETUP, MOVE)


def test_default_map_has_three_output_and_five_input_bands(default_map: peg.PegMap) -> None:
    assert peg.band_counts(default_map) == (5, 3)
    assert list(default_map.output_labels()) == list(peg.LABELS)
    assert default_map.structure() == peg.DEFAULT_STRUCTURE


def test_default_band_ends_are_the_sight_lines_of_the_cone(default_map: peg.PegMap) -> None:
    # vertical move, sticking landings: the labels change where a cone edge meets a chamfer top
    edge = SETUP.clearance + SETUP.chamfer
    reach = MOVE.start_height * math.tan(MOVE.cone)
    ends = [peg.ends(b)[1] for b in default_map.inputs[:-1]]
    assert ends == pytest.approx(
        [-edge - reach, -edge + reach, edge - reach, edge + reach], abs=1e-6
    )
    left, inserted, right = (peg.ends(b) for b in default_map.outputs)
    assert left[1] == pytest.approx(-edge) and right[0] == pytest.approx(edge)
    assert inserted == pytest.approx((-SETUP.clearance, SETUP.clearance))


def test_every_simulated_rest_lies_in_the_map(default_map: peg.PegMap) -> None:
    rng = np.random.default_rng(3)
    for x0, u in zip(rng.uniform(-2.99, 2.99, 300), rng.uniform(-1, 1, 300), strict=True):
        rest = peg.simulate_direction(SETUP, x0, MOVE.start_height, MOVE.direction + u * MOVE.cone)
        band = next(b for b in default_map.inputs if b.set.contains(x0))
        assert rest.label in default_map.codes(band)
        out_low, out_high = peg.ends(default_map.output(rest.label))
        assert out_low - 1e-9 <= rest.x <= out_high + 1e-9


def test_contact_rules_of_the_generalized_damper() -> None:
    z0 = 1.0
    # inside the friction cone the peg sticks where it lands
    rest = peg.simulate_direction(SETUP, -2.0, z0, math.radians(5))
    assert (rest.x, rest.z, rest.label) == pytest.approx(
        (-2.0 + z0 * math.tan(math.radians(5)), 0.0, peg.MISSED_LEFT)
    ) or (
        rest.label == peg.MISSED_LEFT
        and rest.x == pytest.approx(-2.0 + z0 * math.tan(math.radians(5)))
    )
    # outside it the peg slides toward the hole and drops in
    rest = peg.simulate_direction(SETUP, -2.0, z0, math.radians(25))
    assert rest.label == peg.INSERTED and rest.z == pytest.approx(-SETUP.hole_depth)
    # ... or, sliding away from the hole, ends against the wall
    rest = peg.simulate_direction(SETUP, -2.0, z0, math.radians(-25))
    assert rest.label == peg.MISSED_LEFT and rest.x == pytest.approx(-SETUP.half_span)
    # straight down above the hole: to the bottom
    rest = peg.simulate_direction(SETUP, 0.1, z0, 0.0)
    assert (rest.x, rest.z) == pytest.approx((0.1, -SETUP.hole_depth))
    # without friction even a nearly vertical landing slides
    slippery = peg.PegSetup(mu=0.0)
    assert peg.simulate_direction(slippery, -2.0, z0, math.radians(1)).label == peg.INSERTED


def test_invalid_parameters_are_reported() -> None:
    with pytest.raises(ParameterError) as bad_setup:
        peg.PegSetup(hole_width=0.9)
    assert bad_setup.value.parameter == "hole_width"
    with pytest.raises(ParameterError) as bad_move:
        peg.CompliantMove(direction=math.radians(85))
    assert bad_move.value.parameter == "direction"


def aligned_grid(setup: peg.PegSetup, cells: int = 120) -> Grid:
    """A grid covering the workspace with cell edges just outside the clearance edges +-c.

    Bands of resting positions are closed intervals; an inserted position (``|x| <= c``) and a
    missed one never coincide but can be arbitrarily close, so a cell must not hold both.
    """
    edge = setup.clearance + 0.5e-10
    half = edge * cells / 10  # edges at -half + k * 2 half / cells; k = cells/2 - 5 gives -edge
    assert half >= setup.half_span
    return Grid(-half, half, cells)


@pytest.mark.parametrize(
    ("first", "second"), [(MOVE, MOVE), (TILT_LEFT, TILT_RIGHT), (MOVE, TILT_RIGHT)]
)
def test_symbolic_products_agree_with_discretised_products(first, second) -> None:
    a = peg.peg_map(SETUP, first)
    b = peg.sequel_map(SETUP, peg.peg_map(SETUP, second))
    ours = peg.sequence_product(a, b)
    exact = product(a, b)
    seed_rule = rectangular_product(a, b)
    # the seed's code-set rule gives every input band the labels of the exact symbolic product
    for band in a.inputs:
        labels = {j for i, j in exact.pairs if i == band.label}
        mid = 0.5 * sum(peg.ends(band))
        assert ours.codes(next(p for p in ours.inputs if p.set.contains(mid))) == labels
        assert {j.label for j in seed_rule.inputs if j.set.contains(mid)} == labels
    # on a fine grid the symbolic product is exactly the discretised product of the two maps
    grid = aligned_grid(SETUP)
    m1 = a.to_grid_map(grid, grid)
    m2 = b.to_grid_map(grid, grid)
    assert np.array_equal(exact.to_grid_map(grid, grid).relation, compose(m1, m2).relation)


@pytest.mark.parametrize(("first", "second"), [(MOVE, MOVE), (MOVE, TILT_RIGHT)])
def test_simulated_two_move_executions_lie_in_the_product(first, second) -> None:
    prod = peg.sequence_map(SETUP, [first, second])
    rng = np.random.default_rng(11)
    c = SETUP.clearance
    for x0 in rng.uniform(-2.99, 2.99, 150):
        u1, u2 = rng.uniform(-1, 1, 2)
        r = peg.simulate_direction(SETUP, x0, first.start_height, first.direction + u1 * first.cone)
        if abs(r.x) > c:  # not inserted: lifted and moved again
            r = peg.simulate_direction(
                SETUP, r.x, second.start_height, second.direction + u2 * second.cone
            )
        band = next(b for b in prod.inputs if b.set.contains(x0))
        assert r.label in prod.codes(band)
        out_low, out_high = peg.ends(prod.output(r.label))
        assert out_low - 1e-9 <= r.x <= out_high + 1e-9


CANDIDATES = peg.candidate_moves([-30, 0, 30], [0.5, 1.5], math.radians(10))


@pytest.fixture(scope="module")
def insertion_plan() -> peg.InsertionPlan:
    return peg.plan_insertion(SETUP, CANDIDATES, max_moves=3)


def test_search_finds_the_shortest_sequence_inserting_from_everywhere(insertion_plan) -> None:
    assert insertion_plan.covered == pytest.approx(2 * SETUP.half_span)
    maps: dict = {}
    full = 2 * SETUP.half_span - 1e-6
    shorter = [(m,) for m in CANDIDATES] + [(a, b) for a in CANDIDATES for b in CANDIDATES]
    shorter = [seq for seq in shorter if len(seq) < len(insertion_plan.moves)]
    for seq in shorter:  # by the same maps, no shorter sequence inserts from everywhere
        covered = sum(b - a for a, b in peg.inserted_range(peg.sequence_map(SETUP, seq, maps)))
        assert covered < full
    assert len(insertion_plan.moves) >= 2


def test_the_plan_inserts_every_simulated_execution(insertion_plan) -> None:
    """The mechanics, not the maps: every start, several directions of every cone."""
    c = SETUP.clearance
    xs = list(np.linspace(-2.999, 2.999, 61))
    for move in insertion_plan.moves:
        nxt = []
        for x in xs:
            if abs(x) <= c:
                nxt.append(x)  # inserted: stays
                continue
            for u in (-1.0, -0.5, 0.0, 0.5, 1.0):
                theta = move.direction + u * move.cone
                nxt.append(peg.simulate_direction(SETUP, x, move.start_height, theta).x)
        xs = sorted(set(np.round(nxt, 12)))
    assert all(abs(x) <= c for x in xs)


def test_a_jam_on_the_far_chamfer_defeats_two_tilted_moves() -> None:
    # tilted left, some pegs stick on the left chamfer; tilted right from there, some stick on
    # the right chamfer: the product says so, and so does the mechanics
    left, right = TILT_LEFT, TILT_RIGHT
    prod = peg.sequence_map(SETUP, [left, right])
    assert peg.MISSED_RIGHT in prod.codes(prod.inputs[0])
    jammed = [
        r
        for x0 in np.linspace(-0.4, 0.4, 81)
        for r in [peg.simulate_direction(SETUP, x0, 0.5, left.direction - left.cone)]
        if r.label == peg.MISSED_LEFT and r.x > -SETUP.clearance - SETUP.chamfer
    ]
    assert jammed
    outcomes = {
        peg.simulate_direction(SETUP, r.x, 0.5, right.direction + u * right.cone).label
        for r in jammed
        for u in np.linspace(-1, 1, 9)
    }
    assert peg.MISSED_RIGHT in outcomes


def test_sweep_shows_where_the_band_structure_changes() -> None:
    edge = SETUP.clearance + SETUP.chamfer
    # the middle (inserted-only) band closes when the cone reaches the chamfer tops
    limit = math.atan(edge / MOVE.start_height)
    grippy = peg.PegSetup(mu=0.45)  # the cone stays in the friction cone on the flat only
    rows = peg.sweep(grippy, MOVE, "cone", [limit - 0.02, limit + 0.02], grid=41)
    assert rows[0][3] == peg.DEFAULT_STRUCTURE
    assert rows[1][3] != peg.DEFAULT_STRUCTURE and rows[1][2] == 3
    # below tan(delta) the friction cone no longer holds every landing: sliding appears
    rows = peg.sweep(
        SETUP, MOVE, "mu", [math.tan(MOVE.cone) + 0.02, math.tan(MOVE.cone) - 0.02], grid=41
    )
    assert rows[0][3] == peg.DEFAULT_STRUCTURE
    assert rows[1][3] != peg.DEFAULT_STRUCTURE
