"""Feeder design: the designed fence sequence aligns every orientation under the map model."""

import itertools
import math
from pathlib import Path

import numpy as np
import pytest

from hyperarc.configmap import CircleSet
from hyperarc.errors import InputError
from hyperarc.manipulation.fences import Conveyor, feeder_layout
from hyperarc.manipulation.fences.feeder import NoDesign, check_fence_length, design_feeder
from hyperarc.readwrite.part_file import load_part

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "parts"
MINE = ["rectangle.yaml", "l_bracket.yaml", "pinwheel.yaml", "irregular20.yaml"]


def _propagate(design, theta0):
    """The set of orientations a part starting at theta0 may have after each fence."""
    maps = design.fence_maps()
    lo, hi = maps[0].band(theta0)
    s = CircleSet.from_arcs([(lo, hi)], maps[0].period)
    for m in maps[1:]:
        s = m.image(s)
    return s


def _outside_exclusion(design, theta):
    fam = design.fence_maps()[0].family
    psi = design.fences[0].push_angle
    eps = max(2.0 * fam.bounds.width, 0.0)
    rel = np.mod(theta - psi - fam.bounds.push.unstable, fam.period)
    dist = np.minimum(rel, fam.period - rel)
    return bool(np.all(dist > eps))


@pytest.mark.parametrize("name", MINE)
@pytest.mark.parametrize(("ideal", "friction"), [(True, 0.0), (False, 0.0), (False, 20.0)])
def test_designed_feeder_aligns_every_input_orientation(name, ideal, friction):
    part = load_part(EXAMPLES / name)
    length = None if ideal else 10 * part.radius
    conveyor = Conveyor(friction_angle=math.radians(friction))
    design = design_feeder(part, conveyor, fence_length=length, angles=60)
    lo, hi = design.final_orientation
    assert hi - lo <= math.radians(5.0) + 1e-12
    assert len(design.fences) >= 1
    sides = [f.side for f in design.fences]
    assert all(a != b for a, b in itertools.pairwise(sides)), "fences must alternate sides"
    final = CircleSet.from_arcs([(lo, hi)], part.period)
    checked = 0
    for theta in np.linspace(0, 2 * math.pi, 721, endpoint=False):
        if not _outside_exclusion(design, theta):
            continue
        reached = _propagate(design, theta)
        assert (reached & final) == reached, (theta, str(reached), str(final))
        checked += 1
    assert checked > 650


def test_design_is_no_longer_than_the_exhaustive_search():
    part = load_part(EXAMPLES / "l_bracket.yaml")
    grouped = design_feeder(part, angles=24)
    exact = design_feeder(part, angles=24, grouping=False)
    assert len(exact.fences) <= len(grouped.fences)
    # Grouping explores far fewer nodes.
    assert len(grouped.search.nodes) < len(exact.search.nodes)


def test_search_tree_records_pruned_and_grouped_branches():
    part = load_part(EXAMPLES / "irregular20.yaml")
    design = design_feeder(part, angles=60)
    statuses = {n.status for n in design.search.nodes}
    assert {"expanded", "goal", "pruned"} <= statuses
    assert any(n.operation is not None and n.operation.group for n in design.search.nodes)


def test_symmetric_part_is_aligned_modulo_its_symmetry():
    part = load_part(EXAMPLES / "pinwheel.yaml")
    design = design_feeder(part, angles=40, fence_length=10 * part.radius)
    assert math.isclose(design.as_dict()["symmetry_period"], math.pi / 2)
    assert design.final_orientation[1] - design.final_orientation[0] <= math.radians(5)


def test_no_design_within_limits_is_said_clearly():
    part = load_part(EXAMPLES / "l_bracket.yaml")
    with pytest.raises(
        NoDesign, match=r"no feeder design within the limits.*up to 1 fences, and none aligns it"
    ):
        design_feeder(part, angles=20, max_fences=1)


def test_too_short_fence_and_impossible_limits_are_input_errors():
    part = load_part(EXAMPLES / "rectangle.yaml")
    with pytest.raises(InputError, match="too short"):
        check_fence_length(part, 2 * part.radius)
    with pytest.raises(InputError, match="impossible angle limits"):
        design_feeder(
            part, Conveyor(min_fence_angle=math.radians(40), max_fence_angle=math.radians(30))
        )
    with pytest.raises(InputError, match="impossible angle limits"):
        design_feeder(part, Conveyor(friction_angle=math.radians(80)))


def test_layout_alternates_and_follows_the_belt():
    part = load_part(EXAMPLES / "rectangle.yaml")
    design = design_feeder(part, fence_length=10 * part.radius, angles=40)
    segs = feeder_layout(part, design.fences, design.conveyor)
    for s in segs:
        length = math.dist(s.upstream, s.downstream)
        assert length == pytest.approx(s.fence.length)
        # Downstream ends lie further along the belt (+x) than upstream ends.
        assert s.downstream[0] > s.upstream[0]
    for f in design.fences:
        assert design.conveyor.usable(f.push_angle)


def test_turning_the_belt_turns_the_design():
    """Everything is relative to the belt: a belt turned by beta turns every angle by beta."""
    part = load_part(EXAMPLES / "l_bracket.yaml")
    base = design_feeder(part, angles=30)
    beta = math.radians(90.0)
    turned = design_feeder(part, Conveyor(belt_angle=beta), angles=30)
    assert [f.side for f in turned.fences] == [f.side for f in base.fences]
    for a, b in zip(base.fences, turned.fences, strict=True):
        assert math.isclose((b.push_angle - a.push_angle) % (2 * math.pi), beta, abs_tol=1e-9)
    shift = (turned.final_orientation[0] - base.final_orientation[0]) % (2 * math.pi)
    assert math.isclose(shift, beta, abs_tol=math.radians(0.3))


def test_search_states_are_code_set_states_carrying_the_last_fence_side():
    """The feeder searches on configmap's `CodeSetState`: ``set`` is the orientations, ``codes``
    the flush edges, ``context`` the side of the fence that made the state."""
    from hyperarc.configmap import CodeSetState

    part = load_part(EXAMPLES / "l_bracket.yaml")
    design = design_feeder(part, angles=60)
    nodes = design.search.nodes
    assert all(isinstance(n.state, CodeSetState) for n in nodes)
    root = nodes[0].state
    assert root.set.is_full() and root.context is None and str(root) == "all"
    for n in nodes[1:]:
        assert n.state.context == n.operation.fence.side
        assert n.state.codes and str(n.state).startswith("{")
        parent = nodes[n.parent].state
        assert n.state.context != parent.context
    assert design.states == tuple(n.state.set for n in design.search.path())
