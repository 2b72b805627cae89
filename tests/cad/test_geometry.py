"""Contacts, free lists and blocking on small exact shapes (seed section II's two analyses)."""

from __future__ import annotations

import pytest

from hyperarc.andor import generate
from hyperarc.cad.model import ImportOptions, cube_directions, derive_model
from hyperarc.plans.counting import count_solution_trees

from .shapes import clamp_and_block, peg_in_ring, stack


def hits(model, direction: str, mover: str) -> set[str]:
    return set(model.blocking.get(direction, {}).get(mover, []))


def free_of(model, mover: str, other: str) -> set[str]:
    """Directions along which `mover` can start to leave `other` (either contact order)."""
    directions = model.direction_set()
    for c in model.contacts:
        if (c.first, c.second) == (mover, other):
            return set(c.free)
        if (c.first, c.second) == (other, mover):
            # `other` leaves `mover` along d exactly when `mover` leaves `other` along -d.
            return {directions.names[directions.opposite[directions.index(d)]] for d in c.free}
    raise AssertionError(f"no contact {mover}-{other}")


def test_locally_free_but_globally_blocked_imports_and_plans():
    model = derive_model(clamp_and_block(), ImportOptions())
    assert len(model.contacts) == 1
    # Local analysis: the block rests on the lower arm, so only -z pushes into it.
    assert free_of(model, "block", "clamp") == {"+x", "-x", "+y", "-y", "+z"}
    # Global analysis: +z runs into the upper arm, -x into the back of the C.
    assert hits(model, "+z", "block") == {"clamp"}
    assert hits(model, "+x", "clamp") == {"block"}  # i.e. the block hits it along -x
    assert hits(model, "+y", "block") == set()
    assembly = model.assembly()
    graph = generate(assembly)
    assert count_solution_trees(graph) == 1  # it still comes apart: along +x


def test_sliding_peg_is_free_along_its_axis_despite_mismatched_tessellations():
    model = derive_model(peg_in_ring(peg_sections=32, ring_sections=48), ImportOptions())
    assert free_of(model, "peg", "ring") == {"+z", "-z"}
    assert hits(model, "+z", "peg") == set() and hits(model, "+z", "ring") == set()
    assert hits(model, "+x", "peg") == {"ring"} and hits(model, "+y", "ring") == {"peg"}


def test_touching_faces_are_contacts_not_collisions():
    model = derive_model(stack(), ImportOptions())
    pairs = {frozenset((c.first, c.second)) for c in model.contacts}
    assert pairs == {frozenset(("base", "plate")), frozenset(("plate", "cube"))}
    # Resting on each other: only moving down pushes in; sideways the faces slide.
    assert hits(model, "+x", "cube") == set() and hits(model, "+x", "plate") == set()
    assert hits(model, "+z", "base") == {"plate", "cube"}
    assert hits(model, "+z", "plate") == {"cube"}


def test_a_larger_tolerance_turns_a_thin_overlap_into_no_collision():
    # The cube sinks 1% of its height into the plate: a collision at the default tolerance
    # (blocked sideways), none once the tolerance is wider than the overlap.
    bodies = stack()
    bodies[2].mesh.apply_translation((0, 0, -0.01))
    strict = derive_model(bodies, ImportOptions(tolerance=5e-4))
    loose = derive_model(bodies, ImportOptions(tolerance=5e-3))
    assert hits(strict, "+x", "cube") == {"plate"}
    assert hits(loose, "+x", "cube") == set()


@pytest.mark.parametrize("count, total", [(6, 6), (14, 14), (26, 26)])
def test_cube_direction_sets(count, total):
    model = derive_model(stack(), ImportOptions(directions=count))
    assert len(model.direction_set()) == total
    assert len(cube_directions(count)) == total - 6
    # The cube resting on the plate can start to leave along every direction that does not
    # go down: sideways (slides) and every upward one.
    vectors = dict(
        zip(model.direction_set().names, (d.vector for d in model.direction_set()), strict=True)
    )
    expected = {name for name, v in vectors.items() if v[2] >= 0}
    assert free_of(model, "cube", "plate") == expected


def test_diagonal_vectors_are_named_and_closed_under_negation():
    model = derive_model(stack(), ImportOptions(directions=((1, 1, 0), (0, 0, 1))))
    names = model.direction_set().names
    assert "d1" in names and "-d1" in names and "d2" not in names  # +z is an axis already
