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
from hyperarc.errors import check_integer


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
    ways = (
        _interleavings(sizes[graph.arc_base] - 1, sizes[graph.arc_moving] - 1)
        if interleave
        else None
    )
    for size, lo, hi in _levels(graph):
        if size == 1:
            continue
        a0, a1 = int(offsets[lo]), int(offsets[hi])
        if a0 == a1:
            continue
        product = counts[graph.arc_base[a0:a1]] * counts[graph.arc_moving[a0:a1]]
        if ways is not None:
            product = product * ways[a0:a1]
        starts = offsets[lo:hi] - a0
        has_arcs = offsets[lo + 1 : hi + 1] > offsets[lo:hi]
        sums = np.add.reduceat(product, starts[has_arcs])
        idx = np.arange(lo, hi)[has_arcs]
        counts[idx] = sums
    return counts


def _interleavings(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Per hyperarc, C(p + q, p): the ways to interleave p and q operations.

    Each binomial is computed once per distinct (p, q) pair that occurs, so the work is sized
    to the graph's hyperarcs, never to a table over every pair of sizes up to the part count.
    """
    out = np.empty(len(p), dtype=object)
    if len(p) == 0:
        return out
    # One integer key per pair, and the pairs that occur found by marking a flat table (or a
    # flat sort when the table would be large): far faster than np.unique over rows (shear
    # mold, 3 million hyperarcs: 9 s before).
    span = int(q.max()) + 1
    key = p.astype(np.int64) * span + q
    size = (int(p.max()) + 1) * span
    if size <= 4 * len(key) + 1024:
        present = np.zeros(size, dtype=bool)
        present[key] = True
        table = np.empty(size, dtype=object)
        table[present] = [
            comb(int(k) // span + int(k) % span, int(k) // span) for k in np.flatnonzero(present)
        ]
        out[:] = table[key]
        return out
    keys, inverse = np.unique(key, return_inverse=True)
    values = np.empty(len(keys), dtype=object)
    values[:] = [comb(int(k) // span + int(k) % span, int(k) // span) for k in keys]
    out[:] = values[inverse.reshape(-1)]
    return out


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
    check_integer(node, "node", low=0, high=graph.n_nodes - 1)
    return tree_counts(graph)[node]


def count_sequences(graph: AndOrGraph, node: int = 0) -> int:
    """Linear assembly sequences (linear extensions of all solution trees) from `node`.

    >>> from hyperarc.andor import generate
    >>> from hyperarc.synthetic import chain
    >>> count_sequences(generate(chain(5)))  # (n - 1)! for a row of n discs
    24
    """
    check_integer(node, "node", low=0, high=graph.n_nodes - 1)
    return sequence_counts(graph)[node]
