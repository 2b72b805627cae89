"""Fence maps plug into the generic search through `MapOperation` (the interface issue 5 uses)."""

import math
from pathlib import Path

from hyperarc.configmap import CircleSet, CodeSetState, MapOperation, breadth_first_plan, set_key
from hyperarc.manipulation.fences import Conveyor, Fence, fence_family
from hyperarc.readwrite.part_file import load_part

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "parts"


def test_map_operations_over_ideal_fences_find_an_aligning_sequence():
    part = load_part(EXAMPLES / "rectangle.yaml")
    conveyor = Conveyor()
    fences = [
        Fence(conveyor.push_angle(side, math.radians(d)), side, None)
        for side in ("left", "right")
        for d in (15, 35, 55)
    ]
    fam = fence_family(part, conveyor, fences)
    ops = [
        MapOperation(f"{f.side}{k}", fam.fence_map(k), exact_sets=True)
        for k, f in enumerate(fences)
    ]
    # Start from a set that avoids every fence's unstable orientations by a margin: an arc.
    start = CodeSetState(CircleSet.from_arcs([(0.3, 1.2)], part.period))
    result = breadth_first_plan(
        start,
        ops,
        goal=lambda s: s.set.hull_width() <= math.radians(1),
        key=lambda s: set_key(s.set),
        max_depth=4,
    )
    assert result.found
    # Replaying the plan with the maps' images reaches the goal set.
    s = start.set
    for op in result.plan:
        s = op.map.image(s)
    assert s.hull_width() <= math.radians(1)
    assert s == result.goal.state.set


def test_code_set_semantics_band_of_a_fence_map_is_near_its_stable_orientation():
    part = load_part(EXAMPLES / "rectangle.yaml")
    conveyor = Conveyor()
    psi = conveyor.push_angle("left", math.radians(30))
    fmap = fence_family(part, conveyor, [Fence(psi, "left", None)]).fence_map(0)
    codes = fmap.code_image(CircleSet.full(part.period))
    assert len(codes) == 2
    bands = fmap.band_set(codes)
    # Ideal fence: each band is one stable orientation.
    assert bands.measure() == 0 and bands.arc_count() == 2


def test_symbolic_fence_maps_multiply_conservatively():
    from hyperarc.configmap import Grid, compose, product
    from hyperarc.manipulation.fences import symbolic_fence_map

    part = load_part(EXAMPLES / "l_bracket.yaml")
    conveyor = Conveyor()
    fences = [
        Fence(conveyor.push_angle("right", math.radians(40)), "right", 8 * part.radius),
        Fence(conveyor.push_angle("left", math.radians(25)), "left", 8 * part.radius),
    ]
    fam = fence_family(part, conveyor, fences)
    g1, g2 = fam.fence_map(0).grid_map(360), fam.fence_map(1).grid_map(360)
    s1, s2 = symbolic_fence_map(fam.fence_map(0), 360), symbolic_fence_map(fam.fence_map(1), 360)
    grid = Grid.circle(360)
    assert not (g1.relation & ~s1.to_grid_map(grid, grid).relation).any()
    grid_product = compose(g1, g2)
    symbolic_product = product(s1, s2).to_grid_map(grid, grid)
    assert not (grid_product.relation & ~symbolic_product.relation).any()
    assert len(s1.outputs) >= 2
