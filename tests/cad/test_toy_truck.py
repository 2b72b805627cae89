"""The toy truck: one fused body in the assembled STEP file, recovered and planned.

What it takes (see the README): split the body into connected shells (85); leave out the
62 small ones (28 wood screws and 34 scraps of screws the fusion merged into the wood);
count every pair as touching (the drum's pins sit in the supports' holes without facing
surfaces the contact test recognises); add the drum's axis, tilted 20 degrees, as a
direction: along the six axes the drum is locked between its two supports.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from hyperarc.andor import generate
from hyperarc.cad.bodies import read_bodies
from hyperarc.cad.model import ImportOptions, import_cad
from hyperarc.plans.counting import count_solution_trees

TRUCK = (
    Path(__file__).resolve().parents[2].parent
    / "shared/data/aplan-benchmark/008_toy_truck/asm_cement_mixer_truck.stp"
)
DRUM_AXIS = (0.0, 0.9397, -0.342)


@pytest.mark.slow
def test_the_fused_truck_splits_into_shells():
    bodies = read_bodies(TRUCK)  # a single body: split into components automatically
    assert len(bodies) == 85
    assert len({len(b.mesh.faces) for b in bodies if len(b.mesh.faces) == 320}) == 1


@pytest.mark.slow
def test_the_truck_plans_once_screws_are_left_out_and_the_drum_axis_is_a_direction():
    six = import_cad(TRUCK, ImportOptions(drop_small=0.08, all_in_contact=True), use_cache=False)
    assert len(six.parts) == 23 and len(six.dropped) == 62
    assert count_solution_trees(generate(six.assembly())) == 0  # drum locked along the axes
    tilted = ImportOptions(drop_small=0.08, all_in_contact=True, directions=(DRUM_AXIS,))
    model = import_cad(TRUCK, tilted, use_cache=False)
    graph = generate(model.assembly())
    assert graph.n_nodes == 50207 and count_solution_trees(graph) > 0
