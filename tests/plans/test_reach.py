"""dp's reach (issue 21.1): dp's graph generation stops within its first waves, naming search
aostar, when the complete graph is estimated past `DP_REACH` nodes; small products are
planned by dp as before."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from hyperarc.andor import generate
from hyperarc.andor.generate import REACH_FOUND, PastReach, estimate_nodes
from hyperarc.errors import LimitExceeded
from hyperarc.model.masks import popcounts
from hyperarc.plans.best import best_plan
from hyperarc.plans.costs import resolve_cost
from hyperarc.plans.select import DP_REACH, plan_best, replan, select_plans
from hyperarc.readwrite import read_product
from hyperarc.synthetic import row_on_base

ROOT = Path(__file__).resolve().parents[2]
SATELLITE = ROOT / "examples" / "satellite.yaml"
PUMP = ROOT.parent / "shared" / "data" / "aplan-benchmark" / "005_centrifugal_pump"


def _exact_counts(n_parts: int, node_masks: np.ndarray, waves: int) -> list[int]:
    """The nodes by size `generate` has found after `waves` waves, for the sizes it has then
    found completely (n - waves parts or more; the smaller sizes are left at 0)."""
    counts = np.bincount(popcounts(node_masks), minlength=n_parts + 1)
    counts[: n_parts - waves] = 0
    return counts.tolist()


@pytest.mark.parametrize("n", [10, 14])
def test_estimate_of_a_row_on_base_from_its_first_waves_is_near_its_graph(n: int) -> None:
    # Any part of the row comes off: 2^(n-1) nodes and a few pieces of the row, near the
    # model; the estimate rises towards the graph's size wave by wave, from below.
    graph = generate(row_on_base(n))
    estimates = [
        estimate_nodes(_exact_counts(n, graph.node_masks, waves), n, waves) for waves in (2, 3, 4)
    ]
    assert estimates == sorted(estimates)
    assert 0.6 * graph.n_nodes <= estimates[0] and estimates[-1] <= graph.n_nodes
    # Fewer than two waves: nothing to fit, the nodes found.
    assert estimate_nodes(_exact_counts(n, graph.node_masks, 1), n, 1) == n + 1


def test_estimate_is_at_most_every_subset() -> None:
    # Two nodes of 5 parts, every 4 of 6: the fit says 2^16 nodes, capped at 2^6 - 1.
    assert estimate_nodes([0, 0, 0, 0, 15, 2, 1], 6, 2) == 2.0**6 - 1
    assert estimate_nodes([0, 0, 0, 0, 15, 2, 1], 6, 1) == 18  # one wave: the nodes found


def test_generate_stops_past_reach_in_its_first_waves() -> None:
    row = row_on_base(22)  # 2^21 nodes and more
    with pytest.raises(PastReach) as stopped:
        generate(row, reach=DP_REACH)
    past = stopped.value
    assert past.parameters == ("reach",)
    assert past.estimate > DP_REACH and past.waves <= 4
    assert REACH_FOUND <= past.found < 2**17  # a small part of the graph was generated
    assert f"{past.found} nodes found" in str(past)


def test_generate_within_reach_builds_the_same_graph() -> None:
    row = row_on_base(16)
    plain = generate(row)
    kept = generate(row, reach=4 * plain.n_nodes)
    assert kept.n_nodes == plain.n_nodes and kept.n_hyperarcs == plain.n_hyperarcs
    assert np.array_equal(kept.node_masks, plain.node_masks)
    # Past REACH_FOUND nodes found, a reach below the graph's size stops it.
    assert plain.n_nodes > REACH_FOUND
    with pytest.raises(PastReach):
        generate(row, reach=plain.n_nodes // 2)
    # Below REACH_FOUND nodes the reach is not judged: a small graph is cheap.
    small = row_on_base(10)
    assert generate(small, reach=10).n_nodes == generate(small).n_nodes < REACH_FOUND


def test_generate_names_a_bad_reach() -> None:
    from hyperarc.errors import ParameterError

    with pytest.raises(ParameterError, match="reach"):
        generate(row_on_base(3), reach=0)


def test_dp_past_reach_names_search_aostar_and_max_nodes() -> None:
    row = row_on_base(22)
    for call in (
        lambda: plan_best(row, "operations"),
        lambda: select_plans(row, "operations"),
        lambda: replan(row, "operations", "base,p1"),
    ):
        with pytest.raises(LimitExceeded) as stopped:
            call()
        error = stopped.value
        assert error.parameters == ("search", "max_nodes")
        text = str(error)
        assert text.startswith("dp stopped: the complete graph would have about ")
        assert "search aostar" in text and "give max_nodes" in text
        assert f"dp's reach of {DP_REACH}" in text and "\n" not in text
    # The search it names finds the optimum: one operation per part of the row.
    assert plan_best(row, "operations", search="aostar").plans[0].cost == 21.0
    # max_nodes given: the user's limit, not the estimate.
    with pytest.raises(LimitExceeded, match="more than 100 nodes found") as limited:
        plan_best(row, "operations", max_nodes=100)
    assert limited.value.parameters == ("max_nodes",)


def test_dp_past_the_memory_budget_names_search_aostar(monkeypatch) -> None:
    import hyperarc.plans.graphs as graphs
    import hyperarc.plans.select as select

    def tight(*args, **options):  # a budget of 1 MB: row-on-base 16 needs more
        return generate(*args, memory_budget=1 << 20, **options)

    monkeypatch.setattr(select, "generate", tight)
    monkeypatch.setattr(graphs, "generate", tight)
    row = row_on_base(16)
    for call in (lambda: plan_best(row, "operations"), lambda: select_plans(row, "operations")):
        with pytest.raises(LimitExceeded) as stopped:
            call()
        assert stopped.value.parameters == ("search",)
        text = str(stopped.value)
        assert "more than the memory budget" in text and text.endswith("with search aostar")


@pytest.mark.parametrize("cost", ["operations", "complexity", "freedom", "entropy"])
def test_small_products_are_planned_by_dp_as_before(cost: str) -> None:
    for product in (read_product(SATELLITE), read_product(PUMP)):
        graph = generate(product)
        chosen = plan_best(product, cost)
        assert chosen.search == chosen.solved_by == "dp"
        assert chosen.graph_nodes == graph.n_nodes
        plan = best_plan(graph, resolve_cost(cost, product))
        assert plan is not None
        assert chosen.plans[0].cost == plan.cost and chosen.plans[0].root == plan.root


def _row_file(tmp_path: Path, n: int) -> Path:
    """row_on_base(n) as an assembly file (JSON is YAML)."""
    parts = ["base"] + [f"p{k}" for k in range(1, n)]
    contacts = [{"parts": [p, "base"], "free": ["+z"]} for p in parts[1:]]
    contacts += [{"parts": [parts[k], parts[k + 1]], "free": ["+z", "-z"]} for k in range(1, n - 1)]
    path = tmp_path / f"row{n}.yaml"
    path.write_text(json.dumps({"name": f"row-{n}", "parts": parts, "contacts": contacts}))
    return path


def test_best_past_reach_is_one_line_naming_the_flags(tmp_path: Path, capsys) -> None:
    from hyperarc.cli import main

    path = _row_file(tmp_path, 22)

    def run(*args: str) -> tuple[int, str, str]:
        code = 0
        try:
            main(["best", str(path), *args])
        except SystemExit as stop:
            code = int(stop.code or 0)
        out = capsys.readouterr()
        return code, out.out, out.err

    for args in ((), ("--json",)):
        code, out, err = run(*args)
        assert code != 0 and out == ""
        lines = err.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in err
        assert "dp stopped" in lines[0] and "--search aostar" in lines[0]
        assert "--max-nodes" in lines[0]
    code, out, err = run("--search", "aostar", "--json")
    assert code == 0, err
    assert json.loads(out)["plans"][0]["cost"] == 21.0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["row22.yaml"]  # nothing written


@pytest.mark.slow
def test_the_push_device_stops_dp_in_seconds_naming_search_aostar() -> None:
    # The 58-part import with its threads' axes as session 10 imports them: a plan exists,
    # and dp's complete graph is far past reach (it ran ~7 min into the memory budget).
    push = read_product(ROOT / "benchmarks" / "data" / "push_device.yaml")
    with pytest.raises(LimitExceeded) as stopped:
        plan_best(push, "operations")
    assert "search" in stopped.value.parameters
    assert str(stopped.value).startswith(("dp stopped", "generation stopped"))
    assert plan_best(push, "operations", search="aostar").plans[0].cost == push.n_parts - 1
