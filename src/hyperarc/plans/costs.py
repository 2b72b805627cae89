"""One cost model for every command that chooses a plan (seed section II).

Seed section II proposes "the assignment of weights to hyperarcs using criteria of a)
operation complexity, and b) subassembly degrees of freedom, or parts entropy", and a generic
search such as AO* over the AND/OR graph for the cheapest plan. A cost here is an object with

* a `name`;
* `split_weights(assembly, batch)`: one non-negative weight per split of a `SplitBatch`,
  computed on the batch's mask arrays (no Python call per split), and `arc_weights(graph)` for
  every hyperarc of a complete graph (the shear mold's three million arcs in a fraction of a
  second);
* `lower_bound(assembly, nodes)`: per node, a number that no complete disassembly of the node
  undercuts (the admissible heuristic of AO*); `exact_bound` says when it is the true optimum;
* `direction_change`: a weight charged when an operation's direction differs from the
  direction of the operation that produced its subassembly (see below).

A plan's cost is the sum of its hyperarcs' weights plus `direction_change` times the number of
changes of direction. A change is counted between an operation and the one that made the
subassembly it splits, i.e. along every branch of the plan's tree: this is the "operation
before" in every linear order of the plan, which keeps the cost a property of the plan
(the repair search, which has one fixed order of steps, counts it between consecutive steps;
see `hyperarc.repair.costs`). Directions are those along which the moving side leaves the
base; an operation with several directions takes the cheapest.

`COSTS` maps names to factories; `register_cost` adds a user's own, `resolve_cost` turns a
user's ``--cost`` text (a name, ``name:key=value,...``, or a weights file) into a cost.
"""

from __future__ import annotations

import heapq
import math
import weakref
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field, fields, replace
from functools import cached_property, lru_cache
from pathlib import Path
from typing import Any, ClassVar, Protocol, runtime_checkable

import numpy as np

from hyperarc.andor.graph import AndOrGraph
from hyperarc.errors import InputError, ParameterError, ParameterTypeError, excerpt
from hyperarc.feasibility.checkers import SplitBatch
from hyperarc.fileio.kinds import NATIVE_SUFFIXES
from hyperarc.model.assembly import Assembly
from hyperarc.model.masks import (
    UnionTable,
    any_bits,
    lowest_bit,
    mask_constant,
    popcounts,
    same_masks,
)
from hyperarc.words import NUMBER


