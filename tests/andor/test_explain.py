"""Why a node has no feasible split: hand-made examples and the graph as the reference."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings

from hyperarc.andor import generate
from hyperarc.andor.explain import (
    ATTACHMENTS,
    FEASIBLE,
    GLOBAL,
    LOCAL,
    STABILITY,
    explain_dead_ends,
    explain_node,
)
from hyperarc.feasibility import AttachmentCheck, PredicateChecker
from hyperarc.readwrite import assembly_from_document

from .strategies import assembly_documents


def verdict(explanation, task: str):  # type: ignore[no-untyped-def]
    (found,) = [v for v in explanation.verdicts if v.task(explanation.assembly) == task]
    return found


def test_a_part_in_a_clamp_is_stopped_by_global_blocking() -> None:
    clamp = assembly_from_document(
        {
            "parts": ["A", "B"],
            "contacts": [{"parts": ["A", "B"], "free": ["+z"]}],
            "blocking": {"+z": {"A": ["B"]}},
        }
    )
    e = explain_node(clamp, clamp.product)
    assert e.candidates == e.examined == 1 and e.counts == ((GLOBAL, 1),)
    # B moves: it may leave A along -z at the contact (A leaves B along +z), but hits A.
    assert e.summary() == (
        "AB: no split \u2014 B can leave A at its contacts only along -z, and is blocked there: "
        "-z by A"
    )


def test_a_part_boxed_in_is_blocked_along_every_direction() -> None:
    # The example: part S in housing H under cover C; S hits C upward, H elsewhere.
    box = assembly_from_document(
        {
            "parts": ["H", "S", "C"],
            "contacts": [["H", "S"], ["S", "C"], ["H", "C"]],
            "blocking": {
                "+z": {"S": ["C"], "H": ["C"]},
                **{d: {"S": ["H"]} for d in ("-z", "+x", "-x", "+y", "-y")},
            },
        }
    )
    whole = explain_node(box, box.product)
    assert verdict(whole, "HC|S").rejected_by == GLOBAL
    assert verdict(whole, "HC|S").reason == (
        "S is blocked along every direction: +x by H, -x by H, +y by H, -y by H, +z by C, -z by H"
    )
    # The cover comes off along anything but -z (it rests on H and S).
    assert verdict(whole, "HS|C").directions == ("+x", "-x", "+y", "-y", "+z")
    # Once the cover is off, S comes out upward.
    assert verdict(explain_node(box, box.mask("HS")), "H|S").directions == ("+z",)


def test_local_constraints_reject_before_blocking() -> None:
    peg = assembly_from_document(
        {"parts": ["A", "B"], "contacts": [{"parts": ["B", "A"], "free": []}]}
    )
    e = explain_node(peg, peg.product)
    assert e.counts == ((LOCAL, 1),)
    assert e.verdicts[0].reason.startswith("B cannot leave A at its contacts: +x by A, -x by A")


def test_stability_names_the_side_and_the_rule() -> None:
    chain = assembly_from_document(
        {"parts": ["A", "B", "C"], "contacts": [["A", "B"], ["B", "C"]], "unstable": [["A", "B"]]}
    )
    e = explain_node(chain, chain.product)
    assert verdict(e, "AC|B").rejected_by == STABILITY
    assert verdict(e, "AC|B").reason == "AC is not connected through contacts"
    assert verdict(e, "AB|C").reason == "AB is declared unstable"
    assert verdict(e, "A|BC").feasible
    assert e.counts == ((FEASIBLE, 1), (STABILITY, 2))
    assert e.summary() == "ABC: 1 feasible split(s) of 3 candidates"


def test_permanent_joints_are_kept_unless_only_reversible_operations_are_asked() -> None:
    glued = assembly_from_document(
        {
            "parts": ["T", "B"],
            "contacts": [{"parts": ["T", "B"], "free": ["+z"]}],
            "attachments": [{"parts": ["T", "B"], "kind": "glue", "name": "tile glue"}],
        }
    )
    kept = explain_node(glued, glued.product)
    assert kept.verdicts[0].feasible
    assert kept.verdicts[0].reason == (
        "B leaves T along -z; makes the permanent joint tile glue (T\u2013B) (assembly only)"
    )
    strict = explain_node(glued, glued.product, [AttachmentCheck(cut_permanent=False)])
    assert strict.counts == ((ATTACHMENTS, 1),)
    assert strict.summary() == (
        "TB: no split \u2014 cuts the permanent joint tile glue (T\u2013B) "
        "(reversible operations only)"
    )


def test_a_user_checker_comes_last_and_is_named() -> None:
    pair = assembly_from_document({"parts": ["A", "B"], "contacts": [["A", "B"]]})
    never = PredicateChecker(lambda assembly, base, moving, direction: False, name="fixture")
    e = explain_node(pair, pair.product, [never])
    assert e.counts == (("fixture", 1),)
    assert e.verdicts[0].reason == "checker 'fixture' allows none of +x -x +y -y +z -z"


def test_big_nodes_examine_one_part_removals_and_say_so() -> None:
    parts = [f"p{k}" for k in range(12)]
    star = assembly_from_document(
        {
            "parts": parts,
            "contacts": [[parts[0], p] for p in parts[1:]],
            "blocking": {d: {p: [parts[0]] for p in parts[1:]} for d in ("+x", "-x", "+y")},
        }
    )
    full = explain_node(star, star.product)
    assert full.examined == full.candidates == 2**11 - 1
    cut = explain_node(star, star.product, max_candidates=100)
    assert cut.candidates == 2**11 - 1 and cut.examined == 12 and cut.only_single_parts
    assert {v.task(star) for v in cut.feasible} == {
        v.task(star) for v in full.feasible if v.moving.bit_count() == 1
    }


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(assembly_documents(max_parts=7))
def test_the_feasible_candidates_are_the_graphs_hyperarcs(document: dict) -> None:
    assembly = assembly_from_document(document)
    graph = generate(assembly)
    for i in range(graph.n_nodes):
        if graph.node_sizes[i] < 2:
            continue
        e = explain_node(assembly, graph.node_mask(i))
        expected = {
            (h.base, h.moving, h.directions) for h in (graph.hyperarc(a) for a in graph.arcs_of(i))
        }
        assert {(v.base, v.moving, v.directions) for v in e.feasible} == expected
        assert e.examined == e.candidates == 2 ** (int(graph.node_sizes[i]) - 1) - 1
        assert sum(count for _, count in e.counts) == e.candidates
        if i in set(graph.dead_ends.tolist()):
            assert "no split" in e.summary() or "no feasible split" in e.summary()
    dead = explain_dead_ends(graph)
    assert [e.node for e in dead] == [graph.node_mask(i) for i in graph.dead_ends[:5]]


def test_a_single_part_has_nothing_to_split() -> None:
    pair = assembly_from_document({"parts": ["A", "B"], "contacts": [["A", "B"]]})
    assert explain_node(pair, 1).summary() == "A: a single part, nothing to split"
    with pytest.raises(ValueError):
        explain_node(pair, 0b100)
