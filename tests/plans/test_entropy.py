"""The positional-entropy cost `entropy` (Sanderson, ICRA 1984): hand-computed bits, the
clearance key of the file, the settings' checks, and agreement with the oracle."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from tests.andor.strategies import assembly_documents
from tests.cli_run import completed
from tests.plans.oracle import all_trees, op_weight, tree_cost

from hyperarc.andor import generate
from hyperarc.errors import InputError
from hyperarc.plans.aostar import ao_star
from hyperarc.plans.best import best_plan
from hyperarc.plans.costs import PositionalEntropy, resolve_cost
from hyperarc.readwrite import assembly_from_document

PEG = {
    "parts": ["peg", "hole"],
    "contacts": [{"parts": ["peg", "hole"], "free": ["+z"], "clearance": 0.025}],
}


def _weights(document: dict, **settings: float) -> list[float]:
    graph = generate(assembly_from_document(document))
    return PositionalEntropy(**settings).arc_weights(graph).tolist()


def test_peg_in_hole_pays_two_bits_on_each_lateral_axis() -> None:
    # free only +z: x and y blocked both ways (two fits), z only one way (a stop, no bits).
    # Accuracy 0.1, clearance 0.025: log2(0.1 / 0.025) = 2 bits per fit axis.
    assert _weights(PEG, accuracy=0.1) == pytest.approx([4.0])
    # Without a clearance the contact takes the cost's: log2(0.1 / 0.01) per axis.
    loose = {"parts": ["peg", "hole"], "contacts": [{"parts": ["peg", "hole"], "free": ["+z"]}]}
    assert _weights(loose, accuracy=0.1, clearance=0.01) == pytest.approx([2 * math.log2(10)])
    # A device more accurate than the fit needs no search: 0 bits, never negative.
    assert _weights(PEG, accuracy=0.01) == [0.0]


def test_an_axis_is_paid_once_per_operation_at_its_tightest_fit() -> None:
    # Two pins in one base, joined to each other without constraint: mating both at once
    # pays max(1, 2) bits on x and on y; mating them one by one pays 1 + 2 on each.
    document = {
        "parts": ["base", "a", "c"],
        "contacts": [
            {"parts": ["a", "base"], "free": ["+z"], "clearance": 0.05},
            {"parts": ["c", "base"], "free": ["+z"], "clearance": 0.025},
            {"parts": ["a", "c"], "free": ["+x", "-x", "+y", "-y", "+z", "-z"]},
        ],
    }
    graph = generate(assembly_from_document(document))
    weights = PositionalEntropy(accuracy=0.1).arc_weights(graph)
    by_task = {}
    for arc in range(graph.n_hyperarcs):
        h = graph.hyperarc(arc)
        by_task[(h.parent, frozenset((h.base, h.moving)))] = weights[arc]
    a = graph.assembly
    m = {name: a.mask([name]) for name in a.parts}
    whole = m["base"] | m["a"] | m["c"]
    assert by_task[(whole, frozenset((m["base"], m["a"] | m["c"])))] == pytest.approx(4.0)
    assert by_task[(m["base"] | m["a"], frozenset((m["base"], m["a"])))] == pytest.approx(2.0)
    assert by_task[(m["base"] | m["c"], frozenset((m["base"], m["c"])))] == pytest.approx(4.0)
    plan = best_plan(graph, PositionalEntropy(accuracy=0.1))
    assert plan is not None and plan.cost == pytest.approx(4.0)  # a+c first (0 bits), then 4
    # The bound: per axis the most bits of a contact inside (c's 2 on x and on y) = 4, exact.
    bound = PositionalEntropy(accuracy=0.1).lower_bound(a, np.asarray([whole], dtype=np.uint64))
    assert bound.tolist() == pytest.approx([4.0])


def test_settings_and_clearance_are_checked() -> None:
    assert resolve_cost("entropy:accuracy=0.2,clearance=0.05").settings() == {
        "accuracy": 0.2,
        "clearance": 0.05,
    }
    for bad in ("entropy:clearance=0", "entropy:accuracy=-1", "entropy:accuracy=1e7"):
        with pytest.raises(InputError):
            resolve_cost(bad)
    tight = {**PEG, "contacts": [{**PEG["contacts"][0], "clearance": 5e-324}]}
    weights = _weights(tight, accuracy=1e6)  # the largest accuracy, the smallest gap: finite
    assert all(math.isfinite(w) for w in weights) and weights[0] > 2000


def test_a_bad_clearance_in_the_file_is_one_line_naming_it(tmp_path: Path) -> None:
    path = tmp_path / "pair.yaml"
    path.write_text(
        "parts: [peg, hole]\ncontacts:\n  - {parts: [peg, hole], free: [+z], clearance: 0}\n"
    )
    run = completed("best", str(path), "--cost", "entropy")  # in-process: the output is read
    assert run.returncode == 2 and run.stdout == ""
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and "clearance" in lines[0] and str(path) in lines[0]


def test_best_and_repair_take_the_cost_from_the_cli(tmp_path: Path) -> None:
    path = tmp_path / "pair.yaml"
    path.write_text(json.dumps(PEG))
    best = completed("best", str(path), "--cost", "entropy:accuracy=0.1", "--json")
    assert best.returncode == 0, best.stderr
    assert json.loads(best.stdout)["plans"][0]["cost"] == pytest.approx(4.0)
    repair = completed(
        "repair", str(path), "--replace", "peg", "--best", "--cost", "entropy", "--json"
    )
    assert repair.returncode == 0, repair.stderr
    assert json.loads(repair.stdout)["best"]["cost"] == pytest.approx(8.0)  # out and back in


@st.composite
def documents_with_clearances(draw: st.DrawFn) -> tuple[dict, float]:
    """A random product whose contacts sometimes carry a clearance, and an accuracy."""
    document = draw(assembly_documents(max_parts=5))
    gaps = st.sampled_from([0.003, 0.01, 0.05, 0.2])
    contacts = []
    for c in document["contacts"]:
        if isinstance(c, dict) and draw(st.booleans()):
            c = {**c, "clearance": draw(gaps)}
        contacts.append(c)
    return {**document, "contacts": contacts}, draw(st.sampled_from([0.005, 0.1, 1.0]))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(documents_with_clearances())
def test_weights_dp_and_ao_star_agree_with_the_oracle(case: tuple[dict, float]) -> None:
    document, accuracy = case
    graph = generate(assembly_from_document(document))
    cost = PositionalEntropy(accuracy=accuracy)
    weights = cost.arc_weights(graph)
    expected = [
        op_weight(graph, a, "entropy", {"accuracy": accuracy}) for a in range(graph.n_hyperarcs)
    ]
    assert np.all(np.isfinite(weights)) and np.allclose(weights, expected)
    trees = all_trees(graph, 200)
    plan = best_plan(graph, cost)
    if trees is not None and trees:
        brute = min(
            tree_cost(graph, t, lambda a: expected[a], cost.direction_change) for t in trees
        )
        assert plan is not None and plan.cost == pytest.approx(brute)
    if plan is not None:
        assert cost.lower_bound(graph.assembly, graph.node_masks)[0] <= plan.cost + 1e-9
        found = ao_star(graph.assembly, cost).plan
        assert found is not None and found.cost == pytest.approx(plan.cost)


def test_a_group_keeps_the_tightest_clearance_of_its_contacts() -> None:
    document = {
        "parts": ["base", "a", "c"],
        "groups": {"pins": ["a", "c"]},
        "contacts": [
            {"parts": ["a", "base"], "free": ["+z"], "clearance": 0.05},
            {"parts": ["c", "base"], "free": ["+z"], "clearance": 0.025},
            ["a", "c"],
        ],
    }
    assert [c.clearance for c in assembly_from_document(document).contacts] == [0.025]
    assert _weights(document, accuracy=0.1) == pytest.approx([4.0])
