"""A sample's overlap depth where a thin part sits on another whose surface crosses its faces
(issue 21.3: the push device's 1 mm ring `Pm:V` locked on its bolt).

A ring whose bore is the rod's radius, each tessellated with its own number of sections,
overlaps the rod by the chords' difference (a few hundredths of a millimetre here). The rims
of the ring's flat faces then lie inside the rod, and the ray along their normal runs inside
the rod to its far end: before the fix that was their depth, their axial normals were kept,
the sweep along the same rays agreed, and the ring could not slide off its rod.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from hyperarc.andor import generate
from hyperarc.cad.bodies import Body
from hyperarc.cad.contacts import contact_geometry
from hyperarc.cad.geometry import model_size
from hyperarc.cad.model import ImportOptions, derive_model
from hyperarc.plans.counting import count_solution_trees

from .shapes import box
from .test_geometry import free_of, hits

RADIUS = 2.5


def ring_on_rod(rod_sections: int, ring_sections: int) -> tuple[Body, ...]:
    """A rod 26.5 long (an M5 shank) and a 1 mm ring on it, 3 above its middle."""
    rod = trimesh.creation.cylinder(radius=RADIUS, height=26.5, sections=rod_sections)
    ring = trimesh.creation.annulus(r_min=RADIUS, r_max=4.0, height=1.0, sections=ring_sections)
    ring.apply_translation((0, 0, 3.0))
    return (Body("rod", rod), Body("ring", ring))


def chord_gap(sections: int) -> float:
    """How far a circle's chords of `sections` segments lie inside it."""
    return RADIUS * (1 - np.cos(np.pi / sections))


@pytest.mark.parametrize("sections", [(36, 26), (40, 26), (64, 26), (36, 24)])
def test_a_thin_ring_slides_off_a_rod_tessellated_otherwise(sections) -> None:
    model = derive_model(ring_on_rod(*sections), ImportOptions())
    assert free_of(model, "ring", "rod") == {"+z", "-z"}  # before: free [] (each case)
    assert hits(model, "+z", "ring") == set() and hits(model, "+z", "rod") == set()
    # across the axis the rod still holds the ring, both ways
    assert hits(model, "+x", "ring") == {"rod"} and hits(model, "+x", "rod") == {"ring"}
    assert count_solution_trees(generate(model.assembly())) == 1


def test_the_rings_rims_get_the_depth_of_the_chords_not_of_the_rod() -> None:
    bodies = ring_on_rod(36, 26)
    (patch,) = contact_geometry(bodies, 5e-4 * model_size(bodies))
    ring = patch.sides[1]  # the ring's samples (the rod is `first`)
    axial = np.abs(ring.normals[:, 2]) > 0.9
    assert axial.any()
    # before: the flat faces' rims inside the rod had its length ahead (~10 to 16 mm)
    assert ring.depth[axial].max() <= chord_gap(26) + chord_gap(36) + patch.tolerance
    assert 0 < patch.depth <= chord_gap(26) + chord_gap(36)


def test_a_fin_sunk_through_its_thickness_stays_held_sideways() -> None:
    """The cap is for crossings within the sweep's step: a thin plate set 1 unit deep into a
    block (its whole thickness inside) still cannot move across its faces."""
    block = Body("block", box((0, 0, 0), (10, 10, 4)))
    fin = Body("fin", box((4.8, 1, 3), (5.2, 9, 8)))
    model = derive_model((block, fin), ImportOptions())
    assert free_of(model, "fin", "block") == {"+z"}
    assert hits(model, "+x", "fin") == {"block"} and hits(model, "+x", "block") == {"fin"}
