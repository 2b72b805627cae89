"""AO*'s descent by tight splits (`_descend_splits`): where it returns a plan, the plan is
optimal (DP's cost where DP reaches), it expands only the plan's nodes, and it steps aside
(None) wherever it cannot prove its plan."""

from __future__ import annotations

from pathlib import Path
from unittest import mock

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from tests.andor.strategies import assembly_documents

from hyperarc.andor import Expander, generate
from hyperarc.plans import aostar
from hyperarc.plans.aostar import _descend_splits, ao_star
from hyperarc.plans.best import best_plan
from hyperarc.plans.costs import COSTS, resolve_cost
from hyperarc.readwrite import assembly_from_document, read_product
from hyperarc.synthetic import row_on_base, stack


def _operations_add_up(plan, assembly) -> None:
    ops = list(plan.root.operations())
    assert len(ops) == assembly.n_parts - 1  # every part taken off once
    assert plan.cost == pytest.approx(sum(op.weight + op.charge for op in ops))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(assembly_documents(min_parts=3, max_parts=7), st.sampled_from(sorted(COSTS)))
def test_a_descended_plan_costs_dp_s_optimum(document: dict, name: str) -> None:
    """On random products (no gate on size or splits), whenever the descent returns a plan
    its cost is the dynamic programme's optimum."""
    assembly = assembly_from_document(document)
    graph = generate(assembly)
    assume(graph.n_hyperarcs > 0)
    cost = resolve_cost(name, assembly)
    with mock.patch.multiple(aostar, SPLIT_DESCENT_SPLITS=0, DESCENT_SPLITS=0):
        result = _descend_splits(assembly, cost, Expander(assembly), None, None)
    plan = best_plan(graph, cost)
    if result is None:
        return
    assert plan is not None and result.plan is not None
    assert result.plan.cost == pytest.approx(plan.cost, rel=1e-9, abs=1e-12)
    assert result.expanded == assembly.n_parts - 1
    _operations_add_up(result.plan, assembly)


@pytest.mark.parametrize("name", ["freedom", "entropy", "operations"])
@pytest.mark.parametrize("n", [8, 12])
def test_the_descent_plans_a_row_on_base_at_dp_s_optimum_expanding_its_nodes_only(
    n: int, name: str
) -> None:
    assembly = row_on_base(n)
    cost = resolve_cost(name, assembly)
    with mock.patch.multiple(aostar, SPLIT_DESCENT_SPLITS=0, DESCENT_SPLITS=0):
        result = _descend_splits(assembly, cost, Expander(assembly), None, None)
    plan = best_plan(generate(assembly), cost)
    assert result is not None and result.plan is not None and plan is not None
    assert result.plan.cost == pytest.approx(plan.cost, rel=1e-9)
    assert result.expanded == n - 1
    _operations_add_up(result.plan, assembly)


@pytest.mark.parametrize("name", ["freedom", "entropy"])
def test_ao_star_plans_row_on_base_60_by_the_descent(name: str) -> None:
    """Past DP's reach: 59 nodes expanded (the plan's own), its cost the product's bound,
    where the rounds expanded 180-280 nodes of ~1,800 splits each."""
    assembly = row_on_base(60)
    cost = resolve_cost(name, assembly)
    seen: list[tuple[int, int, int]] = []
    result = ao_star(assembly, cost, progress=lambda *counts: seen.append(counts))
    assert result.plan is not None and result.solved_by == "aostar"
    assert result.expanded == 59 and seen and seen[-1][0] == 59
    _operations_add_up(result.plan, assembly)
    product = np.asarray([assembly.product], dtype=np.uint64)
    bound = float(aostar.estimates(assembly, cost, product, connected=True)[0, -1])
    assert bound <= result.plan.cost <= bound * (1 + 1e-9)


def test_the_descent_steps_aside_where_it_cannot_prove_its_plan() -> None:
    few = stack(40)  # two splits per node: the rounds are cheap there
    for cost in (COSTS["operations"](), COSTS["complexity"]()):
        assert _descend_splits(few, cost, Expander(few), None, None) is None
    row = row_on_base(40)
    assert _descend_splits(row, COSTS["freedom"](), Expander(row), None, 10) is None
    result = ao_star(few, COSTS["operations"]())  # the search as before
    assert result.plan is not None and result.plan.cost == 39


PUSH_DEVICE = Path(__file__).resolve().parents[2] / "benchmarks" / "data" / "push_device.yaml"


@pytest.mark.parametrize("name", ["operations", "attachments"])
def test_an_exact_bound_descends_the_push_device_expanding_the_plan_s_nodes_only(
    name: str,
) -> None:
    """The push device (64 parts, 9 splits at the product; 9 one-part splits blocking allows:
    below both descents' split gates) under a cost whose bound is exact: `EXACT_DESCENT_SPLITS` lets
    the descent run, and it expands the 63 nodes of its plan (the rounds expanded 1,888),
    its cost the product's bound."""
    assembly = read_product(PUSH_DEVICE)
    cost = resolve_cost(name, assembly)
    result = ao_star(assembly, cost)
    assert result.plan is not None and result.solved_by == "aostar"
    assert result.expanded == assembly.n_parts - 1 == 63
    _operations_add_up(result.plan, assembly)
    product = np.asarray([assembly.product], dtype=np.uint64)
    bound = float(aostar.estimates(assembly, cost, product, connected=True)[0, -1])
    assert result.plan.cost == pytest.approx(bound, rel=1e-12)
    with mock.patch.object(aostar, "EXACT_DESCENT_SPLITS", 10):  # the gate: it has 9
        assert _descend_splits(assembly, cost, Expander(assembly), None, None) is None


def test_the_descent_leaves_products_of_too_many_splits_and_a_refused_expansion_to_the_search():
    from hyperarc.errors import LimitExceeded

    row = row_on_base(40)  # 780 splits at the product: 19.5 per part
    cost = COSTS["freedom"]()
    assert _descend_splits(row, cost, Expander(row), None, None) is not None
    with mock.patch.object(aostar, "SPLIT_DESCENT_MOST", 19):
        assert _descend_splits(row, cost, Expander(row), None, None) is None

    def refuse(self, nodes):
        raise LimitExceeded("generation stopped: over the memory budget")

    with mock.patch.object(Expander, "__call__", refuse):
        assert _descend_splits(row, cost, Expander(row), None, None) is None
