"""The seed's satellite repair scenarios (section IV, Figs. 5-7), checked exactly."""

from __future__ import annotations

from pathlib import Path

import pytest

from hyperarc.andor import AndOrGraph
from hyperarc.errors import InputError
from hyperarc.plans.trees import format_tree, parse_tree
from hyperarc.repair import (
    CostModel,
    best_sequence,
    check_disassembly,
    count_repair_sequences,
    reassembly_cases,
    repair_problem,
    repair_steps,
    replace_part,
    sequence_cost,
    solve_assembly,
    solve_task,
    why_no_repair,
)
from hyperarc.repair.steps import operation_order

SATELLITE = Path(__file__).resolve().parents[2] / "examples" / "satellite.yaml"

# Fig. 5: the tree that both disassembles and reassembles the satellite in scenario A.
FIG5 = "(FPMAB FPMB|A (FPMB FPM|B (FPM FP|M (FP) (M)) (B)) (A))"


def names(graph: AndOrGraph, masks) -> set[str]:  # type: ignore[no-untyped-def]
    return {graph.assembly.node_name(m) for m in masks}


def test_scenario_a_disassembly_terminals(satellite: AndOrGraph) -> None:
    problem = repair_problem(satellite, "M")
    assert names(satellite, problem.disassembly_terminals()) == {"A", "P", "F", "M", "B", "FP"}


def test_scenario_a_one_tree_serves_both_phases(satellite: AndOrGraph) -> None:
    problem = repair_problem(satellite, "M")
    fig5 = parse_tree(satellite, FIG5)
    kept = problem.kept_tips(fig5)
    assert names(satellite, problem.reassembly_terminals(kept)) == {"A", "M", "B", "FP"}
    pairs = [(s.disassembly, s.reassembly) for s in replace_part(problem)]
    assert (fig5, fig5) in pairs
    for s in replace_part(problem):
        if s.disassembly == fig5:
            assert names(satellite, s.reassembly_terminals) == {"A", "M", "B", "FP"}


def test_scenario_a_best_is_fig5_both_ways(satellite: AndOrGraph) -> None:
    problem = repair_problem(satellite, "M")
    found = best_sequence(problem)
    assert found is not None
    sequence, cost = found
    # Fig. 5 or its mirror (B removed first): the same tree serves both phases, 3 + 3 moves.
    assert sequence.disassembly == sequence.reassembly
    assert names(satellite, sequence.reassembly_terminals) == {"A", "M", "B", "FP"}
    assert cost == 6 == sequence.n_operations


def test_scenario_b_terminals(satellite: AndOrGraph) -> None:
    problem = repair_problem(satellite, "M", "M,P")
    assert names(satellite, problem.disassembly_terminals()) == {
        "A", "P", "F", "M", "B", "FP", "PM",
    }  # fmt: skip
    ending_in_pm = [
        s for s in replace_part(problem) if "PM" in names(satellite, s.disassembly.tips())
    ]
    assert ending_in_pm, "some disassembly ends in PM (Fig. 6)"
    for s in ending_in_pm:
        assert names(satellite, s.reassembly_terminals) == {"A", "P", "F", "M", "B"}
        # Fig. 7: PM is rebuilt from the new P and the new M.
        assert names(satellite, s.new_parts()) <= {"P", "M"}
    # Fig. 7 is one of the reassemblies after it: PM rebuilt from the new P and the new M.
    assert any("(PM P|M (P) (M))" in format_tree(satellite, s.reassembly) for s in ending_in_pm)


def test_scenario_b_spare_list_with_or_without_the_target(satellite: AndOrGraph) -> None:
    a = repair_problem(satellite, "M", "P")
    b = repair_problem(satellite, "M", ["M", "P"])
    assert a.disassembly_terminals() == b.disassembly_terminals()
    assert count_repair_sequences(a) == count_repair_sequences(b)


@pytest.mark.parametrize("spares", [None, "P", "F,P,A"])
def test_count_matches_enumeration(satellite: AndOrGraph, spares: str | None) -> None:
    problem = repair_problem(satellite, "M", spares)
    enumerated = list(replace_part(problem))
    assert count_repair_sequences(problem) == len(enumerated)
    assert len({(s.disassembly, s.reassembly) for s in enumerated}) == len(enumerated)
    cases = reassembly_cases(problem)
    assert sum(c.disassembly_trees for c in cases) == sum(
        1 for _ in solve_assembly(problem, 0, problem.disassembly_mode)
    )


