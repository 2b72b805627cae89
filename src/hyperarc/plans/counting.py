"""Exact counts of assembly plans without enumerating them (dynamic programming).

Seed section II: each solution tree of the AND/OR graph from the product node is a plan (a
partial order of operations). Over the topological order of the graph (decreasing node size):

* trees(single part) = 1; trees(node) = sum over its hyperarcs of trees(base) * trees(moving);
  a dead end has none, so it counts 0;
* a tree over a node of k parts holds k - 1 operations; the linear sequences of a tree
  interleave those of its two subtrees freely, so
  sequences(node) = sum over hyperarcs of sequences(base) * sequences(moving)
  * C(|base| - 1 + |moving| - 1, |base| - 1).

Different trees have different sets of operations, so the sequences of different trees are
different and the sums count distinct plans. Counts are exact Python integers.
"""

from __future__ import annotations

from math import comb

import numpy as np

from hyperarc.andor.graph import AndOrGraph


def _levels(graph: AndOrGraph) -> list[tuple[int, int, int]]:
    """``(size, first node, end node)`` per size, smallest first (nodes are sorted by size)."""
    sizes = graph.node_sizes
    out = []
    start = 0
    while start < len(sizes):
        end = start
        while end < len(sizes) and sizes[end] == sizes[start]:
            end += 1
        out.append((int(sizes[start]), start, end))
        start = end
    return out[::-1]


def _count(graph: AndOrGraph, interleave: bool) -> np.ndarray:
    n = graph.n_nodes
    counts = np.empty(n, dtype=object)
    counts[:] = 0
    sizes = graph.node_sizes
    counts[sizes == 1] = 1
    offsets = graph.arc_offsets
    base_size = sizes[graph.arc_base]
    moving_size = sizes[graph.arc_moving]
    ways_table = _interleavings(int(sizes.max()) if n else 1)
    for size, lo, hi in _levels(graph):
        if size == 1:
            continue
        a0, a1 = int(offsets[lo]), int(offsets[hi])
        if a0 == a1:
            continue
        product = counts[graph.arc_base[a0:a1]] * counts[graph.arc_moving[a0:a1]]
        if interleave:
            product = product * ways_table[base_size[a0:a1] - 1, moving_size[a0:a1] - 1]
        starts = offsets[lo:hi] - a0
        has_arcs = offsets[lo + 1 : hi + 1] > offsets[lo:hi]
        sums = np.add.reduceat(product, starts[has_arcs])
        idx = np.arange(lo, hi)[has_arcs]
        counts[idx] = sums
    return counts


def _interleavings(max_size: int) -> np.ndarray:
    """``table[p, q]`` = C(p + q, p): ways to interleave p and q operations."""
    table = np.empty((max_size, max_size), dtype=object)
    for p in range(max_size):
        for q in range(max_size):
            table[p, q] = comb(p + q, p)
    return table


def tree_counts(graph: AndOrGraph) -> list[int]:
    """Number of solution trees (complete disassembly plans) from every node."""
    return [int(c) for c in _count(graph, interleave=False)]


def sequence_counts(graph: AndOrGraph) -> list[int]:
    """Number of linear assembly sequences from every node."""
    return [int(c) for c in _count(graph, interleave=True)]


def count_solution_trees(graph: AndOrGraph, node: int = 0) -> int:
    """Solution trees of the AND/OR graph from `node` (default: the product).

    >>> from hyperarc.andor import generate
    >>> from hyperarc.synthetic import chain
    >>> count_solution_trees(generate(chain(5)))  # Catalan(4) ways to split a row of 5
    14
    """
    return tree_counts(graph)[node]


def count_sequences(graph: AndOrGraph, node: int = 0) -> int:
    """Linear assembly sequences (linear extensions of all solution trees) from `node`.

    >>> from hyperarc.andor import generate
    >>> from hyperarc.synthetic import chain
    >>> count_sequences(generate(chain(5)))  # (n - 1)! for a row of n discs
    24
    """
    return sequence_counts(graph)[node]
