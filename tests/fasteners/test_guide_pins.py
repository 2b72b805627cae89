"""A headed cylinder that clamps nothing is a guide pin, not a bolt: the shear mold's 8_001 and
9_001 (a round collar, 5 diameters long, bare for 2 diameters between the plate they are
fixed in and the block that slides on them) were bolts screwed into 1_001 (fasteners.md,
session 5). A bolt or screw presses the parts between its head and its thread together, so
nothing along its shank is bare between them. Parts made with trimesh, neutral names."""

from __future__ import annotations

from pathlib import Path

import pytest
import trimesh

import hyperarc
from hyperarc.cad.bodies import Body
from hyperarc.cad.fasteners import fasten_import
from hyperarc.cad.model import ImportOptions, derive_model
from hyperarc.readwrite import assembly_from_document

from .bolted import _at, _box

MOLD = (
    Path(__file__).resolve().parents[2].parent
    / "shared/data/aplan-benchmark/004_shear_mold/asm_shear_mold.step"
)


def _hole(radius: float):
    return _at(trimesh.creation.cylinder(radius=radius, height=40, sections=48), 0, 0, 0)


def collared(block_bottom: float, collar_sections: int = 48) -> tuple[Body, ...]:
    """A plate (z 0..2) with a bore the shank (radius 1) fits, a block from `block_bottom`
    to 3 above it with a bore 0.05 wider, and the cylinder through both: its collar (radius
    1.4, 0.5 high) on the block's top, its tip flush with the plate's underside. With the
    block on the plate (`block_bottom` 2) it is a round-headed screw clamping the block; with
    the block higher up the shank runs bare between them."""
    top = block_bottom + 3
    plate = trimesh.boolean.difference(
        [_box((-5, -4, 0), (5, 4, 2)), _hole(1.0)], engine="manifold"
    )
    block = trimesh.boolean.difference(
        [_box((-4, -3, block_bottom), (4, 3, top)), _hole(1.05)], engine="manifold"
    )
    shank = _at(trimesh.creation.cylinder(radius=1.0, height=top, sections=48), 0, 0, top / 2)
    collar = _at(
        trimesh.creation.cylinder(radius=1.4, height=0.5, sections=collar_sections),
        0,
        0,
        top + 0.25,
    )
    pin = trimesh.boolean.union([shank, collar], engine="manifold")
    return (Body("part_1", plate), Body("part_2", block), Body("part_3", pin))


def _fastened(bodies, mode="keep"):
    model = derive_model(bodies, ImportOptions())
    return fasten_import(bodies, model.document(), size=model.size, fasteners=mode)


def _kinds(done) -> dict[str, tuple[str, str]]:
    return {f.part: (f.kind, f.reason) for f in done.recognition.fasteners}


def test_a_collared_cylinder_bare_between_its_parts_is_a_guide_pin() -> None:
    done = _fastened(collared(block_bottom=5))
    kind, reason = _kinds(done)["part_3"]
    assert kind == "pin", reason
    assert reason.startswith("shape: a straight cylinder 4.2 diameters long with a round collar")
    assert reason.endswith("it clamps nothing (a guide pin)")
    assert "bare for 1.5 diameters" in reason  # z 2..5 over a diameter of 2
    assert done.recognition.threads == ()
    # keep: a pin joins nothing; the block slides off along the pin, the pin out of the plate
    assembly = assembly_from_document(done.document)
    assert assembly.attachments == ()
    assert hyperarc.count_solution_trees(hyperarc.generate(assembly)) > 0


def test_the_same_cylinder_clamping_the_block_on_the_plate_stays_a_screw() -> None:
    done = _fastened(collared(block_bottom=2))
    kind, reason = _kinds(done)["part_3"]
    assert kind == "bolt", reason
    assert [(t.turning, t.partner) for t in done.recognition.threads] == [("part_3", "part_1")]


def test_a_hexagonal_head_is_for_a_wrench_so_a_bolt_even_when_bare() -> None:
    done = _fastened(collared(block_bottom=5, collar_sections=6))
    assert _kinds(done)["part_3"][0] == "bolt"


@pytest.mark.slow
@pytest.mark.skipif(not MOLD.exists(), reason="the APLAN benchmark data (../shared) is absent")
def test_the_shear_molds_guide_pins_are_pins() -> None:
    from hyperarc.cad.fasteners import fasten_cad
    from hyperarc.cad.model import import_cad

    model = import_cad(MOLD, use_cache=False)
    done = fasten_cad(str(MOLD), model)
    kinds = {f.part: f.kind for f in done.recognition.fasteners}
    assert kinds == {"8_001": "pin", "9_001": "pin"}
    assert done.recognition.threads == ()
    assembly = assembly_from_document(done.document, source=str(MOLD))
    assert assembly.attachments == ()
    # no fastener changes the mold's plans: the same count as the bare geometry's
    bare = hyperarc.count_solution_trees(hyperarc.generate(model.assembly()))
    assert hyperarc.count_solution_trees(hyperarc.generate(assembly)) == bare