def test_scenario_a_count_by_hand(satellite: AndOrGraph) -> None:
    # Four disassembly trees: through F|PM (then P|M) they keep F, P, A, B, after which all
    # four trees of the product reassemble it; through FP|M they keep FP, A, B, after which
    # only the two trees using FP|M do. 2 * 4 + 2 * 2 = 12.
    problem = repair_problem(satellite, "M")
    cases = {tuple(sorted(names(satellite, c.kept))): c for c in reassembly_cases(problem)}
    assert cases[("A", "B", "F", "P")].reassembly_trees == 4
    assert cases[("A", "B", "FP")].reassembly_trees == 2
    assert count_repair_sequences(problem) == 12


def test_limit_stops_the_generator(satellite: AndOrGraph) -> None:
    problem = repair_problem(satellite, "M")
    assert len(list(replace_part(problem, limit=5))) == 5
    assert list(replace_part(problem, limit=0)) == []


def test_solve_task_is_the_product_of_its_successors(satellite: AndOrGraph) -> None:
    problem = repair_problem(satellite, "M")
    fpm = satellite.node_index(satellite.assembly.parse_node("FPM"))
    mode = problem.disassembly_mode
    via_tasks = [t for arc in satellite.arcs_of(fpm) for t in solve_task(problem, arc, mode)]
    assert via_tasks == list(solve_assembly(problem, fpm, mode))
    assert {format_tree(satellite, t) for t in via_tasks} == {
        "(FPM F|PM (F) (PM P|M (P) (M)))",
        "(FPM FP|M (FP) (M))",
    }
    fp = satellite.node_index(satellite.assembly.parse_node("FP"))
    assert [format_tree(satellite, t) for t in solve_assembly(problem, fp, mode)] == ["(FP)"]


def test_several_targets(satellite: AndOrGraph) -> None:
    problem = repair_problem(satellite, "A,B")
    assert names(satellite, problem.disassembly_terminals()) == {
        "FPM", "FP", "PM", "F", "P", "M", "A", "B",
    }  # fmt: skip
    sequences = list(replace_part(problem))
    assert len(sequences) == count_repair_sequences(problem) == 4
    for s in sequences:
        assert names(satellite, problem.discarded_tips(s.disassembly)) == {"A", "B"}
        assert names(satellite, s.kept) == {"FPM"}


def test_steps_of_fig5(satellite: AndOrGraph) -> None:
    problem = repair_problem(satellite, "M")
    fig5 = parse_tree(satellite, FIG5)
    sequence = next(
        s for s in replace_part(problem) if s.disassembly == fig5 and s.reassembly == fig5
    )
    texts = [step.text for step in repair_steps(problem, sequence)]
    assert texts == [
        "release lock A (A–M)",
        "remove A from FPMB along +x",
        "release lock B (B–M)",
        "remove B from FPM along -x",
        "release box bolts (M–P)",
        "remove M from FP along +z",
        "discard M (defective)",
        "take new M",
        "insert new M into FP along -z",
        "fasten box bolts (M–P)",
        "insert B into FPM along +x",
        "fasten lock B (B–M)",
        "insert A into FPMB along -x",
        "fasten lock A (A–M)",
    ]


def test_reassembly_steps_reverse_the_directions(satellite: AndOrGraph) -> None:
    problem = repair_problem(satellite, "M", "P")
    directions = satellite.assembly.directions
    for sequence in replace_part(problem):
        steps = repair_steps(problem, sequence)
        inserts = [s for s in steps if s.action == "insert"]
        assert [s.arc for s in inserts] == operation_order(sequence.reassembly, "reassembly")
        for step in inserts:
            removal = directions.names[directions.opposite[directions.index(step.direction)]]
            assert removal in satellite.hyperarc(step.arc).directions
        numbers = [s.number for s in steps]
        assert numbers == list(range(1, len(steps) + 1))


def test_direction_change_cost(satellite: AndOrGraph) -> None:
    problem = repair_problem(satellite, "M")
    model = CostModel(direction_change=1.0)
    best = best_sequence(problem, model)
    assert best is not None
    costs = [sequence_cost(problem, s, model)[0] for s in replace_part(problem)]
    assert best[1] == min(costs)
    # Fig. 5 both ways: +x, -x, +z, then insert along -z (same line), +x, -x: 4 changes.
    assert best[1] == 6 + 4


@pytest.mark.parametrize(
    ("replace", "spares", "flag", "fragment"),
    [
        ("Q", None, "replace", "'Q' is not a part"),
        ("", None, "replace", "got nothing"),
        ("M,,P", None, "replace", "empty part name"),
        ("F,P,M,A,B", None, "replace", "whole product"),
        ("M", "Z", "spares", "'Z' is not a part"),
        ("M", "", "spares", "got nothing"),
    ],
)
def test_bad_names(
    satellite: AndOrGraph, replace: str, spares: str | None, flag: str, fragment: str
) -> None:
    with pytest.raises(InputError) as caught:
        repair_problem(satellite, replace, spares)
    assert caught.value.parameter == flag
    assert str(caught.value).startswith(f"{flag}: ")  # the parameter, never a CLI flag
    assert fragment in str(caught.value)
    assert "\n" not in str(caught.value)


