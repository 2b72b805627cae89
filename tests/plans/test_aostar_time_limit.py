"""AO*'s `time_limit` (issue 21.1): once the budget is spent the search returns the cheapest
complete plan it knows and a proven lower bound. The clock is injected (`aostar.CLOCK`, one
tick per reading), so where the search stops is fixed and no test depends on the machine."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from tests.plans.test_best import costed_graphs

import hyperarc
from hyperarc.andor import generate
from hyperarc.errors import ParameterError, ParameterTypeError
from hyperarc.feasibility.checkers import SplitBatch
from hyperarc.model.masks import as_masks
from hyperarc.plans import aostar
from hyperarc.plans.aostar import ao_star
from hyperarc.plans.best import Plan, best_plan
from hyperarc.plans.costs import resolve_cost
from hyperarc.synthetic import row_on_base


class _Ticks:
    """A clock that advances one second at each reading."""

    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        self.now += 1.0
        return self.now


def _check_plan(assembly, cost, plan: Plan, arcs: frozenset[tuple[int, int, int, int]]) -> None:
    """`plan` takes the product apart into single parts by hyperarcs of the complete graph,
    each along a direction it allows, and costs what the cost weighs its operations at
    (plus the direction-change charges its directions imply)."""
    assert plan.root.mask == assembly.product
    ops = []
    stack = [(plan.root, None)]
    changes = 0
    while stack:
        node, before = stack.pop()
        if node.base is None:
            assert node.moving is None and bin(node.mask).count("1") == 1
            continue
        assert node.moving is not None
        key = (node.mask, node.base.mask, node.moving.mask)
        allowed = [d for p, b, m, d in arcs if (p, b, m) == key]
        assert allowed, f"operation {key} is no hyperarc of the complete graph"
        assert allowed == [node.allowed] and node.allowed >> node.direction & 1
        ops.append(node)
        if cost.direction_change and before is not None and before != node.direction:
            changes += 1
            assert node.charge == cost.direction_change
        else:
            assert node.charge == 0.0
        stack += [(node.base, node.direction), (node.moving, node.direction)]
    assert len(ops) == assembly.n_parts - 1
    n = assembly.n_parts
    batch = SplitBatch(
        as_masks([op.mask for op in ops], n),
        as_masks([op.base.mask for op in ops], n),
        as_masks([op.moving.mask for op in ops], n),
        np.asarray([op.allowed for op in ops], dtype=np.uint64),
    )
    weights = np.asarray(cost.split_weights(assembly, batch), dtype=np.float64)
    assert plan.cost == pytest.approx(float(weights.sum()) + changes * cost.direction_change)


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(costed_graphs(), st.integers(0, 8))
def test_a_stopped_search_gives_a_valid_plan_and_a_bound_below_the_optimum(case, ticks) -> None:
    graph, cost, _ = case
    optimum = best_plan(graph, cost)
    clock = _Ticks()
    original = aostar.CLOCK
    aostar.CLOCK = clock
    try:
        result = ao_star(graph.assembly, cost, dp_limit=0, time_limit=float(ticks))
    finally:
        aostar.CLOCK = original
    if optimum is None:
        assert result.plan is None
        return
    assert result.plan is not None
    _check_plan(graph.assembly, cost, result.plan, graph.hyperarc_set())
    assert result.lower_bound <= optimum.cost * (1 + 1e-9) + 1e-9
    assert result.plan.cost >= optimum.cost * (1 - 1e-9) - 1e-9
    if result.optimal:
        assert result.plan.cost == pytest.approx(optimum.cost)
        assert result.gap == 0.0
    else:
        assert result.lower_bound < result.plan.cost
        assert result.gap == pytest.approx(
            (result.plan.cost - result.lower_bound) / result.plan.cost
        )


def test_a_search_stopped_at_once_is_not_proved_and_has_its_gap(monkeypatch) -> None:
    """The satellite under freedom: after the first round the product's estimate (4) is
    below the optimum (5), so the plan found then is not proved optimal; with time the
    search proves DP's optimum."""
    assembly = hyperarc.load(hyperarc.example("satellite.yaml"))
    cost = resolve_cost("freedom", assembly)
    graph = generate(assembly)
    optimum = best_plan(graph, cost)
    assert optimum is not None
    monkeypatch.setattr(aostar, "CLOCK", _Ticks())
    stopped = ao_star(assembly, cost, dp_limit=0, time_limit=0)
    assert stopped.plan is not None and not stopped.optimal
    _check_plan(assembly, cost, stopped.plan, graph.hyperarc_set())
    assert stopped.lower_bound < optimum.cost <= stopped.plan.cost
    assert 0 < stopped.gap < 1
    full = ao_star(assembly, cost, dp_limit=0, time_limit=1e6)
    assert full.optimal and full.plan is not None
    assert full.plan.cost == pytest.approx(optimum.cost)
    assert full.lower_bound == full.plan.cost


def test_without_a_limit_the_result_is_proved_and_its_bound_is_its_cost() -> None:
    assembly = row_on_base(10)
    cost = resolve_cost("complexity", assembly)
    result = ao_star(assembly, cost, dp_limit=0)
    assert result.optimal and result.plan is not None
    assert result.lower_bound == result.plan.cost and result.gap == 0.0


