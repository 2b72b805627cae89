"""The pusher of tests/cad/corpus/push_device (issue 21 item 3, session 9): a public 67-solid
Onshape export (CC0) of a lead-screw pusher, the first real product of about the 32-part
pump's size the repository keeps. What its import gets right is tested here; docs/cad.md
says what it still gets wrong.

Its default import (fasteners kept) plans by AO* (67 parts, no trapped group); before session
9's nut-sense fix five nuts were sent off into their bolt's head and none was found, and
before session 10's contact-depth fix the 1 mm ring `Pm:V` locked on its bolt `b:V`, grouping
four parts. Its fasteners attached (APLAN's way: 19 parts), it plans and
the plan replays collision-free."""

from __future__ import annotations

import warnings
from collections import Counter
from pathlib import Path

import pytest

import hyperarc
from hyperarc.cad.fasteners import fasten_cad, imported_assembly
from hyperarc.cad.model import import_cad
from hyperarc.cad.replay import replay_cad
from hyperarc.plans.aostar import ao_star
from hyperarc.plans.costs import resolve_cost
from hyperarc.readwrite import assembly_from_document

PATH = Path(__file__).resolve().parent / "corpus" / "push_device" / "push_device.step"

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def model():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # 51 overlaps and 3 open end plates, each a warning
        return import_cad(PATH, use_cache=False)


@pytest.fixture(scope="module")
def kept(model):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return fasten_cad(str(PATH), model, fasteners="keep")


def test_every_solid_is_a_part_and_the_fasteners_are_found(model, kept) -> None:
    assert len(model.parts) == 67
    kinds = Counter(f.kind for f in kept.recognition.fasteners)
    assert kinds == {"bolt": 15, "washer": 19, "nut": 13, "rivet": 1}
    assert len(kept.recognition.threads) == 22
    # the body's and the end plates' eight screws run along y; the carriage's bolts along z
    axes = Counter(t.axis[1] for t in kept.recognition.threads if t.axis is not None)
    assert axes == {"y": 9, "z": 13}


def test_the_nut_blocks_nuts_drawn_at_the_minor_diameter_unscrew(kept) -> None:
    """Each hex nut's bore overlaps its M5 shank (the threads' engagement); the nut still
    unscrews off along the axis, so the nut block and its two bolts are no trapped group
    (before session 9 they were, and the block could never leave the carriage plate)."""
    contacts = {frozenset(c["parts"]): c for c in kept.document["contacts"] if isinstance(c, dict)}
    for nut, bolt in (("Ħ:V", "u:V"), ("Ђ_:V", "V#14")):
        thread = next(t for t in kept.recognition.threads if (t.turning, t.partner) == (nut, bolt))
        assert thread.helix is None and thread.axis == "+z"
        contact = contacts[frozenset((nut, bolt))]
        assert contact["depth"] > 0
        leaves = "+z" if contact["parts"][0] == nut else "-z"
        assert leaves in contact["free"]
    grouped = {p for members in kept.groups.values() for p in members}
    assert not grouped & {"Pʦ:V", "Ħ:V", "Ђ_:V", "u:V", "V#14"}


def test_each_nut_on_the_carriage_unscrews_away_from_its_bolts_head(kept) -> None:
    """The carriage's four bolts have their heads at -z and a second nut mid-shank, nearer
    the head than the tip: each of the 13 nuts along z leaves along +z, the sense in which
    it does not hit its bolt (before session 9's threadsign fix five were sent into the head,
    V#15 locked on V#5, and the default import had no plan)."""
    along_z = {
        (t.turning, t.partner): t.axis
        for t in kept.recognition.threads
        if t.axis is not None and t.axis[1] == "z"
    }
    assert len(along_z) == 13 and set(along_z.values()) == {"+z"}
    blocking = kept.document["blocking"]
    for nut, bolt in along_z:
        assert bolt not in blocking.get("+z", {}).get(nut, []), nut
        assert nut not in blocking.get("-z", {}).get(bolt, []), nut


def test_the_default_import_plans_by_ao_star(model) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assembly = imported_assembly(PATH, model)
    assert assembly.n_parts == 67  # every solid a part: no trapped group (64 before)
    result = ao_star(assembly, resolve_cost("operations", assembly))
    assert result.plan is not None


def test_no_part_of_the_pusher_is_trapped(kept) -> None:
    """The 1 mm ring `Pm:V` overlaps its bolt's shank by the tessellations' chords (~10 µm);
    its flat faces' rims inside the shank took the depth of the ray along the axis (13 mm, to
    the bolt's far end) and it locked (free []) until session 10 measured such a rim's
    depth beside the face (contacts.py). It now slides along the bolt's axis both ways; on
    the shank the standoff nut `Pl:V` below it and the stack above it (`V#18` up to the tip
    nut `P:V#1`) hold it, and it comes off along +z once that stack is off."""
    assert kept.trapped == ()
    contacts = {frozenset(c["parts"]): c for c in kept.document["contacts"] if isinstance(c, dict)}
    ring = contacts[frozenset(("Pm:V", "b:V"))]
    assert set(ring["free"]) == {"+z", "-z"} and 0 < ring["depth"] < 2e-5
    blocking = kept.document["blocking"]
    # along +z the ring clears its bolt; the bolt along +z brings its head into the ring
    assert "b:V" not in blocking["+z"]["Pm:V"] and "Pm:V" in blocking["+z"]["b:V"]


def test_with_fasteners_attached_it_plans_and_the_first_plan_replays_clear(model) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        attached = fasten_cad(str(PATH), model, fasteners="attach")
    assembly = assembly_from_document(attached.document, source=str(PATH))
    assert assembly.n_parts == 19
    graph = hyperarc.generate(assembly)
    assert hyperarc.count_solution_trees(graph) >= 1
    done = replay_cad(PATH, assembly=assembly, model=model)
    assert len(done.replay.steps) == 18
    assert done.replay.clear, [s.task for s in done.replay.steps if not s.clear]
