"""Parts screwed on each other with no fastener between them (a cap on a jar's neck, a bulb
in its socket, a retaining ring in a housing's mouth): the import recognises the pair as a
thread, frees its unscrew sense and names it, and leaves a press fit alone."""

from __future__ import annotations

from pathlib import Path

import pytest
import trimesh

from hyperarc.andor import generate
from hyperarc.cad import import_cad
from hyperarc.cad.fasteners import fasten_cad
from hyperarc.readwrite import assembly_from_document

CORPUS = Path(__file__).resolve().parents[1] / "cad" / "corpus"


def _cylinder(radius: float, low: float, high: float) -> trimesh.Trimesh:
    mesh = trimesh.creation.cylinder(radius=radius, height=high - low, sections=64)
    mesh.apply_translation((0, 0, (low + high) / 2))
    return mesh


def jar_and_cap(folder: Path) -> Path:
    """A jar (radius 10, z 0 to 20) whose neck (core radius 5.7) carries nine thread ridges
    of radius 6.3, and a cap (radius 8, z 20 to 32) whose bore of radius 6.0 stops at z 30:
    the ridges reach 0.3 into the cap (a thread drawn with its crests in the other's wall,
    as rings, not a helix) and the cap closes over the neck's end."""
    ridges = [_cylinder(6.3, 20.5 + k, 21.0 + k) for k in range(9)]
    jar = trimesh.boolean.union(
        [_cylinder(10, 0, 20), _cylinder(5.7, 19.9, 30), *ridges], engine="manifold"
    )
    cap = trimesh.boolean.difference(
        [_cylinder(8, 20, 32), _cylinder(6.0, 19, 30)], engine="manifold"
    )
    folder.mkdir()
    jar.export(folder / "jar.stl")
    cap.export(folder / "cap.stl")
    return folder


@pytest.fixture(scope="module")
def jar(tmp_path_factory) -> tuple[Path, object]:
    folder = jar_and_cap(tmp_path_factory.mktemp("screw") / "jar")
    return folder, import_cad(folder, use_cache=False)


def _contact(document: dict, first: str, second: str) -> dict:
    return next(c for c in document["contacts"] if c["parts"] == [first, second])


def test_the_derived_cap_is_locked_on_the_neck(jar) -> None:
    # What the import derives before any recognition: the ridges block the cap both ways.
    _, model = jar
    contact = _contact(model.document(), "cap", "jar")
    assert contact["free"] == [] and contact["depth"] > 0.25


def test_a_cap_screwed_on_a_neck_is_a_thread_that_unscrews_up(jar) -> None:
    folder, model = jar
    done = fasten_cad(str(folder), model)
    assert done.document["attachments"] == [
        {"parts": ["cap", "jar"], "kind": "thread", "axis": "+z", "name": "cap on jar"}
    ]
    assert _contact(done.document, "cap", "jar")["free"] == ["+z"]
    (thread,) = done.recognition.threads
    assert thread.turning == "cap" and thread.partner == "jar" and thread.helix is None
    assert "no head, nut or washer" in thread.reason and "leaves one way only" in thread.reason
    comments = done.recognition.comments()
    assert comments[0].startswith("# fasteners: none recognised")
    assert any(line.startswith("#   thread: cap on jar, unscrews along +z") for line in comments)
    assert done.trapped == ()
    assembly = assembly_from_document(done.document)
    graph = generate(assembly)
    # The pair parts by unscrewing: the cap up off the jar, or the jar down out of it.
    splits = {(graph.assembly.node_name(h.moving), h.directions) for h in graph.hyperarcs()}
    assert splits and splits <= {("cap", ("+z",)), ("jar", ("-z",))}


def test_a_plug_screwed_into_a_blind_socket_turns_out_of_it(tmp_path) -> None:
    # The inner part turns this time (the smaller): a ridged plug in a socket's blind bore.
    ridges = [_cylinder(6.3, 8.5 + k, 9.0 + k) for k in range(8)]
    plug = trimesh.boolean.union([_cylinder(5.7, 8, 18), *ridges], engine="manifold")
    socket = trimesh.boolean.difference(
        [_cylinder(12, 0, 18), _cylinder(6.0, 8, 19)], engine="manifold"
    )
    folder = tmp_path / "socket"
    folder.mkdir()
    plug.export(folder / "plug.stl")
    socket.export(folder / "socket.stl")
    model = import_cad(folder, use_cache=False)
    assert _contact(model.document(), "plug", "socket")["free"] == []
    done = fasten_cad(str(folder), model)
    assert done.document["attachments"] == [
        {"parts": ["plug", "socket"], "kind": "thread", "axis": "+z", "name": "plug on socket"}
    ]
    assert "screwed in it" in done.recognition.threads[0].reason
    assert _contact(done.document, "plug", "socket")["free"] == ["+z"]


def test_attach_keeps_both_parts_and_the_thread(jar) -> None:
    folder, model = jar
    keep = fasten_cad(str(folder), model).document
    attach = fasten_cad(str(folder), model, fasteners="attach").document
    assert attach["parts"] == ["cap", "jar"]
    assert attach["attachments"] == keep["attachments"]
    assert attach["contacts"] == keep["contacts"]


def test_off_recognises_nothing(jar) -> None:
    folder, model = jar
    done = fasten_cad(str(folder), model, fasteners="off")
    assert done.recognition.threads == () and not done.document.get("attachments")
    assert _contact(done.document, "cap", "jar")["free"] == []


def test_a_press_fit_stays_a_press_fit() -> None:
    # A shaft pressed through a housing's bore overlaps it as a thread would, but slides
    # out along its axis already: nothing is screwed.
    folder = CORPUS / "press_fit"
    model = import_cad(folder, use_cache=False)
    done = fasten_cad(str(folder), model)
    assert done.recognition.threads == ()
    assert not done.document.get("attachments")
    assert done.document["contacts"] == model.document()["contacts"]
    assert "depth" in _contact(done.document, "housing", "shaft")
