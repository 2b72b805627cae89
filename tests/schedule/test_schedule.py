"""On-line scheduling: every operation is feasible, every run finishes, the Monte Carlo is
reproducible chunk by chunk, and the CLI prints the keys the issue names."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import assume
from hypothesis import strategies as st
from tests.andor.strategies import assembly_documents
from tests.tiers import quick_and_deep

from hyperarc.andor import generate
from hyperarc.errors import InputError
from hyperarc.parallel import seeded_chunks
from hyperarc.readwrite import assembly_from_document, read_product
from hyperarc.schedule import STRATEGIES, ScheduleSetup, monte_carlo, run_chunk, run_once

ROOT = Path(__file__).resolve().parents[2]
SATELLITE = ROOT / "examples" / "satellite.yaml"


def _scheduler_only_performs_feasible_operations_and_finishes(document, slots, rng) -> None:
    graph = generate(assembly_from_document(document))
    try:
        setup = ScheduleSetup.of(graph, slots, candidates=4, pilot_runs=5)
    except InputError:
        assume(False)
    n = graph.assembly.n_parts
    order = list(range(n))
    rng.shuffle(order)
    for strategy in STRATEGIES:
        trace: list[tuple[str, int, int]] = []
        total = run_once(setup, strategy, order, trace=trace)
        on_hand: set[int] = set()
        mates = 0
        for kind, a, b in trace:
            if kind != "mate":
                continue
            mates += 1
            for item in (a, b):
                if item.bit_count() == 1 and item not in on_hand:
                    on_hand.add(item)  # a part taken as it arrived
            assert a in on_hand and b in on_hand and not a & b
            assert (a, b) in setup.hyperarcs or (b, a) in setup.hyperarcs
            if strategy != "andor":
                tree = setup.tree if strategy == "precedence" else setup.fixed_tree
                assert set(tree[a | b]) == {a, b}
            on_hand -= {a, b}
            on_hand.add(a | b)
        assert mates == n - 1
        if n > 1:
            assert on_hand == {graph.assembly.product}
        buffered = sum(1 for t in trace if t[0] == "buffer")
        retrieved = sum(1 for t in trace if t[0] == "retrieve")
        assert buffered == retrieved and total == mates + buffered + retrieved


(
    test_scheduler_only_performs_feasible_operations_and_finishes,
    test_scheduler_only_performs_feasible_operations_and_finishes_deep,
) = quick_and_deep(
    assembly_documents(max_parts=7), st.integers(1, 3), st.randoms(use_true_random=False), deep=80
)(_scheduler_only_performs_feasible_operations_and_finishes)


def test_fixed_follows_its_sequence_in_order() -> None:
    setup = ScheduleSetup.of(generate(read_product(SATELLITE)), 1)
    trace: list[tuple[str, int, int]] = []
    run_once(setup, "fixed", [4, 3, 2, 1, 0], trace=trace)
    built = [a | b for kind, a, b in trace if kind == "mate"]
    assert tuple(built) == setup.sequence


def test_monte_carlo_is_the_concatenation_of_seeded_chunks() -> None:
    setup = ScheduleSetup.of(generate(read_product(SATELLITE)), 2)
    report = monte_carlo(setup, runs=25, seed=7, chunk_runs=10)
    chunks = seeded_chunks(25, 7, 10)  # the one chunking of every Monte Carlo in hyperarc
    assert [c.runs for c in chunks] == [10, 10, 5]
    parts = [run_chunk(setup, chunk).operations for chunk in chunks]
    assert np.array_equal(report.operations, np.concatenate(parts))
    again = monte_carlo(setup, runs=25, seed=7, chunk_runs=10)
    assert np.array_equal(report.operations, again.operations)
    # andor allows every mate the precedence diagram allows: never more operations here.
    assert report.stats("andor").mean_operations <= report.stats("precedence").mean_operations


@pytest.mark.slow
def test_schedule_cli_json_keys_and_errors(tmp_path: Path) -> None:
    run = [sys.executable, "-m", "hyperarc", "schedule", str(SATELLITE)]
    result = subprocess.run(
        [*run, "--runs", "200", "--seed", "3", "--fixture-slots", "2", "--json"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 0, result.stderr
    doc = json.loads(result.stdout)
    for name in ("fixed", "precedence", "andor"):
        entry = doc["strategies"][name]
        assert isinstance(entry["mean_operations"], float)
        assert isinstance(entry["improvement"], float)
    assert doc["strategies"]["fixed"]["improvement"] == 0.0
    bad = subprocess.run(
        [*run, "--fixture-slots", "0"], capture_output=True, text=True, check=False
    )
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1
    assert "--fixture-slots" in bad.stderr


@pytest.mark.parametrize("slots", [1, 2])
def test_plot_is_written(tmp_path: Path, slots: int) -> None:
    from hyperarc.drawing.schedule import draw_schedule

    setup = ScheduleSetup.of(generate(read_product(SATELLITE)), slots)
    target = tmp_path / "ops.png"
    draw_schedule(monte_carlo(setup, runs=50, seed=1), target)
    assert target.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.slow
def test_schedule_json_has_the_optimal_policies_or_says_why_not() -> None:
    run = [sys.executable, "-m", "hyperarc", "schedule", str(SATELLITE), "--runs", "100"]
    doc = json.loads(subprocess.run([*run, "--json"], capture_output=True, text=True).stdout)
    assert doc["policy"] == "greedy" and doc["optimal_note"] == ""
    best = doc["optimal"]
    assert best["presentation"] == "random order" and best["plans_searched"] == 4
    for name in ("fixed", "precedence", "andor"):
        # never above the greedy rule's mean by more than the Monte Carlo's noise
        greedy = doc["strategies"][name]["ci95"][1]
        assert best["strategies"][name]["expected_operations"] <= greedy
    assert best["strategies"]["andor"]["expected_operations"] == pytest.approx(5.8)
    off = subprocess.run([*run, "--max-states", "0", "--json"], capture_output=True, text=True)
    doc = json.loads(off.stdout)
    assert doc["optimal"] is None and "greedy rule only" in doc["optimal_note"]
    text = subprocess.run([*run, "--max-states", "10"], capture_output=True, text=True).stdout
    assert "optimal policies: not computed: more than 10 states" in text
    bad = subprocess.run([*run, "--max-states", "-1"], capture_output=True, text=True)
    assert bad.returncode == 2 and "--max-states" in bad.stderr
    assert len(bad.stderr.strip().splitlines()) == 1


def test_schedule_report_progress_counts_chunks_then_the_exact_process() -> None:
    from hyperarc.schedule.analysis import schedule_report

    graph = generate(read_product(SATELLITE))
    calls: list[tuple[int, int]] = []
    report = schedule_report(graph, 2, 2500, 0, progress=lambda d, t: calls.append((d, t)))
    assert calls == [(1, 4), (2, 4), (3, 4), (4, 4)] and report.optimal is not None
    calls.clear()
    schedule_report(graph, 2, 2500, 0, max_states=0, progress=lambda d, t: calls.append((d, t)))
    assert calls == [(1, 3), (2, 3), (3, 3)]


def test_the_optimal_policies_line_counts_one_shape_in_the_singular() -> None:
    """qa (session 10): the satellite's line read "4 plans searched as 1 shapes, 1 sequences
    valued"."""
    import hyperarc
    from hyperarc.schedule.analysis import schedule_product

    text = schedule_product(hyperarc.load(SATELLITE), runs=50, seed=0).text()
    assert "4 plans searched as 1 shape, 1 sequence valued):" in text
    # and the optimal policies' diagram is told apart from the pilot's (another tree here)
    assert "precedence diagram (best of the pilot): (FPMAB FPMB|A (FPMB FPM|B (FPM F|PM" in text
    assert "best precedence diagram (optimal policies): (FPMAB FPMB|A (FPMB FPM|B (FPM FP|M" in text