@runtime_checkable
class PlanCost(Protocol):
    """What a search needs from a cost (see the module docstring).

    Every built-in cost satisfies it, and so must a cost given to `register_cost`: a name,
    the weight of each split, an admissible lower bound per node, the named terms of the
    weight and the settings a report prints.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> cost = resolve_cost("operations", satellite)
    >>> isinstance(cost, PlanCost), cost.name, cost.exact_bound
    (True, 'operations', True)
    >>> graph = hyperarc.generate(satellite)
    >>> cost.split_weights(satellite, graph_batch(graph)).tolist()
    [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
    >>> cost.lower_bound(satellite, graph.node_masks[:1]).tolist()  # FPMAB: 4 operations
    [4.0]
    """

    # Read-only properties, so frozen dataclasses satisfy the protocol (mypy).
    @property
    def name(self) -> str: ...
    @property
    def direction_change(self) -> float: ...
    @property
    def exact_bound(self) -> bool:
        """Whether `lower_bound` is the optimum itself (AO* then goes straight to a plan)."""
        ...

    @property
    def additive_bound(self) -> bool:
        """Whether `lower_bound` is a sum of totals every complete disassembly pays, so that
        bound(node) - sum bound(piece) bounds the joining of pieces (AO* replanning)."""
        ...

    @property
    def repair_monotone(self) -> bool:
        """Whether a reassembly never costs less than the disassembly before it (repair's
        best-first search may stop early, `hyperarc.repair.best`)."""
        ...

    def split_weights(self, assembly: Assembly, batch: SplitBatch) -> np.ndarray:
        """float64 weight >= 0 of each split of `batch`."""
        ...

    def arc_weights(self, graph: AndOrGraph) -> np.ndarray:
        """float64 weight of every hyperarc of `graph`."""
        ...

    def lower_bound(self, assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
        """float64 admissible lower bound of the cost of disassembling each node completely
        (direction changes not included: the searches add `direction_changes_needed`)."""
        ...

    def terms(self, assembly: Assembly, batch: SplitBatch) -> Mapping[str, np.ndarray]:
        """The named terms whose sum is `split_weights` (one term named after the cost when
        it has no parts); the direction change is the searches' own term."""
        ...

    def settings(self) -> Mapping[str, Any]:
        """The cost's weights by name, for reports (``describe``)."""
        ...


@runtime_checkable
class ConnectedBound(Protocol):
    """A cost that bounds tighter when every subassembly a plan may use is connected through
    the liaison graph (the default stability check, or every pair in contact): then the
    operation that leaves a part single separates it from one of its contact neighbours, and
    every operation breaks a contact (`singles_bound`). AO* asks for it when its expander
    keeps both sides of every split connected (`hyperarc.plans.aostar.estimates`).

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> cost = resolve_cost("complexity", satellite)
    >>> operations = resolve_cost("operations", satellite)
    >>> isinstance(cost, ConnectedBound), isinstance(operations, ConnectedBound)
    (True, False)
    >>> product = hyperarc.generate(satellite).node_masks[:1]
    >>> cost.lower_bound(satellite, product).round(2).tolist(), cost.connected_lower_bound(
    ...     satellite, product
    ... ).round(2).tolist()
    ([10.0], [13.33])
    """

    def connected_lower_bound(self, assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
        """`PlanCost.lower_bound` for nodes each connected through the liaison graph, whose
        disassemblies use only such subassemblies."""
        ...


@runtime_checkable
class SideWeights(Protocol):
    """A cost whose split weight is a value of its base side plus the same value of its
    moving side (`Freedom`: the two subassemblies' degrees of freedom). AO* then computes the
    value once per node it finds instead of twice per split.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> graph = hyperarc.generate(satellite)
    >>> [graph.node_name(i) for i in (0, 3, 4, 6)]
    ['FPMAB', 'FPM', 'FP', 'F']
    >>> cost = resolve_cost("freedom", satellite)
    >>> isinstance(cost, SideWeights)
    True
    >>> cost.side_weights(satellite, graph.node_masks[[4, 6]]).tolist()  # FP, F
    [2.0, 0.0]
    """

    def side_weights(self, assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
        """Per node, its share of the weight of every split it is a side of."""
        ...


@runtime_checkable
class DeviceAccuracy(Protocol):
    """A cost whose weights depend on a positioning device's accuracy (file units) declares
    it: the `accuracy` it was made with, and `with_accuracy`, the same cost for another
    device. Only such a cost takes ``accuracy`` (`check_accuracy`, `resolve_cost`); the
    built-in one is `PositionalEntropy` (Sanderson's positional entropy, seed section II).

    Examples
    --------
    >>> isinstance(PositionalEntropy(), DeviceAccuracy), isinstance(Operations(), DeviceAccuracy)
    (True, False)
    >>> PositionalEntropy().with_accuracy(0.3).accuracy
    0.3
    """

    @property
    def accuracy(self) -> float: ...

    def with_accuracy(self, accuracy: float) -> PlanCost:
        """The same cost for a device of accuracy `accuracy`."""
        ...


class SplitLookup(Protocol):
    """What a cost's `ChecksSplits.check_against` asks of the splits a search may use: an
    `AndOrGraph`, or the splits AO* expands on demand (`hyperarc.plans.select`).

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> graph.has_split(0b11111, 0b01000)  # an AndOrGraph is one: FPMAB|A is a hyperarc
    True
    """

    def has_split(self, parent: int, side: int) -> bool:
        """Whether `side` is the base or the moving side of a feasible split of node
        `parent` (masks)."""
        ...


@runtime_checkable
class ChecksSplits(Protocol):
    """A cost that names splits of its own (a weights file's tasks, `TaskWeights`) declares
    a check of them against the splits the search may use; every search calls it before
    planning (`check_against_splits`), so a named split that is not feasible is a one-line
    error instead of a weight silently never charged.

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> isinstance(TaskWeights(), ChecksSplits)
    True
    >>> TaskWeights({(0b11111, 0b01000): 2.0}).check_against(graph)  # FPMAB|A: a hyperarc
    """

    def check_against(self, graph: SplitLookup) -> None:
        """Raise `InputError` (one line) when a split the cost names is not in `graph`."""
        ...


def check_against_splits(graph: SplitLookup, cost: object) -> None:
    """Run `cost`'s own check of the splits it names (`ChecksSplits`), when it declares one;
    any other cost has nothing to check.

    The graph comes first, then the cost, as in every function that takes them.

    Parameters
    ----------
    graph : SplitLookup
        The splits the search may use (an `AndOrGraph`, say).
    cost : PlanCost or repair.costs.OperationCost
        The cost.

    Raises
    ------
    InputError
        A split the cost names is not feasible.

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> check_against_splits(graph, Operations())  # nothing named, nothing to check
    >>> check_against_splits(graph, TaskWeights({(0b11111, 0b00001): 2.0}, "w.yaml"))
    Traceback (most recent call last):
    ...
    hyperarc.errors.InputError: w.yaml: task is no hyperarc of the AND/OR graph (not a ...
    """
    if isinstance(cost, ChecksSplits):
        cost.check_against(graph)


def graph_batch(graph: AndOrGraph) -> SplitBatch:
    """All hyperarcs of `graph` as one `SplitBatch` of masks.

    Parameters
    ----------
    graph : AndOrGraph
        A generated graph.

    Returns
    -------
    SplitBatch
        Row k is hyperarc k: its parent, base and moving masks and its directions.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> graph = hyperarc.generate(satellite)
    >>> batch = graph_batch(graph)
    >>> len(batch) == graph.n_hyperarcs, graph.hyperarc(0).parent, graph.node_name(0)
    (True, 31, 'FPMAB')
    >>> batch.parent[:2].tolist(), batch.base[:2].tolist(), batch.moving[:2].tolist()
    ([31, 31], [23, 15], [8, 16])
    """
    m = graph.node_masks
    return SplitBatch(
        m[graph.arc_parent], m[graph.arc_base], m[graph.arc_moving], graph.arc_directions
    )


def _has(masks: np.ndarray, mask: int) -> np.ndarray:
    """Whether each mask shares a part with `mask`."""
    return any_bits(masks & mask_constant(mask, masks))


def _holds(masks: np.ndarray, mask: int) -> np.ndarray:
    """Whether each mask holds all parts of `mask`."""
    m = mask_constant(mask, masks)
    return ~any_bits(m & ~masks)


def _kinds(assembly: Assembly, threaded: bool | None) -> list[int]:
    """Attachment indices: all (None), only the threaded ones (True), or all others (False)."""
    return [
        k for k, a in enumerate(assembly.attachments) if threaded is None or a.threaded == threaded
    ]


def attachments_cut(
    assembly: Assembly, batch: SplitBatch, threaded: bool | None = None
) -> np.ndarray:
    """Fastening work of each split: releasable attachments it releases (read as assembly:
    fastens) and permanent joints it makes — `Assembly.release_matrix`, one rule per kind.
    `threaded`: count only threads (True: the split's unscrews), only the others (False),
    or all (None).

    Parameters
    ----------
    assembly : Assembly
        The product.
    batch : SplitBatch
        The splits.
    threaded : bool or None, optional
        Which attachments count: threads only, all but threads, or all.

    Returns
    -------
    numpy.ndarray
        float64, one count per split.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> batch = graph_batch(hyperarc.generate(satellite))
    >>> attachments_cut(satellite, batch).tolist()  # each split releases one lock or bolt set
    [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
    >>> attachments_cut(satellite, batch, threaded=True).tolist()  # it has no threads
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    """
    chosen = _kinds(assembly, threaded)
    if not chosen:
        return np.zeros(len(batch), dtype=np.float64)
    released = assembly.release_matrix(batch.base, batch.moving)[:, chosen]
    return released.sum(axis=1).astype(np.float64)


def contacts_broken(assembly: Assembly, batch: SplitBatch) -> np.ndarray:
    """Contacts (liaison-graph edges) between the two sides of each split.

    Parameters
    ----------
    assembly : Assembly
        The product.
    batch : SplitBatch
        The splits.

    Returns
    -------
    numpy.ndarray
        float64, one count per split.

    Examples
    --------
    >>> from hyperarc.synthetic import chain
    >>> from hyperarc.feasibility.checkers import SplitBatch
    >>> row = chain(3)  # d0 - d1 - d2, each touching the next
    >>> def masks(*values):
    ...     return np.asarray(values, dtype=np.uint64)
    >>> splits = SplitBatch(masks(7, 7), masks(1, 5), masks(6, 2), np.zeros((2, 1), dtype=bool))
    >>> contacts_broken(row, splits).tolist()  # d0 | d1 d2 breaks one, d0 d2 | d1 two
    [1.0, 2.0]
    """
    if assembly.all_in_contact:
        return (popcounts(batch.base) * popcounts(batch.moving)).astype(np.float64)
    pairs = _pair_list(assembly.contact_neighbours)
    if _few_rows(batch.base, len(pairs[0])):
        n = assembly.n_parts
        b, m = _node_bits(batch.base, n), _node_bits(batch.moving, n)
        i, j = pairs
        across = (b[:, i] & m[:, j]) | (m[:, i] & b[:, j])
        return across.sum(axis=1).astype(np.float64)
    count = np.zeros(len(batch), dtype=np.float64)
    for part, neighbours in enumerate(assembly.contact_neighbours):
        if not neighbours:
            continue
        moves = _has(batch.moving, 1 << part)
        if moves.any():
            rows = np.flatnonzero(moves)
            count[rows] += popcounts(batch.base[rows] & mask_constant(neighbours, batch.base))
    return count


#: Up to this many rows x parts (or pairs), a multi-word batch of masks is tested as rows of
#: bits (`_node_bits`) rather than by a loop over the parts, each pass over every row's words
#: (a descent's batches of a few hundred 200-part nodes: ~20x faster).
BIT_ROW_CELLS = 1 << 20


def _few_rows(nodes: np.ndarray, width: int) -> bool:
    """Whether a batch of multi-word masks is small enough for its rows of bits."""
    return nodes.ndim == 2 and len(nodes) * max(width, nodes.shape[1] * 64) <= BIT_ROW_CELLS


@lru_cache(maxsize=16)
def _pair_list(per_part: tuple[int, ...]) -> tuple[np.ndarray, np.ndarray]:
    """The pairs i < j with j in per_part[i] (a symmetric relation), as two index arrays."""
    first, second = [], []
    for i, neighbours in enumerate(per_part):
        later = neighbours >> (i + 1)
        while later:
            low = later & -later
            first.append(i)
            second.append(i + low.bit_length())
            later ^= low
    return np.asarray(first, dtype=np.intp), np.asarray(second, dtype=np.intp)


def _pairs_inside(per_part: tuple[int, ...], nodes: np.ndarray) -> np.ndarray:
    """Per node, the number of unordered pairs {i, j} inside it with j in per_part[i]
    (`per_part` symmetric)."""
    pairs = _pair_list(per_part)
    if _few_rows(nodes, len(pairs[0])):
        b = _node_bits(nodes, len(per_part))
        return (b[:, pairs[0]] & b[:, pairs[1]]).sum(axis=1).astype(np.float64)
    twice = np.zeros(len(nodes), dtype=np.float64)
    for part, neighbours in enumerate(per_part):
        if neighbours:
            rows = np.flatnonzero(_has(nodes, 1 << part))
            twice[rows] += popcounts(nodes[rows] & mask_constant(neighbours, nodes))
    return twice / 2


def contacts_inside(assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
    """Contacts with both parts in each node (each is broken exactly once by a complete
    disassembly of the node).

    Parameters
    ----------
    assembly : Assembly
        The product.
    nodes : numpy.ndarray
        Part masks (uint64).

    Returns
    -------
    numpy.ndarray
        float64, one count per node.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> graph = hyperarc.generate(satellite)
    >>> [graph.node_name(i) for i in (0, 3, 4, 6)]
    ['FPMAB', 'FPM', 'FP', 'F']
    >>> contacts_inside(satellite, graph.node_masks[[0, 3, 4, 6]]).tolist()
    [4.0, 2.0, 1.0, 0.0]
    """
    if assembly.all_in_contact:
        k = popcounts(nodes).astype(np.float64)
        return k * (k - 1) / 2
    return _pairs_inside(assembly.contact_neighbours, nodes)


def attachments_inside(
    assembly: Assembly, nodes: np.ndarray, threaded: bool | None = None
) -> np.ndarray:
    """The fastening work every complete disassembly of each node pays (`attachments_cut`,
    with the same `threaded` choice): a releasable attachment whose parts all lie in the node
    is released exactly once (by the split whose parent still holds it); a permanent one with
    k of its parts in the node is met by exactly k - 1 splits (those separating its parts form
    a binary tree over them).

    Parameters
    ----------
    assembly : Assembly
        The product.
    nodes : numpy.ndarray
        Part masks (uint64).
    threaded : bool or None, optional
        Which attachments count, as in `attachments_cut`.

    Returns
    -------
    numpy.ndarray
        float64, one count per node.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> graph = hyperarc.generate(satellite)
    >>> [graph.node_name(i) for i in (0, 3, 4, 6)]
    ['FPMAB', 'FPM', 'FP', 'F']
    >>> attachments_inside(satellite, graph.node_masks[[0, 3, 4, 6]]).tolist()
    [4.0, 2.0, 1.0, 0.0]
    """
    count = np.zeros(len(nodes), dtype=np.float64)
    for k in _kinds(assembly, threaded):
        attachment = assembly.attachments[k]
        if attachment.releasable:
            count += _holds(nodes, attachment.mask)
        else:
            inside = popcounts(nodes & mask_constant(attachment.mask, nodes))
            count += np.maximum(inside - 1, 0)
    return count


@dataclass(frozen=True)
class _PairTables:
    """Per pair of parts i, j, how a split separating them can go.

    ``sep(i, j)``: the directions along which i, moving, hits no j (the blocking relation
    `Assembly.hits`, local and declared). Every split the generator makes separates some pair
    (i in the moving side, j in the base) along directions in ``sep(i, j)`` (separability is
    always enforced; checkers only remove directions).
    """

    #: pair[i, j] = max(|sep(i, j)|, |sep(j, i)|) (0 on the diagonal).
    pair: np.ndarray
    #: blocked[d, i, j]: d is in neither sep(i, j) nor sep(j, i).
    blocked: np.ndarray
    #: partner_free[i]: (v, contact neighbours j of i with pair[i, j] = v), v from the
    #: smallest up.
    partner_free: tuple[tuple[tuple[float, int], ...], ...]
    #: sep_counts[i, j] = |sep(i, j)| (0 on the diagonal).
    sep_counts: np.ndarray

    @cached_property
    def at_least_unions(self) -> tuple[UnionTable, ...]:
        """Per v = 1..|D|, the byte look-up table of the parts j with pair[i, j] >= v (a
        node's union in a few look-ups per word instead of a loop over its parts); built
        on first use: small batches of nodes are tested on the matrices instead."""
        n = len(self.pair)
        levels = range(1, len(self.blocked) + 1)
        return tuple(UnionTable(_row_words(self.pair >= v), n) for v in levels)

    @cached_property
    def blocked_unions(self) -> tuple[UnionTable, ...]:
        """Per direction d, the look-up table of the parts j with blocked[d, i, j]."""
        return tuple(UnionTable(_row_words(h), len(self.pair)) for h in self.blocked)


_PAIR_TABLES: dict[int, tuple[weakref.ref[Assembly], _PairTables]] = {}

#: Up to this many node x part x part cells, the pair tests of a batch of nodes run on the
#: pair matrices (`_pairs_meet`) rather than on look-up tables built for them: a search's
#: first small batches skip building the tables, larger ones (a product pass over the
#: matrix costs more than a few byte look-ups per node) use them.
DENSE_PAIR_CELLS = 1 << 16


def _pair_tables(assembly: Assembly) -> _PairTables:
    """`_PairTables` of `assembly`, computed once per assembly object (on n x n arrays)."""
    kept = _PAIR_TABLES.get(id(assembly))
    if kept is not None and kept[0]() is assembly:
        return kept[1]
    n = assembly.n_parts
    other = ~np.eye(n, dtype=bool)
    # hit[d, i, j]: i, moving along d, hits j.
    hit = np.stack([_bit_rows(row, n) for row in assembly.hits]) & other
    counts = (~hit & other).sum(axis=0)  # counts[i, j] = |sep(i, j)|
    pair = np.maximum(counts, counts.T)
    # d blocked both ways between i and j: i hits j along d and j hits i along d.
    blocked = hit & hit.transpose(0, 2, 1)
    touching = _bit_rows(assembly.contact_neighbours, n) & other
    partner_free = []
    for i in range(n):
        levels = []
        for v in np.unique(pair[i, touching[i]]).tolist():
            levels.append((float(v), _row_words((touching[i] & (pair[i] == v))[None, :])[0]))
        partner_free.append(tuple(levels))
    tables = _PairTables(pair, blocked, tuple(partner_free), np.where(other, counts, 0))
    _PAIR_TABLES[id(assembly)] = (weakref.ref(assembly), tables)
    return tables


def _dense_bits(assembly: Assembly, nodes: np.ndarray) -> np.ndarray | None:
    """The nodes as float32 rows of part bits when a batch this small is tested on the pair
    matrices (`DENSE_PAIR_CELLS`), else None."""
    n = assembly.n_parts
    if len(nodes) * n * n > DENSE_PAIR_CELLS:
        return None
    return _node_bits(nodes, n).astype(np.float32)


def _pairs_meet(bits: np.ndarray, relation: np.ndarray) -> np.ndarray:
    """Per node (float32 rows of part bits), whether relation[i, j] holds for some parts i,
    j of it: (bits @ relation)[j] counts the i in the node related to j."""
    return ((bits @ relation.astype(np.float32)) * bits).any(axis=1)


def _bit_rows(words: Sequence[int], n: int) -> np.ndarray:
    """Python-int masks as rows of bits: shape (len(words), n), bool."""
    if n <= 64:  # one machine word each: shifted in one pass, no bytes per mask
        column = np.asarray(words, dtype=np.uint64).reshape(-1, 1)
        return (column >> np.arange(n, dtype=np.uint64)) & np.uint64(1) != 0
    width = max(1, (n + 7) // 8)
    raw = b"".join(int(w).to_bytes(width, "little") for w in words)
    grid = np.frombuffer(raw, dtype=np.uint8).reshape(len(words), width)
    return np.unpackbits(grid, axis=1, bitorder="little")[:, :n].astype(bool)


def _row_words(rows: np.ndarray) -> tuple[int, ...]:
    """Rows of bits as Python-int masks (the inverse of `_bit_rows`)."""
    if rows.shape[1] <= 64:  # one machine word each
        weights = np.uint64(1) << np.arange(rows.shape[1], dtype=np.uint64)
        return tuple(np.where(rows, weights, np.uint64(0)).sum(axis=1, dtype=np.uint64).tolist())
    packed = np.packbits(rows, axis=1, bitorder="little")
    return tuple(int.from_bytes(row.tobytes(), "little") for row in packed)


def _hit_by(hits_d: tuple[int, ...], i: int, n: int) -> int:
    """Parts j that hit i when they move along the direction of `hits_d`."""
    return sum(1 << j for j in range(n) if hits_d[j] >> i & 1)


def most_free_directions(assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
    """Per node, an upper bound on the directions any split inside it can be done along: the
    largest |sep(i, j)| over its pairs of parts (`_PairTables`; 0 for a single part).

    Parameters
    ----------
    assembly : Assembly
        The product.
    nodes : numpy.ndarray
        Part masks (uint64).

    Returns
    -------
    numpy.ndarray
        float64, one bound per node.

    Examples
    --------
    >>> from hyperarc.synthetic import chain
    >>> a = chain(3)
    >>> most_free_directions(a, np.asarray([a.product], dtype=np.uint64)).tolist()
    [5.0]
    """
    tables = _pair_tables(assembly)
    out = np.zeros(len(nodes), dtype=np.float64)
    bits = _dense_bits(assembly, nodes)
    # The node reaches level v when some pair of it has pair >= v (the sets shrink as v
    # grows).
    for v in range(1, len(assembly.directions) + 1):
        if bits is not None:
            hit = _pairs_meet(bits, tables.pair >= v)
        else:
            union = tables.at_least_unions[v - 1]
            hit = any_bits(union(nodes) & nodes)
        if not hit.any():
            break
        out[hit] = float(v)
    return out


def direction_changes_needed(assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
    """Per node and state e (the direction of the operation before; the last column: none), a
    lower bound on the changes of direction of any complete disassembly of the node.

    Every pair of parts of a node is separated by exactly one operation of its disassembly,
    along a direction in sep(i, j) or sep(j, i) (`_PairTables`). A disassembly without a
    change uses one direction d for all its operations, so d must separate every pair; if no
    direction does, there is at least one change, and coming in along e there is at least
    one (at the first operation or inside) unless e does. Shape (len(nodes), |D| + 1).

    Parameters
    ----------
    assembly : Assembly
        The product.
    nodes : numpy.ndarray
        Part masks (uint64).

    Returns
    -------
    numpy.ndarray
        float64, shape (len(nodes), |D| + 1): the bound per node and incoming direction.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> graph = hyperarc.generate(satellite)
    >>> [graph.node_name(i) for i in (0, 3, 4, 6)]
    ['FPMAB', 'FPM', 'FP', 'F']
    >>> satellite.directions.names
    ('+x', '-x', '+y', '-y', '+z', '-z')
    >>> direction_changes_needed(satellite, graph.node_masks[[4, 6]]).tolist()  # FP, F
    [[1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]]

    FP comes apart along +z or -z alone; coming in along an x or y direction costs a change.
    """
    tables = _pair_tables(assembly)
    nd = len(assembly.directions)
    # common[:, d]: d separates every pair of the node (no pair inside blocked both ways).
    common = np.ones((len(nodes), nd), dtype=bool)
    bits = _dense_bits(assembly, nodes)
    for d in range(nd):
        if bits is not None:
            common[:, d] = ~_pairs_meet(bits, tables.blocked[d])
        else:
            union = tables.blocked_unions[d]
            common[:, d] = ~any_bits(union(nodes) & nodes)
    several = popcounts(nodes) >= 2
    out = np.zeros((len(nodes), nd + 1), dtype=np.float64)
    out[:, :nd] = several[:, None] & ~common
    out[:, nd] = several & ~common.any(axis=1)
    return out


def _node_bits(nodes: np.ndarray, n: int) -> np.ndarray:
    """Masks (public shape) as rows of n bools."""
    if not len(nodes):  # no shape to infer the words from
        return np.zeros((0, n), dtype=bool)
    words = nodes.reshape(len(nodes), -1).astype(np.uint64)
    raw = np.ascontiguousarray(words.astype("<u8")).view(np.uint8)
    return np.unpackbits(raw, axis=1, bitorder="little")[:, :n].astype(bool)


def lowest_part_chain_bound(
    assembly: Assembly, nodes: np.ndarray, constraint: float, handling: float, floor: np.ndarray
) -> np.ndarray:
    """A lower bound on the constraint plus handling terms of any complete disassembly of
    each node S (`Complexity`), from its lowest part r, which stays on the base side of every
    split of a subassembly holding it (the base side holds the parent's lowest part).

    Every other part j leaves r's side at one operation, whose moving side holds j: that
    operation goes along at most |sep(j, r)| directions, so it pays constraint at least
    g_j = constraint x (1 - |sep(j, r)| / |D|), and it carries its moving side (handling x
    (|M| - 1)). With m such operations (moving sides M_1..M_m, sum |M_k| = |S| - 1) they pay
    at least max g (the one whose side holds the j of largest g) plus the g of one part of
    each other side, plus handling x (|S| - 1 - m); the other |S| - 1 - m operations pay
    at least `floor` (the least constraint of any operation in S) each. So each part but
    the one of largest g pays at least min(g_j, handling + floor), the sum below. On a row
    of parts standing on a base (each leaving it only upward) it is exact: taking a group
    off at once costs more handling than the freer splits inside it save. 0 for one part.
    """
    n = assembly.n_parts
    nd = len(assembly.directions)
    g = constraint * (1.0 - _pair_tables(assembly).sep_counts.T / nd)  # g[r, j] for j moving
    out = np.zeros(len(nodes), dtype=np.float64)
    step = max(1, 2_000_000 // max(1, n))
    for lo in range(0, len(nodes), step):
        bits = _node_bits(nodes[lo : lo + step], n)
        several = bits.sum(axis=1) >= 2
        lowest = np.argmax(bits, axis=1)
        others = bits.copy()
        others[np.arange(len(bits)), lowest] = False
        values = np.where(others, g[lowest], 0.0)
        top = values.max(axis=1)
        cap = handling + floor[lo : lo + step]
        capped = np.where(others, np.minimum(values, cap[:, None]), 0.0).sum(axis=1)
        chain = top + capped - np.minimum(top, cap)
        out[lo : lo + step] = np.where(several, chain, 0.0)
    return out


def operations_inside(nodes: np.ndarray) -> np.ndarray:
    """|node| - 1: the operations of every complete disassembly of the node.

    Parameters
    ----------
    nodes : numpy.ndarray
        Part masks (uint64).

    Returns
    -------
    numpy.ndarray
        float64, one count per node (0 for a single part).

    Examples
    --------
    >>> operations_inside(np.asarray([0b11111, 0b101, 0b100], dtype=np.uint64)).tolist()
    [4.0, 1.0, 0.0]
    """
    return np.maximum(popcounts(nodes) - 1, 0).astype(np.float64)


def singles_bound(per_part: np.ndarray, sizes: np.ndarray, floor: np.ndarray) -> np.ndarray:
    """A lower bound on the sum over the operations of a node's complete disassembly of a
    per-operation charge, from per-part charges: ``per_part[r, i]`` (-inf for parts not in
    node r) bounds the charge of the operation that leaves part i single, ``floor[r]`` that
    of any operation, and ``per_part >= floor`` where present.

    Every part is left single by exactly one operation; an operation leaves two parts single
    only when it splits a pair, and a disassembly of s parts with p such pair operations has
    s - 2p operations leaving one part single and p - 1 leaving none. Its charge is thus at
    least sum_i c_i - sum over pairs of min(c_a, c_b) + (p - 1) floor, least when the pairs
    take the largest c two by two and p = floor(s / 2) (each further pair lowers it by some
    c - floor >= 0): the sum of the c's of odd rank (c sorted from the largest) plus
    (floor(s / 2) - 1) floor. 0 for single parts.

    Parameters
    ----------
    per_part : numpy.ndarray
        float64, shape (nodes, parts): the charge bound of the operation leaving each part
        single, -inf for parts not in the node.
    sizes : numpy.ndarray
        The number of parts of each node.
    floor : numpy.ndarray
        float64, the least charge of any operation in each node.

    Returns
    -------
    numpy.ndarray
        float64, one bound per node.

    Examples
    --------
    Three parts charged 3, 2 and 1, any operation at least 1: the pair {3, 2} then the
    single 1 cost at least 3 + 1.

    >>> singles_bound(np.asarray([[3.0, 2.0, 1.0]]), np.asarray([3]), np.asarray([1.0]))
    array([4.])
    """
    ranked = -np.sort(-per_part, axis=1)
    rank = np.arange(per_part.shape[1])
    kept = (rank[None, :] < sizes[:, None]) & (rank[None, :] % 2 == 0)
    odd = np.where(kept, ranked, 0.0).sum(axis=1)
    pairs = sizes // 2
    out = odd + np.maximum(pairs - 1, 0) * floor
    return np.where(sizes >= 2, out, 0.0)


@lru_cache(maxsize=64)
def _level_tables(
    levels: tuple[tuple[tuple[float, int], ...], ...], n: int
) -> tuple[np.ndarray, np.ndarray, int]:
    """For `_per_part_dense`: ``rank[i, j]``, the first level of part i whose mask holds j
    (`none` if no level does), ``value[i, k]``, level k's value (nan past the last), and
    `none`; kept for the last few level lists (a search asks for the same ones per batch)."""
    none = max((len(row) for row in levels), default=0)  # a column of value left nan
    rank = np.full((n, n), none, dtype=np.int64)
    value = np.full((n, n + 1), math.nan)
    for i, row in enumerate(levels):
        if not row:
            continue
        value[i, : len(row)] = [level for level, _ in row]
        held = _bit_rows([mask for _, mask in row], n)[::-1]  # the last level holding j
        found = held.any(axis=0)
        rank[i, found] = len(row) - 1 - held.argmax(axis=0)[found]
    rank.flags.writeable = value.flags.writeable = False  # shared by every later call
    return rank, value, none


def _per_part_dense(
    nodes: np.ndarray, levels: Sequence[Sequence[tuple[float, int]]], n: int
) -> np.ndarray:
    """`_per_part_levels` over a (nodes, parts, parts) array (masks of one word or, for a
    small batch, rows of words)."""
    rank, value, none = _level_tables(tuple(tuple(row) for row in levels), n)
    if nodes.ndim == 1:
        bits = ((nodes[:, None] >> np.arange(n, dtype=np.uint64)) & np.uint64(1)).astype(bool)
    else:
        bits = _node_bits(nodes, n)
    out = np.full((len(nodes), n), -math.inf)
    step = max(1, 2_000_000 // max(1, n * n))
    for lo in range(0, len(nodes), step):
        b = bits[lo : lo + step]
        first = np.where(b[:, None, :], rank[None, :, :], none).min(axis=2)
        out[lo : lo + step] = np.where(b, value[np.arange(n)[None, :], first], -math.inf)
    return out


def _per_part_levels(
    assembly: Assembly, nodes: np.ndarray, levels: Sequence[Sequence[tuple[float, int]]]
) -> np.ndarray:
    """``out[r, i]``: for part i in node r, the first value of ``levels[i]`` (pairs (value,
    mask of parts), in the order to try) whose mask meets the node; nan when none does;
    -inf for parts not in the node."""
    n = assembly.n_parts
    if nodes.ndim == 1 and n <= 32:  # one word: every pair at once, in chunks of nodes
        return _per_part_dense(nodes, levels, n)
    if nodes.ndim == 2 and len(nodes) * n * n <= 16 * BIT_ROW_CELLS:
        # A few hundred multi-word masks: the same on their rows of bits (in chunks).
        return _per_part_dense(nodes, levels, n)
    out = np.full((len(nodes), n), -math.inf)
    for part in range(n):
        rows = np.flatnonzero(_has(nodes, 1 << part))
        if not len(rows):
            continue
        sub = nodes[rows]
        value = np.full(len(rows), math.nan)
        for level, mask in reversed(levels[part]):
            value = np.where(any_bits(sub & mask_constant(mask, sub)), level, value)
        out[rows, part] = value
    return out


#: The largest weight a cost accepts (per operation, fastener, contact, constraint, change of
#: direction or task). Plans have far fewer than 10**9 operations, so every total stays below
#: 2**53 and finite, and two totals that differ by one operation stay distinct.
MAX_WEIGHT = 1e6
# The bound written as a person types it (1000000, as `errors.check_number` writes its
# bounds), not as ``:g`` would (1e+06).
WEIGHT_RANGE = f"a finite number >= 0 and <= {int(MAX_WEIGHT)}"


def check_weight(value: object, parameter: str) -> float:
    """`value` as a float if it is a number from 0 to `MAX_WEIGHT`, else `ParameterError`.

    Parameters
    ----------
    value : object
        The weight given.
    parameter : str
        The setting the error names.

    Returns
    -------
    float
        `value`.

    Raises
    ------
    ParameterError
        Not a finite number from 0 to `MAX_WEIGHT`.

    Examples
    --------
    >>> check_weight(2, "contact")
    2.0
    >>> check_weight(-1, "contact")
    Traceback (most recent call last):
    hyperarc.errors.ParameterError: contact: expected a finite number >= 0 and <= 1000000, got -1
    """
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ParameterTypeError(parameter, f"expected a number, got {excerpt(value)}")
    try:
        number = float(value)
    except OverflowError:  # an integer beyond the float range
        number = math.inf
    if not (math.isfinite(number) and 0.0 <= number <= MAX_WEIGHT):
        raise ParameterError(parameter, f"expected {WEIGHT_RANGE}, got {excerpt(value)}")
    return number


class _Base:
    """Shared plumbing: `arc_weights` through `split_weights`, a zero bound, no directions;
    every numeric field (a weight) is checked by `check_weight` when the cost is made."""

    name = "cost"
    direction_change = 0.0
    exact_bound = False
    # Repair's best-first search may stop early under costs for which a reassembly never
    # costs less than the disassembly before it (see hyperarc.repair.best).
    repair_monotone: ClassVar[bool] = False
    # The bound is a sum of totals every complete disassembly pays, so for pieces P_i inside
    # a node, bound(node) - sum bound(P_i) bounds the cost of joining them (AO* replanning).
    additive_bound: ClassVar[bool] = False

    def __post_init__(self) -> None:
        # Bounded so sums of weights stay finite and exact enough to rank (no inf or nan ties).
        for item in fields(self):  # type: ignore[arg-type]  # every subclass is a dataclass
            if item.type in ("float", float):
                check_weight(getattr(self, item.name), item.name)

    def split_weights(self, assembly: Assembly, batch: SplitBatch) -> np.ndarray:
        raise NotImplementedError

    def arc_weights(self, graph: AndOrGraph) -> np.ndarray:
        return self.split_weights(graph.assembly, graph_batch(graph))

    def lower_bound(self, assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
        return np.zeros(len(nodes), dtype=np.float64)

    def terms(self, assembly: Assembly, batch: SplitBatch) -> dict[str, np.ndarray]:
        return {self.name: np.asarray(self.split_weights(assembly, batch), dtype=np.float64)}

    def settings(self) -> dict[str, Any]:
        return {}

    def check_against(self, graph: SplitLookup) -> None:
        """No split of its own to check (`ChecksSplits`; `TaskWeights` has some)."""


@dataclass(frozen=True)
class Operations(_Base):
    """Every operation costs 1: the cheapest plan has the fewest operations (all complete
    plans of a product of n parts have n - 1, so this ranks repair and replanning).

    Parameters
    ----------
    name : str, optional
        The cost's name in outputs and on the command line.
    direction_change : float, optional
        The weight of each change of direction between consecutive operations (charged by
        the searches).
    exact_bound : bool, optional
        Whether `lower_bound` is the optimum itself.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.plans.best import best_plan
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> best_plan(graph, Operations()).cost  # five parts: four operations
    4.0
    >>> best_plan(graph, Operations(direction_change=1.0)).cost  # +x, -x, then +z twice
    6.0
    """

    name: str = "operations"
    direction_change: float = 0.0
    exact_bound: bool = True
    additive_bound: ClassVar[bool] = True
    repair_monotone: ClassVar[bool] = True

    def split_weights(self, assembly: Assembly, batch: SplitBatch) -> np.ndarray:
        return np.ones(len(batch), dtype=np.float64)

    def lower_bound(self, assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
        return operations_inside(nodes)


@dataclass(frozen=True)
class Attachments(_Base):
    """Fasteners released (read as assembly: fastened): each releasable attachment counts
    once, at the split that undoes it; a permanent joint (weld, glue) counts at every
    operation that makes part of it (`attachments_cut`).

    Every complete plan pays the same total (`attachments_inside`), so all complete plans tie;
    the cost separates repair sequences and replanning, which stop early.

    Parameters
    ----------
    name : str, optional
        The cost's name in outputs and on the command line.
    direction_change : float, optional
        The weight of each change of direction between consecutive operations (charged by
        the searches).
    exact_bound : bool, optional
        Whether `lower_bound` is the optimum itself.

    Examples
    --------
    The satellite's four fasteners are undone once each, whatever the plan:

    >>> import hyperarc
    >>> from hyperarc.plans.best import best_plan
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> best_plan(graph, Attachments()).cost
    4.0
    """

    name: str = "attachments"
    direction_change: float = 0.0
    exact_bound: bool = True
    additive_bound: ClassVar[bool] = True
    repair_monotone: ClassVar[bool] = True

    def split_weights(self, assembly: Assembly, batch: SplitBatch) -> np.ndarray:
        return attachments_cut(assembly, batch)

    def lower_bound(self, assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
        return attachments_inside(assembly, nodes)


@dataclass(frozen=True)
class Complexity(_Base):
    """Operation complexity (seed section II, criterion a), a weighted sum of named terms:

    * ``operation`` (1): each operation;
    * ``attachment`` (1) x fasteners released (made, for permanent joints), threads apart;
    * ``unscrew`` (1) x threads unscrewed (threaded attachments, issue 19);
    * ``contact`` (0.5) x contacts broken;
    * ``constraint`` (1) x (1 - free / |D|), free the number of directions along which the
      split can be done and |D| the product's directions (a motion allowed along one
      direction only is the most constrained);
    * ``handling`` (0.25) x (parts of the moving side - 1): a subassembly carried as a whole
      (it must be grasped and stay together while it moves) rather than one part — the term
      that tells apart plans building the same product from different subassemblies;
    * ``direction_change`` (0.5) per change of direction from the operation before (module
      docstring), charged by the search, not per operation: its own term in `plan_terms`.

    Every weight is a field (``complexity:contact=2,handling=0`` on the CLI); `terms` gives
    each term's weights separately.

    Parameters
    ----------
    operation, attachment, unscrew, contact, constraint, handling : float, optional
        The terms' weights (above).
    name : str, optional
        The cost's name in outputs and on the command line.
    direction_change : float, optional
        The weight of each change of direction between consecutive operations (charged by
        the searches).
    exact_bound : bool, optional
        Whether `lower_bound` is the optimum itself.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.plans.best import best_plan
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> round(best_plan(graph, Complexity()).cost, 4)
    14.3333
    >>> Complexity(contact=2, handling=0).settings()["contact"]
    2
    """

    operation: float = 1.0
    attachment: float = 1.0
    unscrew: float = 1.0
    contact: float = 0.5
    constraint: float = 1.0
    handling: float = 0.25
    direction_change: float = 0.5
    name: str = "complexity"
    exact_bound: bool = False
    additive_bound: ClassVar[bool] = True

    def terms(self, assembly: Assembly, batch: SplitBatch) -> dict[str, np.ndarray]:
        out = {"operation": np.full(len(batch), self.operation, dtype=np.float64)}
        if self.attachment:
            out["attachment"] = self.attachment * attachments_cut(assembly, batch, threaded=False)
        if self.unscrew:
            out["unscrew"] = self.unscrew * attachments_cut(assembly, batch, threaded=True)
        if self.contact:
            out["contact"] = self.contact * contacts_broken(assembly, batch)
        if self.constraint:
            free = popcounts(np.asarray(batch.directions, dtype=np.uint64))
            out["constraint"] = self.constraint * (1.0 - free / len(assembly.directions))
        if self.handling:
            carried = np.maximum(popcounts(batch.moving) - 1, 0)
            out["handling"] = self.handling * carried.astype(np.float64)
        return out

    def split_weights(self, assembly: Assembly, batch: SplitBatch) -> np.ndarray:
        w = np.zeros(len(batch), dtype=np.float64)
        for term in self.terms(assembly, batch).values():
            w += term
        return w

    def lower_bound(self, assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
        # Operations, fasteners and contacts inside a node are paid exactly once by every
        # complete disassembly of it; each of its |node| - 1 operations is done along at most
        # `most_free_directions` directions; handling is at least 0. Direction changes:
        # `direction_changes_needed`, added by the searches (they depend on the operation
        # before).
        return self._bound(assembly, nodes, connected=False)

    def connected_lower_bound(self, assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
        # As `lower_bound`, with the constraint term bounded per part (`ConnectedBound`): the
        # operation leaving part i single separates it from a contact neighbour j inside the
        # node, so it goes along at most max(|sep(i, j)|, |sep(j, i)|) directions for the
        # freest such j (`singles_bound` sums these).
        return self._bound(assembly, nodes, connected=True)

    def _bound(self, assembly: Assembly, nodes: np.ndarray, connected: bool) -> np.ndarray:
        ops = operations_inside(nodes)
        h = self.operation * ops
        if self.attachment:
            h += self.attachment * attachments_inside(assembly, nodes, threaded=False)
        if self.unscrew:
            h += self.unscrew * attachments_inside(assembly, nodes, threaded=True)
        if self.contact:
            h += self.contact * contacts_inside(assembly, nodes)
        if self.constraint:
            nd = len(assembly.directions)
            least = 1.0 - most_free_directions(assembly, nodes) / nd
            if not connected:
                return h + self.constraint * ops * least
            levels = [tuple(reversed(t)) for t in _pair_tables(assembly).partner_free]
            free = _per_part_levels(assembly, nodes, levels)
            present = free != -math.inf
            per_op = np.where(np.isnan(free), least[:, None], 1.0 - free / nd)
            # Every operation breaks a contact of the node: it pays at least the least
            # per-part charge (the freest contact pair inside), at least `least`.
            touching = np.where(present & ~np.isnan(free), per_op, math.inf).min(axis=1)
            least = np.maximum(least, np.where(np.isfinite(touching), touching, least))
            per_part = np.where(present, np.maximum(per_op, least[:, None]), -math.inf)
            singles = self.constraint * singles_bound(per_part, popcounts(nodes), least)
            # Constraint and handling together, from the lowest part (no sum of totals, so
            # only here: `estimates` uses this bound without pieces on hand).
            chain = lowest_part_chain_bound(
                assembly, nodes, self.constraint, self.handling, self.constraint * least
            )
            h += np.maximum(singles, chain)
        return h

    def settings(self) -> dict[str, float]:
        return {
            "operation": self.operation,
            "attachment": self.attachment,
            "unscrew": self.unscrew,
            "contact": self.contact,
            "constraint": self.constraint,
            "handling": self.handling,
        }


def subassembly_freedom(assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
    """Degrees of freedom (bits) of each subassembly, from the model's blocking relation.

    A discrete count in the spirit of Sanderson's parts entropy (seed reference [10]), with
    no tolerances (the positional entropy itself is `PositionalEntropy`): part i inside
    subassembly S
    may stay or slip out along each direction d in which it hits no other part of S, giving
    ``H(S) = sum over i in S of log2(1 + free_i(S))`` — zero when every part is locked by the
    others, larger the more degrees of freedom the subassembly leaves its parts. A single part
    has nothing to move against: H = 0.

    Parameters
    ----------
    assembly : Assembly
        The product.
    nodes : numpy.ndarray
        Part masks (uint64).

    Returns
    -------
    numpy.ndarray
        float64, H(S) in bits per node.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> graph = hyperarc.generate(satellite)
    >>> [graph.node_name(i) for i in (0, 3, 4, 6)]
    ['FPMAB', 'FPM', 'FP', 'F']
    >>> subassembly_freedom(satellite, graph.node_masks[[0, 3, 4, 6]]).tolist()
    [2.0, 2.0, 2.0, 0.0]
    """
    if _sparse_hits(assembly, nodes) is not None:
        total = np.zeros(len(nodes), dtype=np.float64)
        step = _sparse_rows(assembly)
        for lo in range(0, len(nodes), step):
            part = slice(lo, lo + step)
            # Part by part in part order, as the loop below adds.
            for term in _sparse_freedom_columns(assembly, nodes[part]):
                total[part] += term
        return total
    return _entropy_terms(assembly, nodes)[0]


def _entropy_terms(assembly: Assembly, nodes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """`subassembly_freedom` and, per node, its largest single-part term."""
    bits = _dense_bits(assembly, nodes)
    if bits is not None:  # a small batch: the terms on the hit matrices, summed in part order
        # as the loop below adds them (a cumulative sum folds left: the same bits)
        terms = _dense_freedom_terms(assembly, bits)
        return np.cumsum(terms, axis=1)[:, -1], terms.max(axis=1, initial=0.0)
    total = np.zeros(len(nodes), dtype=np.float64)
    largest = np.zeros(len(nodes), dtype=np.float64)
    sizes = popcounts(nodes)
    for part in range(assembly.n_parts):
        rows = np.flatnonzero(_has(nodes, 1 << part) & (sizes >= 2))
        if not len(rows):
            continue
        sub = nodes[rows]
        free = np.zeros(len(rows), dtype=np.float64)
        for hits in assembly.hits:
            free += ~any_bits(sub & mask_constant(hits[part], sub))
        term = np.log2(1.0 + free)
        total[rows] += term
        largest[rows] = np.maximum(largest[rows], term)
    return total, largest


def _part_freedom_terms(assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
    """``terms[r, i]``: part i's term log2(1 + free_i(S)) of `subassembly_freedom` inside
    node S = nodes[r] (0 for parts not in S and for single parts)."""
    bits = _dense_bits(assembly, nodes)
    if bits is not None:  # a small batch: one product with each direction's hit matrix
        return _dense_freedom_terms(assembly, bits)
    if _sparse_hits(assembly, nodes) is not None:
        return np.stack(list(_sparse_freedom_columns(assembly, nodes)), axis=1)
    terms = np.zeros((len(nodes), assembly.n_parts), dtype=np.float64)
    sizes = popcounts(nodes)
    for part in range(assembly.n_parts):
        rows = np.flatnonzero(_has(nodes, 1 << part) & (sizes >= 2))
        if not len(rows):
            continue
        sub = nodes[rows]
        free = np.zeros(len(rows), dtype=np.float64)
        for hits in assembly.hits:
            free += ~any_bits(sub & mask_constant(hits[part], sub))
        terms[rows, part] = np.log2(1.0 + free)
    return terms


def _dense_freedom_terms(assembly: Assembly, bits: np.ndarray) -> np.ndarray:
    """`_part_freedom_terms` of nodes given as float32 rows of part bits (`_dense_bits`):
    per direction d, (bits @ hit_d.T)[r, i] counts the parts of node r that i hits along d,
    so i is free along d where it is 0. The counts are whole numbers: the same terms."""
    free = np.zeros(bits.shape, dtype=np.int64)
    for columns in _hit_columns(assembly):  # 2-d products: stacked ones can be far slower
        free += (bits @ columns) == 0
    inside = (bits != 0) & (bits.sum(axis=1) >= 2)[:, None]
    return np.where(inside, np.log2(1.0 + free), 0.0)


#: Past one word, the freedom terms are counted from the hit lists (`_sparse_freedom_columns`)
#: when the product's parts hit at most this many others per direction on average: a pass
#: over one bool per node and hit, against several passes over every word per part and
#: direction.
SPARSE_HITS = 8


_HitLists = tuple[tuple[tuple[int, ...], ...], ...]
_SPARSE_HITS: dict[int, tuple[weakref.ref[Assembly], _HitLists | None]] = {}


def _sparse_hits(assembly: Assembly, nodes: np.ndarray) -> _HitLists | None:
    """``lists[d][i]``: the parts i hits along direction d (`Assembly.hits`), when masks of
    `nodes`' shape take more than one word and the lists are short (`SPARSE_HITS`); else
    None. Once per assembly."""
    if nodes.ndim == 1 or nodes.shape[1] == 1:
        return None
    kept = _SPARSE_HITS.get(id(assembly))
    if kept is not None and kept[0]() is assembly:
        return kept[1]
    n = assembly.n_parts
    edges = sum(int(h).bit_count() for hits in assembly.hits for h in hits)
    lists: _HitLists | None = None
    if edges <= SPARSE_HITS * n * max(1, len(assembly.hits)):
        lists = tuple(tuple(_bit_list(int(h)) for h in hits) for hits in assembly.hits)
    _SPARSE_HITS[id(assembly)] = (weakref.ref(assembly), lists)
    return lists


def _bit_list(mask: int) -> tuple[int, ...]:
    """The set bits of `mask`, lowest first."""
    out = []
    while mask:
        low = mask & -mask
        out.append(low.bit_length() - 1)
        mask ^= low
    return tuple(out)


def _sparse_rows(assembly: Assembly) -> int:
    """Nodes per pass of `_sparse_freedom_columns` (its tables are parts x nodes)."""
    return max(1, 4_000_000 // max(1, assembly.n_parts))


def _sparse_freedom_columns(assembly: Assembly, nodes: np.ndarray) -> Iterator[np.ndarray]:
    """Part by part (in part order), its term log2(1 + free_i(S)) of `subassembly_freedom`
    in each node S of `nodes` (0 where i is not in S or S is a single part), from the short
    hit lists (`_sparse_hits`): i is free along d where none of the parts it hits is in S.
    The same whole counts as the word-by-word loop, so the same terms."""
    lists = _sparse_hits(assembly, nodes)
    assert lists is not None
    n = assembly.n_parts
    inside = np.ascontiguousarray(_node_bits(nodes, n).T)  # parts x nodes: rows contiguous
    several = inside.sum(axis=0) >= 2
    free = np.zeros(inside.shape, dtype=np.uint8)
    for per_part in lists:
        for i, hit in enumerate(per_part):
            if not hit:
                free[i] += 1
                continue
            blocked = inside[hit[0]].copy()
            for j in hit[1:]:
                blocked |= inside[j]
            free[i] += ~blocked
    logs = np.log2(1.0 + np.arange(len(lists) + 1, dtype=np.float64))
    for i in range(n):
        yield np.where(inside[i] & several, logs[free[i]], 0.0)


_HIT_COLUMNS: dict[int, tuple[weakref.ref[Assembly], np.ndarray]] = {}


def _hit_columns(assembly: Assembly) -> np.ndarray:
    """``[d, j, i]``: part i hits part j along direction d (`Assembly.hits` transposed, as
    float32 for `_dense_freedom_terms`), once per assembly."""
    kept = _HIT_COLUMNS.get(id(assembly))
    if kept is not None and kept[0]() is assembly:
        return kept[1]
    n = assembly.n_parts
    columns = np.stack([_bit_rows(hits, n).T for hits in assembly.hits]).astype(np.float32)
    _HIT_COLUMNS[id(assembly)] = (weakref.ref(assembly), columns)
    return columns


#: Up to this many rows, `huffman_excess` merges each row on a heap in Python (the array
#: passes cost a few microseconds each, n - 1 steps of a dozen).
HEAP_ROWS = 4


def huffman_excess(weights: np.ndarray, present: np.ndarray) -> np.ndarray:
    """Per row: the least sum of w_i x (depth_i - 1) over the full binary trees whose leaves
    are the row's present entries (w >= 0), i.e. Huffman's optimal weighted depth (D. A.
    Huffman, "A method for the construction of minimum-redundancy codes", Proc. IRE 1952)
    minus the sum of the weights. 0 for rows of fewer than two entries.

    Every row at once by the two-queue method: leaves sorted once, merged sums come out in
    increasing order, so each step takes the two least heads of the two queues; the rows are
    taken by decreasing number of merges, so those still merging at a step are a prefix.

    >>> huffman_excess(np.asarray([[1.0, 1.0, 2.0, 4.0]]), np.ones((1, 4), dtype=bool))
    array([6.])
    """
    k, n = weights.shape
    if k <= HEAP_ROWS:  # a few rows (a search's product): a heap each, no array passes
        out = np.zeros(k)
        for r, row in enumerate(np.where(present, weights, math.nan).tolist()):
            heap = [w for w in row if w == w]  # the present entries (NaN marks the others)
            heapq.heapify(heap)
            paid = 0.0
            while len(heap) > 1:
                pair = heapq.heappop(heap) + heapq.heappop(heap)
                paid += pair
                heapq.heappush(heap, pair)
            out[r] = paid
        return np.maximum(out - np.where(present, weights, 0.0).sum(axis=1), 0.0)
    width = n + 2  # each queue ends in inf: a head past its entries reads inf
    merges = np.maximum(present.sum(axis=1) - 1, 0)
    order = np.argsort(-merges, kind="stable")
    leaves = np.full((k, width), math.inf)
    leaves[:, :n] = np.sort(np.where(present, weights, math.inf)[order], axis=1)
    leaves = leaves.ravel()
    merged = np.full(k * width, math.inf)
    starts = np.arange(k) * width
    head_leaf = starts.copy()
    head_merged = starts.copy()
    # Rows still merging at each step: merges sorted decreasingly, a prefix of shrinking length.
    steps = np.arange(int(merges.max(initial=0)))
    live = np.count_nonzero(merges[order][None, :] > steps[:, None], axis=1)
    for step, count in enumerate(live.tolist()):
        pair = np.zeros(count)
        for _ in range(2):  # the least head of the two queues, twice
            hl, hm = head_leaf[:count], head_merged[:count]
            leaf, inner = leaves[hl], merged[hm]
            from_leaf = leaf <= inner
            pair += np.where(from_leaf, leaf, inner)
            hl += from_leaf
            hm += ~from_leaf
        merged[starts[:count] + step] = pair
    # The Huffman cost is the sum of the merged values (each is paid once per level below it).
    grid = merged.reshape(k, width)[:, :n]
    total = np.where(np.arange(n)[None, :] < merges[order][:, None], grid, 0.0).sum(axis=1)
    out = np.empty(k)
    out[order] = total
    return np.maximum(out - np.where(present, weights, 0.0).sum(axis=1), 0.0)


def least_depths(leaves: int) -> np.ndarray:
    """``least_depths(m)[r]`` for r = 0..m: the least sum of leaf depths over the full
    binary trees with r leaves, r k - (2^k - r) with k = ceil(log2 r) (a balanced tree;
    Huffman's cost of r equal weights), 0 for r <= 1.

    >>> least_depths(5).tolist()
    [0, 0, 2, 5, 8, 12]
    """
    r = np.arange(leaves + 1)
    k = np.ceil(np.log2(np.maximum(r, 1))).astype(np.int64)
    return np.where(r >= 2, r * k - ((1 << k) - r), 0)


def freedom_chain_bound(
    assembly: Assembly, nodes: np.ndarray, terms: np.ndarray, floor: np.ndarray
) -> np.ndarray:
    """Per node S, a lower bound on what `Freedom` charges every complete disassembly of S
    (the sum of H(T), `subassembly_freedom`, over the nodes T of the plan's tree but its
    root), from the path of S's lowest part j; `floor` where that bound cannot beat it.
    `terms` are the nodes' `_part_freedom_terms`.

    The argument. In a plan's tree the nodes holding j are a path S = B_0, B_1, ..., B_D =
    {j}: the split of B_(k-1) gives B_k and a side R_k without j, and R_1..R_D partition
    S - {j}. The plan pays H(B_k) for k = 1..D-1 and, per group R, H(T) for each node T of
    two parts or more in R's subtree (R among them). A part's term only grows as other
    parts leave (`Freedom`), so with phi_i(X) part i's term in H(X):

    * H(B_k) >= a_j + A |B_k - {j}|, a_i = phi_i(S) and A the least a_i over i != j;
    * H(T) >= B |T| for T inside S - {j}, B the least phi_i(S - {j}) over i != j; over R's
      subtree the sizes |T| add up to the depths of R's leaves, at least
      ``least_depths(|R|)``.

    The plan pays at least F(|S| - 1), the least of these sums over every sequence of group
    sizes: F(0) = 0, F(t) = min over r = 1..t of B least_depths(r) + [t > r] (a_j + A (t -
    r)) + F(t - r). On a row of parts standing on a base (j the base; a part's term is 1 on
    the base, log2 3 beside a neighbour off it) that is the optimum at the product: the
    groups peel off the row's ends. 0 for fewer than three parts. Computed only where its
    two simplest sequences (one group: B least_depths(t); single parts: a_j (t - 1) + A t
    (t - 1) / 2, each at least F(t)) both beat `floor`.

    >>> from hyperarc.synthetic import row_on_base
    >>> a = row_on_base(8)
    >>> nodes = np.asarray([a.product], dtype=np.uint64)
    >>> float(freedom_chain_bound(a, nodes, _part_freedom_terms(a, nodes), np.zeros(1)).round(3)[0])
    21.095
    """
    n = assembly.n_parts
    out = np.array(floor, dtype=np.float64)
    inside = _node_bits(nodes, n)
    sizes = inside.sum(axis=1)
    rows = np.flatnonzero(sizes >= 3)
    if not len(rows):
        return out
    anchor = np.argmax(inside[rows], axis=1)  # the lowest part
    others = inside[rows]
    others[np.arange(len(rows)), anchor] = False
    a = terms[rows]
    a_j = a[np.arange(len(rows)), anchor]
    least_a = np.where(others, a, math.inf).min(axis=1)
    t = sizes[rows] - 1
    depths = least_depths(int(t.max())).astype(np.float64)
    singles = a_j * (t - 1) + least_a * t * (t - 1) / 2
    keep = np.flatnonzero(singles > floor[rows])
    if not len(keep):
        return out
    rows, others, a_j, least_a, t = (x[keep] for x in (rows, others, a_j, least_a, t))
    rest = nodes[rows] ^ lowest_bit(nodes[rows])
    least_b = np.where(others, _part_freedom_terms(assembly, rest), math.inf).min(axis=1)
    keep = np.flatnonzero(least_b * depths[t] > floor[rows])
    if not len(keep):
        return out
    rows, a_j, least_a, least_b, t = (x[keep] for x in (rows, a_j, least_a, least_b, t))
    # F depends on S only through (a_j, A, B) and |S| - 1: worked out once per distinct
    # triple, up to the largest t among its nodes. On a regular product (a row on a base)
    # a search's many thousand nodes share a handful of triples.
    triples, which = np.unique(
        np.stack([a_j, least_a, least_b], axis=1), axis=0, return_inverse=True
    )
    which = which.reshape(-1)
    tops = np.zeros(len(triples), dtype=np.int64)
    np.maximum.at(tops, which, t)
    chain = _chain_table(triples, tops, depths)
    # A hair below, as the tree term: the plan's sums of the same terms may round lower.
    value = chain[which, t] * (1.0 - 1e-12)
    out[rows] = np.maximum(out[rows], value)
    return out


def _chain_table(triples: np.ndarray, tops: np.ndarray, depths: np.ndarray) -> np.ndarray:
    """``F[u, t]`` of `freedom_chain_bound` for the rows (a_j, A, B) of `triples`, t = 0 up
    to ``tops[u]`` (0 past it); `depths` is `least_depths` up to the largest top. The rows
    are taken by decreasing top, so those still growing at a step are a prefix."""
    order = np.argsort(-tops, kind="stable")
    a_j, least_a, least_b = (triples[order, k] for k in range(3))
    top = int(tops.max(initial=0))
    live = np.count_nonzero(tops[order][None, :] >= np.arange(top + 1)[:, None], axis=1)
    chain = np.zeros((len(triples), top + 1))
    for step in range(1, top + 1):
        k = int(live[step])
        left = np.arange(step - 1, -1, -1)  # t - r for r = 1..t
        path = np.where(left > 0, a_j[:k, None] + least_a[:k, None] * left, 0.0)
        group = least_b[:k, None] * depths[1 : step + 1]
        chain[:k, step] = (group + path + chain[:k, left]).min(axis=1)
    out = np.empty_like(chain)
    out[order] = chain
    return out


def _least_freedom(assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
    """Per node S, a lower bound on H(T) (`subassembly_freedom`) over every T of two parts or
    more inside S, from the blocking relation along single directions d:

    * if "i hits j along d" has no cycle among the product's parts, every such T has a part
      hitting nothing of T along d (a sink): a free direction, H(T) >= log2(2) = 1;
    * if moreover -d is its reverse (j hits i along -d exactly when i hits j along d) and
      every pair of S is blocked along d one way or the other, T's sink along d and its sink
      along -d (its source along d) are two different parts: H(T) >= 2.
    """
    tables = _freedom_tables(assembly)
    several = popcounts(nodes) >= 2
    out = np.where(several & tables.some_sink, 1.0, 0.0)
    bits = _dense_bits(assembly, nodes)
    for k, relation in enumerate(tables.apart):
        if bits is not None:
            comparable = ~_pairs_meet(bits, relation)
        else:
            comparable = ~any_bits(tables.apart_unions[k](nodes) & nodes)
        out = np.where(comparable & several, 2.0, out)
    return out


@dataclass(frozen=True)
class _FreedomTables:
    """For `_least_freedom`: whether some direction's blocking has no cycle, and per such
    direction whose opposite is its reverse the pairs it leaves unblocked both ways."""

    some_sink: bool
    apart: tuple[np.ndarray, ...]
    #: Whether "i hits j along d" holds exactly when "j hits i along -d", for every d (as
    #: the readers and the CAD import write blocking): a side moving off a part leaves that
    #: part free along the opposite direction (`Freedom`'s last-node term).
    symmetric: bool = False

    @cached_property
    def apart_unions(self) -> tuple[UnionTable, ...]:
        """`apart` as look-up tables, built on first use (small batches of nodes are tested
        on the matrices instead)."""
        return tuple(UnionTable(_row_words(pairs), len(pairs)) for pairs in self.apart)


_FREEDOM_TABLES: dict[int, tuple[weakref.ref[Assembly], _FreedomTables]] = {}


def _freedom_tables(assembly: Assembly) -> _FreedomTables:
    """`_FreedomTables` of `assembly`, once per assembly."""
    kept = _FREEDOM_TABLES.get(id(assembly))
    if kept is not None and kept[0]() is assembly:
        return kept[1]
    n = assembly.n_parts
    other = ~np.eye(n, dtype=bool)
    hit = [_bit_rows(row, n) & other for row in assembly.hits]
    opposite = assembly.directions.opposite
    some_sink = False
    apart: list[np.ndarray] = []
    for d, h in enumerate(hit):
        if not _acyclic(h):
            continue
        some_sink = True
        if np.array_equal(hit[opposite[d]], h.T):
            apart.append(~(h | h.T) & other)
    symmetric = all(np.array_equal(hit[opposite[d]], h.T) for d, h in enumerate(hit))
    tables = _FreedomTables(some_sink, tuple(apart), symmetric)
    _FREEDOM_TABLES[id(assembly)] = (weakref.ref(assembly), tables)
    return tables


def _acyclic(edges: np.ndarray) -> bool:
    """Whether the digraph of the square bool matrix `edges` has no cycle (Kahn). A loop in
    Python: numpy's products of 100 x 100 matrices can cost milliseconds each on a loaded
    machine (its threads), while this is a few microseconds per part."""
    indegree = edges.sum(axis=0)
    ready = [int(v) for v in np.flatnonzero(indegree == 0)]
    seen = 0
    while ready:
        v = ready.pop()
        seen += 1
        for w in np.flatnonzero(edges[v]).tolist():
            indegree[w] -= 1
            if indegree[w] == 0:
                ready.append(w)
    return seen == len(edges)


@dataclass(frozen=True)
class Freedom(_Base):
    """Subassembly degrees of freedom (seed section II, criterion b), counted.

    An operation costs the free directions (`subassembly_freedom`) of the two subassemblies it
    handles: mating loosely held subassemblies is harder than mating ones whose parts lock
    each other. Bound: a part has at least the freedom inside a side that it has inside the
    whole node (fewer parts to hit), so the first split of a node S of three or more parts
    costs at least H(S) minus the largest single-part term (one side may be a single part);
    0 for two parts. Summed over the plan's tree the same argument gives each part's term
    in H(S) once per subassembly of two parts or more that holds it below S: at least the
    Huffman cost of those terms minus their sum (`huffman_excess`). A part locked in S
    (free along no direction) is free in the subassembly whose split leaves it single,
    which so is not S: 1 more per locked part (blocking symmetric, as readers write it).

    Parameters
    ----------
    name : str, optional
        The cost's name in outputs and on the command line.
    direction_change : float, optional
        The weight of each change of direction between consecutive operations (charged by
        the searches).
    exact_bound : bool, optional
        Whether `lower_bound` is the optimum itself.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.plans.best import best_plan
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> best_plan(graph, Freedom()).cost
    5.0
    """

    name: str = "freedom"
    direction_change: float = 0.0
    exact_bound: bool = False
    additive_bound: ClassVar[bool] = False  # the bound is not a sum of totals

    def split_weights(self, assembly: Assembly, batch: SplitBatch) -> np.ndarray:
        return subassembly_freedom(assembly, batch.base) + subassembly_freedom(
            assembly, batch.moving
        )

    def arc_weights(self, graph: AndOrGraph) -> np.ndarray:
        per_node = subassembly_freedom(graph.assembly, graph.node_masks)
        return per_node[graph.arc_base] + per_node[graph.arc_moving]

    def side_weights(self, assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
        return subassembly_freedom(assembly, nodes)

    def lower_bound(self, assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
        out = np.zeros(len(nodes), dtype=np.float64)
        step = max(1, 2_000_000 // max(1, assembly.n_parts))  # terms: rows x parts floats
        for lo in range(0, len(nodes), step):
            out[lo : lo + step] = self._bound(assembly, nodes[lo : lo + step])
        return out

    def _bound(self, assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
        terms = _part_freedom_terms(assembly, nodes)
        total = np.zeros(len(nodes), dtype=np.float64)
        for i in range(assembly.n_parts):  # in part order, as `subassembly_freedom` adds
            total += terms[:, i]
        largest = terms.max(axis=1, initial=0.0)
        sizes = popcounts(nodes)
        # A hair below (as the terms below): the first split's sides may add the same terms
        # to a sum one bit lower.
        first = np.where(sizes >= 3, np.maximum(total - largest, 0.0), 0.0) * (1.0 - 1e-12)
        # Every complete disassembly of S pays H(T) for each node T of its tree but the root,
        # of which |S| - 2 have two parts or more, each at least `_least_freedom` of S.
        inner = np.maximum(sizes - 2, 0) * _least_freedom(assembly, nodes)
        bound = np.maximum(first, inner)
        # Part i's term in H(T) is at least its term phi_i in H(S) (T inside S), and i lies
        # in depth_i - 1 nodes of two parts or more besides the root, depth_i its leaf's
        # depth in the plan's tree: the plan pays at least sum phi_i (depth_i - 1), at least
        # Huffman's least weighted depth of the phi minus their sum (`huffman_excess`). It
        # is at most sum phi x (ceil(log2 |S|) - 1) (a balanced tree): only nodes where that
        # beats the bound above are worked out.
        #
        # Besides, in part i's last node, the one whose split leaves it single, i is free
        # along the split's direction or, when the rest moves, its opposite (blocking
        # symmetric): phi_i >= log2(2) = 1 there. A part locked in S (phi_i(S) = 0) is so
        # never left single by S's own split: its last node is no root, where the plan
        # pays at least 1 more for it than the Huffman sum counts.
        locked = self._locked_parts(assembly, nodes, terms, sizes)
        room = total * np.maximum(np.ceil(np.log2(np.maximum(sizes, 1))) - 1.0, 0.0)
        bound = np.maximum(bound, locked)
        better = np.flatnonzero((sizes >= 3) & (room + locked > bound))
        if len(better):
            inside = _node_bits(nodes[better], assembly.n_parts)
            # A hair below: the plan's sums of the same terms in another order may round
            # lower in the last bit.
            tree = huffman_excess(terms[better], inside) * (1.0 - 1e-12)
            bound[better] = np.maximum(bound[better], tree + locked[better])
        # The path of the lowest part: the terms rise off it (`freedom_chain_bound`).
        return freedom_chain_bound(assembly, nodes, terms, bound)

    @staticmethod
    def _locked_parts(
        assembly: Assembly, nodes: np.ndarray, terms: np.ndarray, sizes: np.ndarray
    ) -> np.ndarray:
        """Per node S of three parts or more, the parts of S locked in it (term 0),
        `lower_bound`'s last-node term; 0 elsewhere, and everywhere when the blocking is
        not symmetric."""
        if not _freedom_tables(assembly).symmetric:
            return np.zeros(len(nodes), dtype=np.float64)
        inside = _node_bits(nodes, assembly.n_parts)
        count = np.count_nonzero(inside & (terms <= 0.0), axis=1)
        return np.where(sizes >= 3, count, 0).astype(np.float64)


def _mating_constraints(
    assembly: Assembly, clearance: float
) -> list[tuple[int, int, tuple[int, ...], float]]:
    """Per contact: its two parts, the axes it constrains and its clearance.

    An axis is a pair of opposite directions (the smaller index names it). A contact blocks
    the directions missing from its `free` list; one without a list (or a pair of an
    ``all_in_contact`` product) those along which either part hits the other in the model's
    blocking relation. It constrains an axis when it blocks both of its directions: that is a
    fit, entered within its clearance (a peg in a hole: the two lateral axes). An axis blocked
    one way only is a stop, reached by moving until contact, and asks for no precision.
    `clearance` stands in for a contact that gives none.
    """
    key = (id(assembly), clearance)
    kept = _MATINGS.get(key)
    if kept is not None and kept[0]() is assembly:
        return kept[1]
    opposite = assembly.directions.opposite
    nd, n = len(assembly.directions), assembly.n_parts
    axes = sorted({min(d, opposite[d]) for d in range(nd)})

    def axes_of(blocked: set[int]) -> tuple[int, ...]:
        return tuple(sorted({min(d, opposite[d]) for d in blocked if opposite[d] in blocked}))

    # fits[i, j]: bit k set when the pair is blocked both ways along axes[k] (either part
    # hitting the other along a direction, and along its opposite), every pair at once.
    hit = np.stack([_bit_rows(row, n) for row in assembly.hits])
    either = hit | hit.transpose(0, 2, 1)
    fits = np.zeros((n, n), dtype=np.int64)
    for k, axis in enumerate(axes):
        fits |= (either[axis] & either[opposite[axis]]).astype(np.int64) << k
    by_code = {
        code: tuple(axis for k, axis in enumerate(axes) if code >> k & 1)
        for code in np.unique(fits).tolist()
    }
    out: list[tuple[int, int, tuple[int, ...], float]] = []
    listed: set[frozenset[int]] = set()
    for c in assembly.contacts:
        listed.add(frozenset((c.first, c.second)))
        if c.free is not None:
            constrained = axes_of({d for d in range(nd) if d not in c.free})
        else:
            constrained = by_code[int(fits[c.first, c.second])]
        gap = clearance if c.clearance is None else c.clearance
        out.append((c.first, c.second, constrained, gap))
    if assembly.all_in_contact:
        for i in range(n):
            for j in range(i + 1, n):
                if frozenset((i, j)) not in listed:
                    out.append((i, j, by_code[int(fits[i, j])], clearance))
    _MATINGS[key] = (weakref.ref(assembly), out)
    return out


_MATINGS: dict[
    tuple[int, float], tuple[weakref.ref[Assembly], list[tuple[int, int, tuple[int, ...], float]]]
] = {}


def mating_bits(accuracy: float, clearance: float) -> float:
    """Sanderson's H = log2(range / resolution) for one constrained axis of a mating: the
    device places within `accuracy`, the fit takes `clearance`, so max(0, log2(accuracy /
    clearance)) bits of uncertainty are left for compliance or search to remove (A. C.
    Sanderson, "Parts entropy methods for robotic assembly system design", IEEE ICRA 1984).

    Parameters
    ----------
    accuracy : float
        The device's positioning accuracy.
    clearance : float
        The fit's clearance (same unit).

    Returns
    -------
    float
        Bits, at least 0.

    Examples
    --------
    >>> mating_bits(0.1, 0.025)
    2.0
    >>> mating_bits(0.01, 0.1)
    0.0
    """
    ratio = accuracy / clearance
    # A tiny clearance overflows the ratio to inf: then the difference of the logs.
    bits = math.log2(ratio) if math.isfinite(ratio) else math.log2(accuracy) - math.log2(clearance)
    return max(0.0, bits)


def _check_positive(value: float, parameter: str) -> None:
    if not value > 0:
        raise ParameterError(parameter, f"expected a finite number > 0, got {excerpt(value)}")


_AXIS_TABLES: dict[
    tuple[int, float, float], tuple[weakref.ref[Assembly], list[list[tuple[float, UnionTable]]]]
] = {}
_PAIR_LEVELS: dict[
    tuple[int, float, float], tuple[weakref.ref[Assembly], list[tuple[tuple[float, int], ...]]]
] = {}


@dataclass(frozen=True)
class PositionalEntropy(_Base):
    """Positional (parts) entropy of the matings, after Sanderson (seed reference [10]: A. C.
    Sanderson, "Parts entropy methods for robotic assembly system design", IEEE ICRA 1984).

    Sanderson measures a part's uncertainty as the entropy of its position / orientation
    distribution; for a uniform spread of width `range` resolved to `resolution`, H = log2(range
    / resolution) per degree of freedom. An operation mating side Y onto base X must bring Y
    into every fit it makes with X: on each axis those contacts constrain (`_mating_constraints`)
    the device places Y within `accuracy` while the tightest fit on that axis takes only its
    `clearance`, so the operation pays ``sum over constrained axes of max(0, log2(accuracy /
    min clearance))`` bits (`mating_bits`). Contacts that give no clearance take `clearance`.
    One axis is paid once per operation however many contacts it closes: mating a
    subassembly whose fits share an axis is cheaper than mating its parts one by one.
    Units: those of the file (accuracy and clearance in the same unit).

    Bound: per axis, the most bits any contact inside the node asks on it, summed (each
    contact is broken by some operation, which pays at least its bits on its axes).

    Parameters
    ----------
    accuracy : float, optional
        The device's positioning accuracy (file units, > 0).
    clearance : float, optional
        The fit of a contact that declares none (file units, > 0).
    name : str, optional
        The cost's name in outputs and on the command line.
    direction_change : float, optional
        The weight of each change of direction between consecutive operations (charged by
        the searches).
    exact_bound : bool, optional
        Whether `lower_bound` is the optimum itself.

    Examples
    --------
    The satellite's best plan closes eight constrained axes, each paying
    ``log2(0.1 / 0.01)`` bits:

    >>> import math
    >>> import hyperarc
    >>> from hyperarc.plans.best import best_plan
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> cost = best_plan(graph, PositionalEntropy(accuracy=0.1, clearance=0.01)).cost
    >>> round(cost / math.log2(10), 6)
    8.0
    """

    accuracy: float = 0.1
    clearance: float = 0.01
    name: str = "entropy"
    direction_change: float = 0.0
    exact_bound: bool = False
    additive_bound: ClassVar[bool] = False  # the bound is not a sum of totals

    def __post_init__(self) -> None:
        super().__post_init__()
        _check_positive(self.accuracy, "accuracy")
        _check_positive(self.clearance, "clearance")

    def _axis_bits(self, assembly: Assembly, first: np.ndarray, second: np.ndarray) -> np.ndarray:
        """Per row, the sum over axes of the most bits asked on the axis by a contact between
        a part of ``first[row]`` and a part of ``second[row]`` (`_axis_tables`)."""
        w = np.zeros(len(first), dtype=np.float64)
        for levels in self._axis_tables(assembly):
            asked = np.zeros(len(first), dtype=np.float64)
            open_ = np.ones(len(first), dtype=bool)  # rows whose axis has no level yet
            for bits, union in levels:  # from the most bits down: the first hit is the most
                hit = open_ & any_bits(union(first) & second)
                asked[hit] = bits
                open_ &= ~hit
                if not open_.any():
                    break
            w += asked
        return w

    def _axis_tables(self, assembly: Assembly) -> list[list[tuple[float, UnionTable]]]:
        """Per constrained axis, per level of bits (most first): the look-up table of each
        part's partners in a contact asking those bits on the axis (the relation is
        symmetric, so ``union(X) & Y`` meets iff some such contact joins X and Y). Computed
        once per assembly and settings."""
        key = (id(assembly), self.accuracy, self.clearance)
        kept = _AXIS_TABLES.get(key)
        if kept is not None and kept[0]() is assembly:
            return kept[1]
        n = assembly.n_parts
        per_axis: dict[int, dict[float, list[int]]] = {}
        for first, second, axes, gap in _mating_constraints(assembly, self.clearance):
            bits = mating_bits(self.accuracy, gap)
            if bits == 0.0:
                continue
            for axis in axes:
                partners = per_axis.setdefault(axis, {}).setdefault(bits, [0] * n)
                partners[first] |= 1 << second
                partners[second] |= 1 << first
        tables = [
            [(bits, UnionTable(by_bits[bits], n)) for bits in sorted(by_bits, reverse=True)]
            for _, by_bits in sorted(per_axis.items())
        ]
        _AXIS_TABLES[key] = (weakref.ref(assembly), tables)
        return tables

    def split_weights(self, assembly: Assembly, batch: SplitBatch) -> np.ndarray:
        # Per axis, the most bits any contact crossing the split asks on it (its tightest fit).
        return self._axis_bits(assembly, batch.moving, batch.base)

    def lower_bound(self, assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
        # Every contact inside the node is broken by one operation, which pays on each axis at
        # least that contact's bits; summed over operations, an axis thus costs at least the
        # most bits of any contact inside the node that fits it.
        return self._axis_bits(assembly, nodes, nodes)

    def connected_lower_bound(self, assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
        # Also (`ConnectedBound`): the operation leaving part i single breaks its contact with
        # some neighbour j inside the node and pays at least that pair's bits summed over the
        # axes it constrains, s_ij >= m_i = the least s_ij over i's neighbours inside; every
        # operation breaks some contact inside, so pays at least the least m_i
        # (`singles_bound`). The larger of the two bounds.
        levels = self._pair_levels(assembly)
        least_pair = _per_part_levels(assembly, nodes, levels)
        present = least_pair != -math.inf
        per_part = np.where(np.isnan(least_pair), 0.0, least_pair)
        floor = np.where(present, per_part, math.inf).min(axis=1, initial=math.inf)
        floor = np.where(np.isfinite(floor), floor, 0.0)
        singles = singles_bound(np.where(present, per_part, -math.inf), popcounts(nodes), floor)
        return np.maximum(self.lower_bound(assembly, nodes), singles)

    def _pair_levels(self, assembly: Assembly) -> list[tuple[tuple[float, int], ...]]:
        """Per part i: (s, contact neighbours j with s_ij = s), s from the smallest up, where
        s_ij sums over axes the most bits any contact between i and j asks on the axis
        (computed once per assembly and settings)."""
        key = (id(assembly), self.accuracy, self.clearance)
        kept = _PAIR_LEVELS.get(key)
        if kept is not None and kept[0]() is assembly:
            return kept[1]
        levels = self._compute_pair_levels(assembly)
        _PAIR_LEVELS[key] = (weakref.ref(assembly), levels)
        return levels

    def _compute_pair_levels(self, assembly: Assembly) -> list[tuple[tuple[float, int], ...]]:
        n = assembly.n_parts
        per_pair: dict[tuple[int, int], dict[int, float]] = {}
        bits_of: dict[float, float] = {}  # a product's contacts share a few clearances
        for first, second, axes, gap in _mating_constraints(assembly, self.clearance):
            if not axes:  # adds nothing to the pair's sum
                continue
            bits = bits_of.get(gap)
            if bits is None:
                bits = bits_of[gap] = mating_bits(self.accuracy, gap)
            kept = per_pair.setdefault((min(first, second), max(first, second)), {})
            for axis in axes:
                before = kept.get(axis)
                kept[axis] = bits if before is None or bits > before else before
        # Each pair's sum once (over its axes in the order they came, as before), read from
        # both of its parts' rows.
        totals: list[dict[int, float]] = [{} for _ in range(n)]
        for (i, j), kept in per_pair.items():
            totals[i][j] = totals[j][i] = sum(kept.values())
        out = []
        for i in range(n):
            by_bits: dict[float, int] = {}
            row = totals[i]
            word = assembly.contact_neighbours[i]
            while word:
                low = word & -word
                word ^= low
                total = row.get(low.bit_length() - 1, 0)
                by_bits[total] = by_bits.get(total, 0) | low
            out.append(tuple((b, by_bits[b]) for b in sorted(by_bits)))
        return out

    def settings(self) -> dict[str, float]:
        return {"accuracy": self.accuracy, "clearance": self.clearance}

    def with_accuracy(self, accuracy: float) -> PositionalEntropy:
        """The same cost for a device of accuracy `accuracy` (`DeviceAccuracy`)."""
        return replace(self, accuracy=accuracy)


@dataclass(frozen=True)
class TaskWeights(_Base):
    """Weights from a user's file: task ``X|Y`` -> number, every other task 1.

    `tasks` maps ``(parent, one side)`` masks (either side) to the weight; `source` names the
    file for error messages.

    Parameters
    ----------
    tasks : mapping of (int, int) to float, optional
        ``(parent mask, side mask)`` -> weight.
    source : str, optional
        The weights file, for error messages.
    names : mapping of (int, int) to str, optional
        Each task as the file wrote it.
    name : str, optional
        The cost's name in outputs and on the command line.
    direction_change : float, optional
        The weight of each change of direction between consecutive operations (charged by
        the searches).
    exact_bound : bool, optional
        Whether `lower_bound` is the optimum itself.

    Examples
    --------
    Unplugging A first (task FPMAB|A, masks 31 and 8) made expensive, the best plan unplugs
    B first:

    >>> import hyperarc
    >>> from hyperarc.plans.best import best_plan
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> from hyperarc.plans.best import format_plan
    >>> plan = best_plan(graph, TaskWeights({(0b11111, 0b01000): 10.0}))
    >>> plan.cost, format_plan(graph.assembly, plan.root)[:20]
    (4.0, '(FPMAB FPMA|B (FPMA ')
    """

    tasks: Mapping[tuple[int, int], float] = field(default_factory=dict)
    source: str = ""
    names: Mapping[tuple[int, int], str] = field(default_factory=dict)
    name: str = "weights"
    direction_change: float = 0.0
    exact_bound: bool = False
    additive_bound: ClassVar[bool] = True

    def split_weights(self, assembly: Assembly, batch: SplitBatch) -> np.ndarray:
        w = np.ones(len(batch), dtype=np.float64)
        by_parent: dict[int, list[tuple[int, float]]] = {}
        for (parent, side), weight in self.tasks.items():
            by_parent.setdefault(parent, []).append((side, weight))
        for parent, sides in by_parent.items():
            rows = np.flatnonzero(same_masks(batch.parent, mask_constant(parent, batch.parent)))
            if not len(rows):
                continue
            moving, base = batch.moving[rows], batch.base[rows]
            for side, weight in sides:
                s = mask_constant(side, moving)
                w[rows[same_masks(moving, s) | same_masks(base, s)]] = weight
        return w

    @property
    def least(self) -> float:
        return min([1.0, *self.tasks.values()])

    def settings(self) -> dict[str, Any]:
        return {"file": self.source}

    def lower_bound(self, assembly: Assembly, nodes: np.ndarray) -> np.ndarray:
        return self.least * operations_inside(nodes)

    def check_against(self, graph: SplitLookup) -> None:
        """Every task of the file must be a split of `graph` (one-line error otherwise)."""
        for parent, side in self.tasks:
            if not graph.has_split(parent, side):
                raise InputError(
                    self.source or None,
                    self.names.get((parent, side), None),
                    "task is no hyperarc of the AND/OR graph (not a feasible split)",
                )


def parse_side(assembly: Assembly, text: str) -> int:
    """A side of a task in the seed's list syntax: part or node names joined by '+' in any
    order (``FP+M``, ``M+P+F``, ``FPM``). KeyError when a name is unknown.

    Parameters
    ----------
    assembly : Assembly
        The product.
    text : str
        The side.

    Returns
    -------
    int
        Its part mask.

    Raises
    ------
    KeyError
        A name that is no part or node of the product.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> parse_side(satellite, "FP+M"), parse_side(satellite, "M+P+F"), parse_side(satellite, "FPM")
    (7, 7, 7)
    """
    mask = 0
    for token in text.split("+"):
        token = token.strip()
        if not token:
            raise KeyError(text)
        part = (
            assembly.mask([token]) if token in assembly.part_index else assembly.parse_node(token)
        )
        if mask & part:  # a part named twice (M+M, FP+P): not a side, nor a silent union
            raise KeyError(text)
        mask |= part
    return mask


def task_weights_from_document(assembly: Assembly, document: Any, source: str) -> TaskWeights:
    """The cost of a weights file's parsed `document`: a mapping of tasks ``X|Y`` (sides as
    `parse_side` reads them) to numbers from 0 to `MAX_WEIGHT`, optionally under a
    ``weights`` key; every other task weighs 1. Errors name `source` and the task.

    The bytes are read by the caller (`hyperarc.fileio.reader.read_document`), so this layer
    never imports the file formats above it.

    Parameters
    ----------
    assembly : Assembly
        The product the tasks name.
    document : object
        The parsed weights file.
    source : str
        The file, for errors.

    Returns
    -------
    TaskWeights
        The cost.

    Raises
    ------
    InputError
        A task or weight the file gets wrong, naming `source` and the task.

    Examples
    --------
    >>> from hyperarc.model.assembly import Assembly, Contact
    >>> pair = Assembly(("A", "B"), (Contact(0, 1),))
    >>> task_weights_from_document(pair, {"weights": {"A|B": 0.5}}, "w.yaml").least
    0.5
    """
    if isinstance(document, dict) and set(document) == {"weights"}:
        document = document["weights"]
    if not isinstance(document, dict) or not document:
        raise InputError(source, None, "expected a mapping of tasks 'X|Y' to numbers")
    tasks: dict[tuple[int, int], float] = {}
    names: dict[tuple[int, int], str] = {}
    for key, value in document.items():
        place = str(key)
        sides = place.split("|")
        if len(sides) != 2:
            raise InputError(source, place, "expected a task 'X|Y' (two sides joined by '|')")
        try:
            first, second = (parse_side(assembly, s) for s in sides)
        except KeyError as exc:
            raise InputError(source, place, f"unknown part or subassembly {exc}") from None
        if first == 0 or second == 0 or first & second:
            raise InputError(source, place, "expected two non-empty sides without common parts")
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise InputError(source, place, f"expected a number, got {value!r}")
        if not (math.isfinite(value) and 0 <= value <= MAX_WEIGHT):
            raise InputError(source, place, f"expected {WEIGHT_RANGE}, got {excerpt(value)}")
        parent = first | second
        key_masks = (parent, min(first, second))
        if key_masks in tasks:
            raise InputError(source, place, "task given twice")
        tasks[key_masks] = float(value)
        names[key_masks] = place
    return TaskWeights(tasks, source, names)


# ------------------------------------------------------------------ registry
CostFactory = Callable[..., PlanCost]
COSTS: dict[str, CostFactory] = {
    "operations": Operations,
    "attachments": Attachments,
    "complexity": Complexity,
    "freedom": Freedom,
    "entropy": PositionalEntropy,
}
"""Cost names -> factories (called with the keyword weights of ``name:key=value``)."""


def register_cost(name: str, factory: CostFactory) -> None:
    """Make `name` usable wherever a cost is named (``--cost NAME``).

    Parameters
    ----------
    name : str
        A plain word (no ``:`` or ``|``).
    factory : callable
        ``factory(**settings) -> PlanCost``.

    Raises
    ------
    ValueError
        A name that is not a plain word.

    Examples
    --------
    >>> register_cost("steps", lambda **settings: Operations(name="steps"))
    >>> resolve_cost("steps").name
    'steps'
    >>> del COSTS["steps"]  # the registry is the process's: leave it as it was
    """
    if not name or ":" in name or "|" in name:
        raise ValueError(f"cost names must be plain words, got {name!r}")
    COSTS[name] = factory


def _parse_settings(text: str, parameter: str) -> dict[str, float]:
    """``key=number,...`` as a dict; the numbers' ranges are the cost's to check."""
    settings: dict[str, float] = {}
    for item in text.split(","):
        key, sep, value = item.partition("=")
        if NUMBER.fullmatch(value.strip()):  # decimal notation, as a number option's
            number = float(value)
        else:
            sep = ""
        if not sep or not key.strip():
            raise InputError(None, None, f"expected key=number, got '{item}'", parameter=parameter)
        if key.strip() in settings:  # the last one would silently win (weights files refuse it too)
            raise InputError(
                None, None, f"weight '{key.strip()}' is given twice", parameter=parameter
            )
        settings[key.strip()] = number
    return settings


def _declares_accuracy(factory: object) -> bool:
    """Whether a cost or a cost factory declares `DeviceAccuracy` (a class by defining
    `with_accuracy`, as `PositionalEntropy` does)."""
    return isinstance(factory, DeviceAccuracy) or callable(getattr(factory, "with_accuracy", None))


def check_accuracy(spec: str | PlanCost, accuracy: float | None) -> None:
    """Refuse a device `accuracy` (`resolve_cost`) that is not a finite number > 0, that the
    cost `spec` has no use for (only a cost with an ``accuracy`` setting, as ``entropy``,
    takes one), or that the spec's own settings give too (``entropy:accuracy=...``): two
    values, one of which would be silently dropped."""
    if accuracy is None:
        return
    if isinstance(accuracy, bool) or not isinstance(accuracy, int | float):
        raise ParameterTypeError("accuracy", f"expected a number, got {excerpt(accuracy)}")
    if not (math.isfinite(accuracy) and accuracy > 0):
        expected = f"expected a finite number > 0, got {excerpt(accuracy)}"
        raise InputError(None, None, expected, parameter="accuracy")
    if not isinstance(spec, str):
        if not _declares_accuracy(spec):
            raise InputError(
                None,
                None,
                f"the cost {excerpt(spec.name)} has no device accuracy (the entropy cost has)",
                parameter="accuracy",
            )
        return
    name, _, settings = spec.partition(":")
    if name not in COSTS or not _declares_accuracy(COSTS[name]):
        raise InputError(
            None,
            None,
            f"the cost {excerpt(name)} has no device accuracy (the entropy cost has)",
            parameter="accuracy",
        )
    if settings and "accuracy" in _parse_settings(settings, "cost"):
        raise InputError(
            None,
            None,
            f"the device accuracy is given twice, here and in the cost {excerpt(spec)}; "
            "give one of them",
            parameter="accuracy",
        )


def resolve_cost(
    spec: str | PlanCost,
    assembly: Assembly | None = None,
    parameter: str = "cost",
    *,
    accuracy: float | None = None,
) -> PlanCost:
    """A cost from a name in `COSTS`, ``name:key=value,...`` (e.g. ``complexity:contact=2``),
    or the path of a weights file (needs `assembly` to read the task names).

    `accuracy`, when given, is the positioning device's accuracy (file units) of a cost that
    has one (``entropy``, Sanderson's positional entropy): the same as the setting
    ``entropy:accuracy=...``, which must then not be given too (`check_accuracy`).

    Parameters
    ----------
    spec : str or PlanCost
        A name, ``name:key=value,...``, a weights file, or a cost (returned as it is).
    assembly : Assembly, optional
        The product, for a weights file's task names.
    parameter : str, optional
        The parameter errors name.
    accuracy : float, optional
        The device's accuracy, for a cost that has one.

    Returns
    -------
    PlanCost
        The cost.

    Raises
    ------
    InputError
        An unknown name or setting, or a bad weights file.

    Examples
    --------
    >>> resolve_cost("complexity:contact=2").contact
    2.0
    >>> resolve_cost("entropy", accuracy=0.2).accuracy
    0.2
    >>> resolve_cost("nope")
    Traceback (most recent call last):
    ...
    hyperarc.errors.InputError: cost: unknown cost 'nope' (expected one of operations, ...
    """
    check_accuracy(spec, accuracy)
    if not isinstance(spec, str):
        return spec if accuracy is None else spec.with_accuracy(accuracy)  # type: ignore[attr-defined]  # check_accuracy: DeviceAccuracy
    name, _, settings = spec.partition(":")
    if name in COSTS:
        keywords = _parse_settings(settings, parameter) if settings else {}
        if accuracy is not None:
            keywords["accuracy"] = accuracy
        factory = COSTS[name]
        known = {f.name for f in fields(factory)} if isinstance(factory, type) else None
        if known is not None:
            for key in keywords:
                if key not in known or key in {"name", "exact_bound"}:
                    allowed = sorted(known - {"name", "exact_bound"})
                    raise InputError(
                        None,
                        None,
                        f"unknown weight '{key}' of {name} (expected one of "
                        f"{', '.join(allowed) or 'none'})",
                        parameter=parameter,
                    )
        try:
            return factory(**keywords)
        except ParameterError as exc:  # a weight out of range: name the cost and the weight
            place = f"{name} weight '{exc.parameter}'"
            raise InputError(None, place, exc.message, parameter=parameter) from None
    path = Path(spec)
    looks_like_file = "/" in spec or "\\" in spec or path.suffix.lower() in NATIVE_SUFFIXES
    if looks_like_file and not path.exists():
        raise InputError(spec, None, "weights file not found", parameter=None)
    if path.is_file() or (looks_like_file and path.exists()):
        if assembly is None:
            raise InputError(
                None,
                None,
                "a weights file needs the product to read its tasks",
                parameter=parameter,
            )
        from hyperarc.fileio.reader import read_document

        return task_weights_from_document(assembly, read_document(path), str(path))
    raise InputError(
        None,
        None,
        f"unknown cost '{spec}' (expected one of {', '.join(COSTS)}, name:key=value, "
        "or a weights file)",
        parameter=parameter,
    )


def with_direction_change(cost: PlanCost, extra: float) -> PlanCost:
    """`cost` with `extra` added to its direction-change weight (a dataclass copy).

    Parameters
    ----------
    cost : PlanCost
        A dataclass cost.
    extra : float
        Added to its ``direction_change``.

    Returns
    -------
    PlanCost
        The copy (`cost` itself when `extra` is 0).

    Examples
    --------
    >>> with_direction_change(Operations(), 1.5).direction_change, Operations().direction_change
    (1.5, 0.0)
    """
    if not extra:
        return cost
    try:
        return replace(cost, direction_change=cost.direction_change + extra)  # type: ignore[type-var]
    except TypeError:
        raise InputError(
            None,
            None,
            f"cost '{cost.name}' has no direction-change weight",
            parameter="direction_change",
        ) from None


def describe(cost: PlanCost) -> dict[str, Any]:
    """The cost's name and settings, for JSON output.

    Parameters
    ----------
    cost : PlanCost
        The cost.

    Returns
    -------
    dict
        ``name``, ``direction_change`` and the cost's settings (``cost_model`` in the JSON).

    Examples
    --------
    >>> describe(PositionalEntropy())
    {'name': 'entropy', 'direction_change': 0.0, 'accuracy': 0.1, 'clearance': 0.01}
    """
    return {"name": cost.name, "direction_change": cost.direction_change, **cost.settings()}


__all__ = [
    "COSTS",
    "MAX_WEIGHT",
    "WEIGHT_RANGE",
    "Attachments",
    "ChecksSplits",
    "Complexity",
    "ConnectedBound",
    "CostFactory",
    "DeviceAccuracy",
    "Freedom",
    "Operations",
    "PlanCost",
    "PositionalEntropy",
    "SideWeights",
    "SplitLookup",
    "TaskWeights",
    "attachments_cut",
    "attachments_inside",
    "check_against_splits",
    "check_weight",
    "contacts_broken",
    "contacts_inside",
    "describe",
    "direction_changes_needed",
    "graph_batch",
    "mating_bits",
    "most_free_directions",
    "operations_inside",
    "parse_side",
    "register_cost",
    "resolve_cost",
    "singles_bound",
    "subassembly_freedom",
    "task_weights_from_document",
    "with_direction_change",
]