def welded_satellite() -> AndOrGraph:
    """The satellite with the box welded to the panel: M can only leave inside PM."""
    from hyperarc.andor import generate
    from hyperarc.readwrite import assembly_from_document
    from hyperarc.readwrite.assembly_file import load_document

    document = load_document(SATELLITE)
    document["attachments"][1] = {"parts": ["M", "P"], "kind": "weld", "name": "box weld"}
    return generate(assembly_from_document(document))


def test_a_permanent_joint_binds_the_target_to_its_partner() -> None:
    graph = welded_satellite()
    # The weld stays in the graph: the assembly operations FP|M and P|M make it.
    welds = [h for h in graph.hyperarcs() if h.makes_permanent_joint]
    assert names(graph, [h.parent for h in welds]) == {"FPM", "PM"}
    assert all(h.joints[0].name == "box weld" and not h.releases for h in welds)
    assert {graph.joint_phrases(h.index) for h in welds} == {("weld M to P (box weld)",)}
    alone = repair_problem(graph, "M")
    assert count_repair_sequences(alone) == 0
    assert list(replace_part(alone)) == [] and best_sequence(alone) is None
    (group,) = alone.replaced_together()
    assert names(graph, [group.parts]) == {"PM"} and names(graph, [group.targets]) == {"M"}
    reason = why_no_repair(alone)
    assert "box weld (M\u2013P)" in reason and "P, M are replaced together" in reason
    assert reason.endswith("new parts are needed for P as well")


def test_with_a_spare_partner_the_group_is_replaced_and_welded_again() -> None:
    graph = welded_satellite()
    with_panel = repair_problem(graph, "M", "P")
    cases = reassembly_cases(with_panel)
    # PM comes out whole (A, B taken off in either order); it is never split.
    assert sum(c.disassembly_trees for c in cases) == 2
    sequences = list(replace_part(with_panel))
    assert len(sequences) == count_repair_sequences(with_panel) > 0
    permanent = graph.arc_permanent
    for sequence in sequences:
        assert not any(permanent[a] for a in sequence.disassembly.arcs())
        assert names(graph, with_panel.discarded_tips(sequence.disassembly)) == {"PM"}
        # The new M and the new P are welded together again on the way back.
        assert any(permanent[a] for a in sequence.reassembly.arcs())
        steps = repair_steps(with_panel, sequence)
        assert [s.text for s in steps if s.action == "join"] == ["weld M to P (box weld)"]
    # A disassembly tree given by hand that breaks the weld is refused.
    broken = "(FPMAB FPMB|A (FPMB FPM|B (FPM F|PM (F) (PM P|M (P) (M))) (B)) (A))"
    with pytest.raises(InputError, match="PM: this split would break the permanent joint box"):
        check_disassembly(repair_problem(graph, "M"), parse_tree(graph, broken))


def test_whole_product_from_spares(satellite: AndOrGraph) -> None:
    problem = repair_problem(satellite, "M", "F,P,A,B")
    sequences = list(replace_part(problem))
    # The product itself is terminal: nothing to take apart, all of it rebuilt from new parts.
    assert {s.disassembly.node for s in sequences} == {satellite.assembly.product}
    assert all(s.disassembly.arc is None for s in sequences)
    assert len(sequences) == count_repair_sequences(problem) == 4
    steps = repair_steps(problem, sequences[0])
    assert steps[0].action == "discard"
    assert sum(1 for s in steps if s.action == "take") == 5


def test_check_disassembly(satellite: AndOrGraph) -> None:
    problem = repair_problem(satellite, "M", "P")
    fig6 = parse_tree(satellite, "(FPMAB FPMB|A (FPMB FPM|B (FPM F|PM (F) (PM)) (B)) (A))")
    assert check_disassembly(problem, fig6) is fig6
    after = list(replace_part(problem, disassembly=fig6))
    assert len(after) == 4 and all(s.disassembly == fig6 for s in after)
    # Without the spare panel, PM still holds M with a part that has no spare.
    with pytest.raises(InputError, match="still holds a target"):
        check_disassembly(repair_problem(satellite, "M"), fig6)
    # FP is terminal: a disassembly does not go on to split it.
    deeper = parse_tree(
        satellite, "(FPMAB FPMB|A (FPMB FPM|B (FPM FP|M (FP F|P (F) (P)) (M)) (B)) (A))"
    )
    with pytest.raises(InputError, match="stops at this terminal"):
        check_disassembly(problem, deeper)