@pytest.mark.parametrize(
    ("value", "error"),
    [(-1.0, ParameterError), (math.nan, ParameterError), ("5", ParameterTypeError)],
)
def test_a_bad_time_limit_names_the_parameter(value, error) -> None:
    assembly = row_on_base(4)
    with pytest.raises(error, match="time_limit"):
        ao_star(assembly, resolve_cost("operations", assembly), time_limit=value)


def test_select_plans_reports_the_unproved_plan_its_bound_and_gap(monkeypatch) -> None:
    """A 3 x 3 grid under complexity, stopped after the first round: the selection, its JSON
    (valid against `BEST_SCHEMA`) and its text say the plan is not proved optimal, the bound
    and the gap, and that time_limit stopped AO*."""
    import jsonschema

    from hyperarc.plans.select import BEST_SCHEMA, select_plans
    from hyperarc.synthetic import grid

    assembly = grid(3, 3)
    optimum = best_plan(generate(assembly), resolve_cost("complexity", assembly))
    assert optimum is not None
    monkeypatch.setattr(aostar, "CLOCK", _Ticks())
    chosen = select_plans(assembly, "complexity", search="aostar", time_limit=0)
    assert chosen.found and not chosen.optimal
    bound, cost = chosen.lower_bound, chosen.plans[0].cost
    assert bound is not None and bound < optimum.cost <= cost * (1 + 1e-9)
    document = chosen.as_dict()
    jsonschema.validate(document, BEST_SCHEMA)
    assert document["optimal"] is False and document["time_limit"] == 0
    assert document["lower_bound"] == bound
    assert document["gap"] == pytest.approx((cost - bound) / cost)
    line = f"plan cost {cost:.6g}, not proved optimal: the optimum is at least {bound:.6g}"
    text = chosen.text()
    assert line in text and "time_limit 0 s" in text
    proved = select_plans(assembly, "complexity", search="aostar").as_dict()
    assert proved["optimal"] is True and proved["gap"] == 0.0 and proved["time_limit"] is None
    assert proved["lower_bound"] == pytest.approx(optimum.cost)
    assert "not proved optimal" not in select_plans(assembly, "complexity").text()


def test_a_time_limit_with_dp_names_both_parameters() -> None:
    from hyperarc.errors import InputError
    from hyperarc.plans.select import plan_best, select_plans

    assembly = row_on_base(4)
    for call in (select_plans, plan_best):
        with pytest.raises(InputError, match=r"time_limit.*search aostar"):
            call(assembly, "operations", time_limit=1.0)


@pytest.mark.slow
def test_best_time_limit_on_the_push_device(monkeypatch, capsys) -> None:
    """``best --search aostar --time-limit 0`` on the push device (64 parts) under
    complexity: a plan of 63 operations, not proved optimal, with the bound and the gap
    in --json."""
    import json
    from pathlib import Path

    from tests.cli_run import run

    push = Path(__file__).resolve().parents[2] / "benchmarks" / "data" / "push_device.yaml"
    monkeypatch.setattr(aostar, "CLOCK", _Ticks())
    argv = ["best", str(push), "--search", "aostar", "--cost", "complexity"]
    code, out, _ = run([*argv, "--time-limit", "0", "--json"], capsys)
    assert code == 0
    document = json.loads(out)
    assert document["optimal"] is False and document["plans"][0]["operations"] == 63
    cost, bound = document["plans"][0]["cost"], document["lower_bound"]
    assert 0 < bound < cost and document["gap"] == pytest.approx((cost - bound) / cost)


def test_best_refuses_a_bad_time_limit_in_one_line(capsys) -> None:
    from tests.cli_run import run

    satellite = hyperarc.example("satellite.yaml")
    for value, said in [("-1", "expected a value >= 0, got -1.0"), ("soon", "expected a number")]:
        code, out, err = run(
            ["best", str(satellite), "--search", "aostar", "--time-limit", value], capsys
        )
        assert code == 2 and out == ""
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith(f"hyperarc: error: --time-limit: {said}")
    code, out, err = run(["best", str(satellite), "--time-limit", "3"], capsys)
    assert code == 2 and err.strip().splitlines() == [
        "hyperarc: error: --time-limit: a time limit stops AO*'s best-first search; "
        "use it with --search aostar"
    ]


def test_a_stopped_replan_keeps_the_pieces_on_hand(monkeypatch) -> None:
    """A replan of a 3 x 3 grid from a row on hand, stopped after one round: the plan ends at
    the piece (never splits it), costs at least dp's optimum, and the bound is below it."""
    from hyperarc.plans.select import replan
    from hyperarc.synthetic import grid

    assembly = grid(3, 3)
    state = "t0_0+t0_1+t0_2,t1_0,t1_1,t1_2,t2_0,t2_1,t2_2"
    exact = replan(assembly, "complexity", state)
    monkeypatch.setattr(aostar, "CLOCK", _Ticks())
    stopped = replan(assembly, "complexity", state, search="aostar", time_limit=0)
    assert stopped.found and exact.found and not stopped.optimal
    plan, optimum = stopped.plans[0], exact.plans[0].cost
    assert plan.n_operations == 6
    leaves = {node.mask for node in _leaves(plan.root)}
    assert 0b111 in leaves  # the row on hand, as one tip
    assert stopped.bound is not None and stopped.bound < optimum <= plan.cost * (1 + 1e-9)


def _leaves(node):
    if node.base is None:
        yield node
        return
    yield from _leaves(node.base)
    yield from _leaves(node.moving)
