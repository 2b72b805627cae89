"""Pins and rivets by shape, not only by name (issue 19 item 1, session 5). The parts are
made with trimesh (`bolted.py`) and carry neutral names (part_1, part_2, ...)."""

from __future__ import annotations

import pytest
import trimesh

from hyperarc.cad.bodies import Body
from hyperarc.cad.fasteners import fasten_import
from hyperarc.cad.model import ImportOptions, derive_model
from hyperarc.readwrite import assembly_from_document

from .bolted import _at, _box, pinned_plates, set_rivet, unset_rivet


def _fastened(bodies, mode="keep"):
    model = derive_model(bodies, ImportOptions())
    return fasten_import(bodies, model.document(), size=model.size, fasteners=mode)


def _kinds(done) -> dict[str, tuple[str, str]]:
    return {f.part: (f.kind, f.reason) for f in done.recognition.fasteners}


def test_a_slender_cylinder_in_bores_of_two_parts_is_a_pin() -> None:
    bodies = pinned_plates()
    kept = _fastened(bodies)
    kind, reason = _kinds(kept)["part_3"]
    assert kind == "pin"
    assert reason == (
        "shape: a straight cylinder 3.9 diameters long, no head, in coaxial bores of part_1, part_2"
    )
    # keep: a pin stays a part and joins nothing (it slides out along its axis).
    assert assembly_from_document(kept.document).attachments == ()
    attached = assembly_from_document(_fastened(bodies, "attach").document)
    assert attached.parts == ("part_1", "part_2")
    assert [(a.kind, a.releasable) for a in attached.attachments] == [("pin", True)]


def test_a_tube_or_a_short_plug_is_no_pin() -> None:
    lower, upper, _ = pinned_plates()
    outer = _at(trimesh.creation.cylinder(radius=0.5, height=4.0, sections=48), 0, 0, 1.0)
    bore = _at(trimesh.creation.cylinder(radius=0.3, height=6.0, sections=48), 0, 0, 1.0)
    tube = trimesh.boolean.difference([outer, bore], engine="manifold")
    assert _kinds(_fastened((lower, upper, Body("part_3", tube)))) == {}
    # In one bore only (the plug does not reach the upper plate): it locates nothing.
    plug = _at(trimesh.creation.cylinder(radius=0.5, height=3.0, sections=48), 0, 0, -0.5)
    assert _kinds(_fastened((lower, upper, Body("part_3", plug)))) == {}


@pytest.mark.parametrize(("make", "evidence"), [
    (set_rivet, "shape: a cylinder with a head on both ends through part_1, part_2"),
    (unset_rivet, "shape: a cylinder with a round head through part_1, part_2, its tail free"),
])  # fmt: skip
def test_a_headed_cylinder_joining_plates_is_a_permanent_rivet(make, evidence: str) -> None:
    bodies = make()
    kept = _fastened(bodies)
    assert _kinds(kept) == {"part_3": ("rivet", evidence)}
    assert kept.recognition.threads == ()  # no screw thread into the lower plate
    (rivet,) = assembly_from_document(kept.document).attachments
    assert rivet.kind == "rivet" and not rivet.releasable
    attached = assembly_from_document(_fastened(bodies, "attach").document)
    assert attached.parts == ("part_1", "part_2")
    assert [(a.kind, a.releasable) for a in attached.attachments] == [("rivet", False)]


def test_a_hex_head_with_a_free_tail_is_a_bolt_missing_its_nut() -> None:
    done = _fastened(unset_rivet(sections=6))
    assert {p: k for p, (k, _) in _kinds(done).items()} == {"part_3": "bolt"}
    assert assembly_from_document(done.document).attachments == ()


def test_a_square_block_with_a_bore_around_a_shaft_is_no_nut() -> None:
    # A housing pressed on a shaft (the corpus's press_fit, made again here): a ring around
    # a cylinder, squat and not too wide, but square. Hexagonal, the same block is a nut.
    base = _box((-30, -30, -5), (30, 30, 0))
    bore = _at(trimesh.creation.cylinder(radius=9.75, height=40, sections=96), 0, 0, 10)
    shaft = _at(trimesh.creation.cylinder(radius=10.0, height=38, sections=64), 0, 0, 21)
    square = trimesh.boolean.difference([_box((-20, -20, 0), (20, 20, 20)), bore], "manifold")
    bodies = (Body("part_1", base), Body("part_2", square), Body("part_3", shaft))
    done = _fastened(bodies)
    assert _kinds(done) == {} and done.recognition.threads == ()
    prism = _at(trimesh.creation.cylinder(radius=17.0, height=20, sections=6), 0, 0, 10)
    hexagon = trimesh.boolean.difference([prism, bore], engine="manifold")
    done = _fastened((bodies[0], Body("part_2", hexagon), bodies[2]))
    assert _kinds(done)["part_2"][0] == "nut"
