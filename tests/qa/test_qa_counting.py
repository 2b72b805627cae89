"""Issue 10, defect 14: plan counts are sized to the graph, not to the square of the parts."""

from __future__ import annotations

from math import comb
from pathlib import Path

import numpy as np

from hyperarc.andor import generate
from hyperarc.andor.graph import AndOrGraph
from hyperarc.model import Assembly
from hyperarc.plans import counting
from hyperarc.readwrite import read_product

ROOT = Path(__file__).resolve().parents[2]
PUMP = ROOT.parent / "shared/data/aplan-benchmark/005_centrifugal_pump"


def one_node_graph(n_parts: int) -> AndOrGraph:
    """The graph of n parts without contacts: only the product, which cannot be split."""
    assembly = Assembly(tuple(f"p{k}" for k in range(n_parts)))
    empty = np.zeros(0, dtype=np.int64)
    return AndOrGraph(
        assembly,
        np.array([assembly.product], dtype=object),
        empty,
        empty,
        empty,
        np.zeros(0, dtype=np.uint64),
        np.zeros(2, dtype=np.int64),
    )


class CountedComb:
    """`math.comb` that counts its calls and stops a run that makes too many."""

    def __init__(self, budget: int) -> None:
        self.calls = 0
        self.budget = budget

    def __call__(self, n: int, k: int) -> int:
        self.calls += 1
        if self.calls > self.budget:
            raise AssertionError(f"more than {self.budget} binomials computed")
        return comb(n, k)


def test_defect_14_ten_thousand_parts_one_node(monkeypatch) -> None:
    counted = CountedComb(budget=0)
    monkeypatch.setattr(counting, "comb", counted)
    graph = one_node_graph(10_000)
    assert counting.count_sequences(graph) == 0
    assert counting.count_solution_trees(graph) == 0
    assert counted.calls == 0


def test_binomials_only_for_the_size_pairs_that_occur(monkeypatch) -> None:
    graph = generate(read_product(PUMP))
    sizes = graph.node_sizes
    pairs = {
        (int(sizes[b]) - 1, int(sizes[m]) - 1)
        for b, m in zip(graph.arc_base, graph.arc_moving, strict=True)
    }
    counted = CountedComb(budget=len(pairs))
    monkeypatch.setattr(counting, "comb", counted)
    assert counting.count_sequences(graph) == 826761540318916622040  # as before the change
    assert counted.calls == len(pairs)


def test_dead_end_lines_are_bounded_for_many_parts(cli, tmp_path) -> None:
    """A product of many parts without contacts: one dead end, explained in one short line
    (naming every part in every reason made the explanation quadratic in the parts)."""
    path = tmp_path / "many.yaml"
    path.write_text("parts: [" + ", ".join(f"p{k}" for k in range(400)) + "]\n")
    run = cli("graph", path, "--max-nodes", "10")
    assert run.code == 0, run.err
    dead = [line for line in run.out.splitlines() if "dead end " in line]
    assert len(dead) == 1 and "(400 parts)" in dead[0] and len(dead[0]) < 600, dead
    assert "about 2^399 candidates" in dead[0]
