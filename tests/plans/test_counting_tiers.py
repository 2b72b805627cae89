"""Counts summed in float64, int64 or Python integers per level equal the plain recurrence.

`plans.counting` picks the cheapest exact arithmetic per size level; these graphs cross all
three (sequences of chain(40) reach 39!, past 2^63), with dead ends (count 0) among them, and
are checked node by node against the recurrence written with Python integers only.
"""

from __future__ import annotations

from math import comb

import pytest

from hyperarc.andor import generate
from hyperarc.feasibility import PredicateChecker
from hyperarc.plans.counting import sequence_counts, tree_counts
from hyperarc.synthetic import chain, grid, stack


def _recurrence(graph, interleave: bool) -> list[int]:
    sizes = graph.node_sizes.tolist()
    base, moving = graph.arc_base.tolist(), graph.arc_moving.tolist()
    offsets = graph.arc_offsets.tolist()
    counts = [0] * graph.n_nodes
    for node in range(graph.n_nodes - 1, -1, -1):  # children have higher indices
        if sizes[node] == 1:
            counts[node] = 1
            continue
        total = 0
        for arc in range(offsets[node], offsets[node + 1]):
            b, m = base[arc], moving[arc]
            ways = comb(sizes[node] - 2, sizes[b] - 1) if interleave else 1
            total += counts[b] * counts[m] * ways
        counts[node] = total
    return counts


def _no_split_of_d3_to_d5(assembly, base, moving, direction) -> bool:
    return base | moving != {"d3", "d4", "d5"}


@pytest.mark.parametrize(
    "make",
    [
        lambda: generate(chain(40)),
        lambda: generate(chain(40), checkers=[PredicateChecker(_no_split_of_d3_to_d5)]),
        lambda: generate(stack(66)),
        lambda: generate(grid(3, 3)),
    ],
    ids=["chain40", "chain40-dead-end", "stack66", "grid3x3"],
)
def test_counts_equal_the_integer_recurrence(make) -> None:
    graph = make()
    assert tree_counts(graph) == _recurrence(graph, interleave=False)
    assert sequence_counts(graph) == _recurrence(graph, interleave=True)


def test_a_dead_end_counts_nothing_and_the_tiers_see_it() -> None:
    graph = generate(chain(40), checkers=[PredicateChecker(_no_split_of_d3_to_d5)])
    assert len(graph.dead_ends) == 1
    sequences = sequence_counts(graph)
    assert sequences[int(graph.dead_ends[0])] == 0
    without_the_rule = sequence_counts(generate(chain(40)))[0]
    assert 2**63 < sequences[0] < without_the_rule
