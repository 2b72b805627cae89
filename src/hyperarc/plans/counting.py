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


# Counts grow fast (a product's sequences pass 2^63 from about 17 parts), but most nodes are
# small and their counts are not. Each size level is summed in the cheapest exact arithmetic:
# float64 while every value stays below 2^53, int64 while they stay below 2^62 (the float
# sums say which), and Python integers beyond.
EXACT_FLOAT = 2.0**53
"""Below this, float64 products and sums of integers are exact: every step is an integer
float64 represents, and rounding is monotonic, so a float sum past it is past it exactly."""

INT64_SAFE = 2.0**62
"""A level whose float estimate stays below this cannot overflow int64 (the estimate is off
by far less than the factor 2 left to 2^63)."""


def _count(graph: AndOrGraph, interleave: bool) -> np.ndarray:
    sizes = graph.node_sizes
    offsets = graph.arc_offsets
    counts = np.zeros(graph.n_nodes, dtype=object)  # exact Python integers
    estimate = np.zeros(graph.n_nodes, dtype=np.float64)  # as floats (inf when too large)
    small = np.zeros(graph.n_nodes, dtype=np.int64)  # as int64 while they fit, else 0
    leaves = sizes == 1
    counts[leaves], estimate[leaves], small[leaves] = 1, 1.0, 1
    ways = (
        _Interleavings(sizes[graph.arc_base] - 1, sizes[graph.arc_moving] - 1)
        if interleave
        else None
    )
    with np.errstate(over="ignore", invalid="ignore"):  # inf and nan only send a level on
        for size, lo, hi in _levels(graph):
            a0, a1 = int(offsets[lo]), int(offsets[hi])
            if size == 1 or a0 == a1:
                continue
            base, moving = graph.arc_base[a0:a1], graph.arc_moving[a0:a1]
            has_arcs = offsets[lo + 1 : hi + 1] > offsets[lo:hi]
            starts = (offsets[lo:hi] - a0)[has_arcs]
            idx = np.arange(lo, hi)[has_arcs]
            product = estimate[base] * estimate[moving]
            if ways is not None:
                product *= ways.floats(a0, a1)
            sums = np.add.reduceat(product, starts)
            estimate[idx] = sums
            largest = sums.max()
            if largest < EXACT_FLOAT:
                small[idx] = sums.astype(np.int64)
            elif largest < INT64_SAFE:
                product_int = small[base] * small[moving]
                if ways is not None:
                    product_int *= ways.ints(a0, a1)
                small[idx] = np.add.reduceat(product_int, starts)
            else:
                exact = counts[base] * counts[moving]
                if ways is not None:
                    exact *= ways.exact(a0, a1)
                exact = np.add.reduceat(exact, starts)
                counts[idx] = exact
                fits = sums < INT64_SAFE  # nan (inf times a dead end's 0) does not
                small[idx[fits]] = np.array(exact[fits].tolist(), dtype=np.int64)
                continue
            counts[idx] = small[idx].tolist()
    return counts


class _Interleavings:
    """Per hyperarc, C(p + q, p): the ways to interleave p and q operations.

    Each binomial is computed once per distinct (p, q) pair that occurs, so the work is sized
    to the graph's hyperarcs, never to a table over every pair of sizes up to the part count;
    hyperarcs read them by one integer key per pair, as floats, int64 (0 where too large) or
    exact integers.
    """

    def __init__(self, p: np.ndarray, q: np.ndarray) -> None:
        self.span = int(q.max()) + 1 if len(q) else 1
        self.key = p.astype(np.int64) * self.span + q
        size = (int(p.max()) + 1) * self.span if len(p) else 1
        if size <= 4 * len(self.key) + 1024:  # mark a flat table: faster than a sort
            present = np.zeros(size, dtype=bool)
            present[self.key] = True
            pairs = np.flatnonzero(present)
        else:
            pairs = np.unique(self.key)
        values = [comb(k // self.span + k % self.span, k // self.span) for k in pairs.tolist()]
        self.table = np.zeros(size, dtype=object)
        self.table[pairs] = values
        self.float_table = np.zeros(size, dtype=np.float64)
        self.float_table[pairs] = [float(v) if v.bit_length() < 1000 else np.inf for v in values]
        self.int_table = np.zeros(size, dtype=np.int64)
        self.int_table[pairs] = [v if v < 2**63 else 0 for v in values]

    def floats(self, a0: int, a1: int) -> np.ndarray:
        return self.float_table[self.key[a0:a1]]

    def ints(self, a0: int, a1: int) -> np.ndarray:
        return self.int_table[self.key[a0:a1]]

    def exact(self, a0: int, a1: int) -> np.ndarray:
        return self.table[self.key[a0:a1]]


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
