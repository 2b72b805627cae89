"""Generation of the complete AND/OR graph by backward (disassembly) search, seed section II.

Starting from the whole product, every node is split in every feasible way; the children
become nodes in turn. Nodes are expanded in waves: every node found in one round is expanded
in the next, all together as numpy arrays. The splits of a batch of nodes come from
`hyperarc.andor.closed_sets` (the enumeration) and pass the checkers of
`hyperarc.feasibility`; `Expander` and `expand` give them to callers that expand nodes one
batch at a time.
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from hyperarc.andor.closed_sets import Enumeration, MemoryBudget, separable_splits
from hyperarc.andor.graph import AndOrGraph
from hyperarc.errors import (
    LimitExceeded,
    ParameterError,
    check_callable,
    check_integer,
    check_type,
)
from hyperarc.feasibility.checkers import (
    CheckerChain,
    SplitBatch,
    SplitChecker,
    combined_pruning,
)
from hyperarc.feasibility.defaults import resolve_checkers
from hyperarc.model.assembly import Assembly
from hyperarc.model.masks import (
    as_words,
    mask_ints,
    n_words,
    popcounts,
    public_masks,
    row_keys,
    same_masks,
    words_of_ints,
)

ProgressCallback = Callable[[int, int, int], None]
"""Called as ``progress(nodes_expanded, nodes_found, hyperarcs)`` after each batch of nodes;
`nodes_found` is approximate within a wave (exact once the wave ends). Single parts are never
expanded, so these counts never meet while the graph grows; the last call, once it is
complete, is ``(nodes, nodes, hyperarcs)``: every node settled."""

# Nodes expanded together; bounds the memory of one batch of partial enumerations.
CHUNK_NODES = 2048

DEFAULT_MEMORY_BUDGET = 2**30
"""Bytes of resident memory the process may gain while generating (1 GiB) unless told
otherwise; what it held before generation started is not counted."""


# Up to this many parts, node indices are looked up in a dense table of 2^n entries (a few
# MB at most); beyond, by sorted keys (`MaskIndex`).
DENSE_INDEX_PARTS = 20

#: `generate`'s `reach` is judged only once this many nodes are found: a graph that small is
#: cheap whatever its shape, and a thin one (a part or two off per operation) fits the
#: model of `estimate_nodes` badly in its first waves.
REACH_FOUND = 16_384


def estimate_nodes(by_size: Sequence[int], n_parts: int, waves: int) -> float:
    """An estimate of the complete graph's nodes after `waves` waves of `generate`, from the
    numbers of nodes found by size (``by_size[s]``: nodes of s parts found so far).

    After wave k every node of n - k parts or more is found: each has a parent one part
    larger or more, found a wave earlier. Those counts are exact, and the estimate fits
    them to the subsets of m parts free to come off in any order: then c(n - j) = C(m, j),
    so c(n - j) / c(n - j + 1) = (m - j + 1) / j at the last exact size n - j (j = k), and
    the graph has about 2^m nodes. The estimate is at least the nodes found, at most 2^n - 1
    (every subset), and the nodes found while fewer than two waves are done. It is no bound
    either way: on the products measured it comes from below, rising with the waves (a row
    of parts on a base, 2^(n-1) nodes and a few pieces of the row: 67-70 % of its nodes
    after two waves, 95 % after four; the APLAN pump and shear mold: 23 % and 18 % after
    two, 58 % and 94 % after five).

    Parameters
    ----------
    by_size : sequence of int
        Nodes found so far by size (index: parts), length n_parts + 1.
    n_parts : int
        The product's parts.
    waves : int
        Waves done (nodes found k operations below the product, k = 1..waves).

    Returns
    -------
    float
        The estimated number of nodes.

    Examples
    --------
    Eight parts on a base, two waves in: 1, 8 and 28 nodes of 9, 8 and 7 parts.

    >>> estimate_nodes([0, 0, 0, 0, 0, 0, 0, 28, 8, 1], 9, 2)
    256.0
    """
    found = float(sum(by_size))
    j = waves
    if j < 2 or j >= n_parts:
        return found
    at, above = by_size[n_parts - j], by_size[n_parts - j + 1]
    if not at or not above:
        return found
    free = j * at / above + j - 1
    # The exponent capped at n: 2.0 ** free would overflow far past any graph's size.
    return max(found, min(2.0 ** min(free, n_parts), 2.0**n_parts - 1))


@dataclass(frozen=True, eq=False)
class Splits:
    """The feasible splits of a batch of nodes: one row per hyperarc.

    `owner` is the index of each row's node in the batch given to `expand`; `parent`, `base`
    and `moving` are masks (``parent = base | moving``, `base` holds the parent's lowest part)
    in the public shape of `hyperarc.model.masks` (flat ``uint64`` up to 64 parts, rows of
    words beyond; `mask_ints` turns them into Python integers), and `directions` the bits of
    the directions along which `moving` leaves `base`. Rows of one node are contiguous and in
    the order of the batch.

    Parameters
    ----------
    owner : numpy.ndarray
        Index of each row's node in the batch.
    parent, base, moving : numpy.ndarray
        The split's masks.
    directions : numpy.ndarray
        Bits of the directions along which `moving` leaves `base`.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> from hyperarc.andor import expand
    >>> splits = expand(satellite, [satellite.product])
    >>> [(int(b), int(m)) for b, m in zip(splits.base, splits.moving)]  # A or B comes off
    [(23, 8), (15, 16)]
    """

    owner: np.ndarray
    parent: np.ndarray
    base: np.ndarray
    moving: np.ndarray
    directions: np.ndarray

    def __len__(self) -> int:
        return len(self.owner)


class Expander:
    """Splits batches of nodes through a fixed set of checkers (one wave of `generate`).

    Building it once resolves the checkers, their pruning and the decision order; calling it
    on a batch of node masks returns their feasible `Splits`. For callers that expand nodes
    one batch at a time (best-first searches) instead of generating the whole graph.
    `memory_budget` (bytes, None for no limit) bounds the resident memory the process gains
    from the expander's construction on (a `MemoryBudget` for another baseline): each step of
    the enumeration is refused before it would pass it. `arc_bytes` is what the caller
    allocates per split it keeps, counted in that estimate.

    Parameters
    ----------
    assembly : Assembly
        The product.
    checkers : sequence of SplitChecker, optional
        Preconditions added to the product's own.
    replace_defaults : bool, optional
        Apply only `checkers`.
    memory_budget : int, MemoryBudget or None, optional
        Bytes the enumeration may gain.
    arc_bytes : int, optional
        Bytes the caller allocates per split it keeps, added to the memory estimate.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> expander = Expander(satellite)
    >>> len(expander([satellite.product]).owner), len(expander([0b00111]).owner)  # FPMAB, FPM
    (2, 2)
    """

    def __init__(
        self,
        assembly: Assembly,
        checkers: Sequence[SplitChecker] | None = None,
        *,
        replace_defaults: bool = False,
        memory_budget: int | MemoryBudget | None = DEFAULT_MEMORY_BUDGET,
        arc_bytes: int = 0,
    ) -> None:
        if isinstance(memory_budget, int) and not isinstance(memory_budget, bool):
            memory_budget = MemoryBudget.starting_now(memory_budget)
        self.memory_budget = memory_budget
        self.assembly = assembly
        self.arc_bytes = arc_bytes
        self.checkers = resolve_checkers(assembly, checkers, replace_defaults=replace_defaults)
        self.chain = CheckerChain(self.checkers)
        self.pruning = combined_pruning(assembly, self.checkers)
        self.plan = Enumeration(assembly, self.pruning)
        # Both sides of every split the enumeration returns are connected through this graph.
        graph = self.plan.graph
        self.known_connected = (graph,) if graph is not None else ()

    def with_budget(self, memory_budget: int | MemoryBudget | None, arc_bytes: int = 0) -> Expander:
        """This expander's checkers, pruning and enumeration tables (shared, not rebuilt)
        under another memory budget: `memory_budget` and `arc_bytes` as in the constructor.

        Examples
        --------
        >>> import hyperarc
        >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
        >>> expander = Expander(satellite)
        >>> unbounded = expander.with_budget(None)
        >>> unbounded.plan is expander.plan, unbounded.memory_budget is None
        (True, True)
        """
        twin = copy.copy(self)
        if isinstance(memory_budget, int) and not isinstance(memory_budget, bool):
            memory_budget = MemoryBudget.starting_now(memory_budget)
        twin.memory_budget = memory_budget
        twin.arc_bytes = arc_bytes
        return twin

    def split_words(self, nodes: np.ndarray) -> tuple[np.ndarray, ...]:
        """`Splits` fields as rows of words: ``(owner, parent, base, moving, directions)``."""
        owner, moving, dirs = separable_splits(
            self.assembly,
            nodes,
            self.pruning,
            plan=self.plan,
            budget=self.memory_budget,
            arc_bytes=self.arc_bytes,
        )
        parent = nodes[owner]
        base = parent ^ moving
        batch = SplitBatch(
            public_masks(parent),
            public_masks(base),
            public_masks(moving),
            dirs,
            connected_through=self.known_connected,
        )
        dirs = self.chain.admit(self.assembly, batch)
        keep = dirs != 0
        if keep.all():  # often so: the enumeration already met the pruned rules
            return owner, parent, base, moving, dirs
        return owner[keep], parent[keep], base[keep], moving[keep], dirs[keep]

    def __call__(self, nodes: np.ndarray | Sequence[int]) -> Splits:
        words = as_words(nodes, self.assembly.n_parts)
        owner, parent, base, moving, dirs = self.split_words(words)
        return Splits(owner, public_masks(parent), public_masks(base), public_masks(moving), dirs)


def expand(
    assembly: Assembly,
    nodes: np.ndarray | Sequence[int],
    checkers: Sequence[SplitChecker] | None = None,
    *,
    replace_defaults: bool = False,
) -> Splits:
    """The feasible splits of each node in `nodes` (masks), as `generate` finds them.

    `checkers` and `replace_defaults` as in `generate`. To expand many batches, build one
    `Expander` and call it.

    Parameters
    ----------
    assembly : Assembly
        The product.
    nodes : numpy.ndarray or sequence of int
        Part masks of the subassemblies to split.
    checkers : sequence of SplitChecker, optional
        Preconditions added to the product's own.
    replace_defaults : bool, optional
        Apply only `checkers`.

    Returns
    -------
    Splits
        One row per feasible split, grouped by node.

    Raises
    ------
    TypeError
        `assembly` is not an `Assembly`.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> splits = expand(satellite, [satellite.product])
    >>> len(splits.owner), [satellite.directions.names[d] for d in (0, 1)]
    (2, ['+x', '-x'])
    """
    check_type(assembly, Assembly, "assembly")
    check_type(nodes, (np.ndarray, Sequence), "nodes")
    return Expander(assembly, checkers, replace_defaults=replace_defaults)(nodes)


def generate(
    assembly: Assembly,
    checkers: Sequence[SplitChecker] | None = None,
    *,
    replace_defaults: bool = False,
    max_nodes: int | None = None,
    progress: ProgressCallback | None = None,
    memory_budget: int | None = DEFAULT_MEMORY_BUDGET,
    expander: Expander | None = None,
    reach: int | None = None,
) -> AndOrGraph:
    """The complete AND/OR graph of `assembly` (seed section II).

    Every separable split is tested by the assembly's attachment and stability rules and
    then by `checkers` (preconditions of your own, see `hyperarc.feasibility`); with
    `replace_defaults`, `checkers` are the only preconditions. An `expander` already built
    for `assembly` (a best-first search's, say) gives its checkers and enumeration tables
    instead, so nothing is built twice (`checkers` and `replace_defaults` are then not
    given; `memory_budget` still counts from this call). `max_nodes` stops the search
    with `LimitExceeded` once more nodes than that have been found (checked after each batch
    of expanded nodes). `memory_budget` (bytes; None for no limit) stops it with
    `LimitExceeded`, naming what it would need, before the resident memory the process gained
    since this call started (plus the estimated temporaries of the next step and the cost of
    storing the splits found) would pass it — for example a product whose root alone has
    2^(n-1) splits. Memory the process held before the call is not charged. `reach` stops it
    with `LimitExceeded` at the end of a wave once at least `REACH_FOUND` nodes are found and
    the complete graph is estimated past `reach` nodes (`estimate_nodes`): within seconds on
    a product whose graph would take many minutes.

    Parameters
    ----------
    assembly : Assembly
        The product (`hyperarc.load`).
    checkers : sequence of SplitChecker, optional
        Preconditions added to the assembly's own (`hyperarc.default_checkers`).
    replace_defaults : bool, optional
        Apply only `checkers`, not the assembly's own rules.
    max_nodes : int, optional
        Stop with `LimitExceeded` beyond this many nodes.
    progress : callable, optional
        ``progress(expanded, found, hyperarcs)``, called after each batch of nodes, and
        ``(nodes, nodes, hyperarcs)`` once the graph is complete (`ProgressCallback`).
    memory_budget : int or None, optional
        Bytes the search may hold (default 1 GiB; None: no limit).
    expander : Expander, optional
        An expander of `assembly` whose checkers and tables to use.
    reach : int, optional
        Stop once the complete graph is estimated past this many nodes (default: never).

    Returns
    -------
    AndOrGraph
        Every feasible subassembly (node) and operation (hyperarc) from the whole product down
        to single parts.

    Raises
    ------
    TypeError
        `assembly` is not an `Assembly`.
    LimitExceeded
        `max_nodes`, `memory_budget` or `reach` stopped the search.
    ParameterError
        `max_nodes` is not a positive integer; `expander` is of another assembly, or given
        with `checkers` or `replace_defaults`.

    Examples
    --------
    >>> import hyperarc
    >>> graph = generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> graph.n_nodes, graph.n_hyperarcs
    (11, 8)
    >>> from hyperarc.synthetic import chain
    >>> graph = generate(chain(4))  # connected runs of discs: 4*5/2 nodes
    >>> graph.n_nodes, graph.n_hyperarcs
    (10, 10)
    >>> discs = chain(4)
    >>> generate(discs, expander=Expander(discs)).n_nodes  # the expander's checkers
    10
    """
    check_type(assembly, Assembly, "assembly")
    if max_nodes is not None:
        check_integer(max_nodes, "max_nodes", low=1)  # ParameterError (a ValueError) if not
    if memory_budget is not None:
        check_integer(memory_budget, "memory_budget", low=0)
    if reach is not None:
        check_integer(reach, "reach", low=1)
    check_callable(progress, "progress")
    # The baseline is taken first, so everything this call allocates is charged.
    if expander is not None:
        _check_expander(expander, assembly, checkers, replace_defaults)
    budget = None if memory_budget is None else MemoryBudget.starting_now(memory_budget)
    dense = assembly.n_parts <= DENSE_INDEX_PARTS
    arc_bytes = _arc_bytes(assembly.n_parts, dense)
    if expander is not None:
        expander = expander.with_budget(budget, arc_bytes)
    else:
        expander = Expander(
            assembly,
            checkers,
            replace_defaults=replace_defaults,
            memory_budget=budget,
            arc_bytes=arc_bytes,
        )
    direction_dtype = _direction_dtype(len(assembly.directions))
    nodes: _DenseNodes | _HashedNodes = _DenseNodes(assembly) if dense else _HashedNodes(assembly)
    frontier_ids = np.zeros(1, dtype=np.int64)  # provisional ids: rows of nodes.rows
    chunks: list[_Chunk] = []
    n_arcs = 0
    n_expanded = 0
    by_size = np.zeros(assembly.n_parts + 1, dtype=np.int64)  # nodes found, for `reach`
    by_size[-1] = 1
    waves = 0
    while len(frontier_ids):
        frontier = nodes.rows[frontier_ids]
        splittable = popcounts(frontier) >= 2
        frontier, frontier_ids = frontier[splittable], frontier_ids[splittable]
        for start in range(0, len(frontier), CHUNK_NODES):
            batch = frontier[start : start + CHUNK_NODES]
            owner, _, base, moving, dirs = expander.split_words(batch)
            chunk = _Chunk(
                frontier_ids[start : start + CHUNK_NODES],
                np.bincount(owner, minlength=len(batch)),
                nodes.keys(base),
                nodes.keys(moving),
                dirs.astype(direction_dtype),
            )
            chunks.append(chunk)
            n_arcs += len(owner)
            n_expanded += len(batch)
            found = nodes.found()
            if progress is not None:
                progress(n_expanded, found, n_arcs)
            if max_nodes is not None and found > max_nodes:
                raise _too_many(max_nodes, n_expanded, n_arcs)
        frontier_ids = nodes.next_frontier()
        waves += 1
        if reach is not None and len(frontier_ids):
            by_size += np.bincount(popcounts(nodes.rows[frontier_ids]), minlength=len(by_size))
            _check_reach(reach, by_size, assembly.n_parts, waves, n_expanded)
    if progress is not None:  # the end, which a listener cannot tell from the counts alone
        progress(nodes.found(), nodes.found(), n_arcs)
    return _build_graph(assembly, nodes.rows, chunks, dense)


def _check_expander(
    expander: object,
    assembly: Assembly,
    checkers: Sequence[SplitChecker] | None,
    replace_defaults: bool,
) -> None:
    check_type(expander, Expander, "expander")
    assert isinstance(expander, Expander)
    if expander.assembly is not assembly:
        raise ParameterError(
            "expander", "expected an Expander built for this assembly, got one of another"
        )
    if checkers is not None or replace_defaults:
        raise ParameterError(
            "checkers",
            "the expander's checkers apply: give the checkers to the Expander, not both",
        )


def _arc_bytes(n_parts: int, dense: bool) -> int:
    """The bytes `generate` allocates per split it keeps, beyond the enumeration's own.

    Both children are looked up: with the dense table, a key and a flag each; with
    `_HashedNodes`, the hash keys, the probe's index arrays, the sort of the new keys, the
    rows appended (doubled on growth) and the hash table's growth. Then the chunk's fields.
    Measured on 24 loose parts (8,388,607 root splits): about 180 bytes per split, one word.
    """
    words = n_words(n_parts)
    lookup = 2 * (4 + 8) if dense else 2 * (80 + 32 * words)
    return lookup + 16  # the chunk: base, moving (int32 each), directions and the degree


class _DenseNodes:
    """The nodes found so far, up to DENSE_INDEX_PARTS parts: flags in a table of 2^n.

    A child is kept as its mask (an int32, its key); the nodes first found in a wave get
    provisional ids (rows of `rows`) when it ends, in mask order.
    """

    def __init__(self, assembly: Assembly) -> None:
        self.flags = np.zeros(1 << assembly.n_parts, dtype=bool)
        self.named = np.zeros_like(self.flags)  # flags of the nodes with a provisional id
        self.flags[assembly.product] = self.named[assembly.product] = True
        self.rows = words_of_ints([assembly.product], 1)

    def keys(self, rows: np.ndarray) -> np.ndarray:
        masks = rows[:, 0].astype(np.int32)
        self.flags[masks] = True
        return masks

    def found(self) -> int:
        return int(np.count_nonzero(self.flags))

    def next_frontier(self) -> np.ndarray:
        fresh = np.flatnonzero(self.flags & ~self.named)
        self.named[fresh] = True
        ids = np.arange(len(self.rows), len(self.rows) + len(fresh), dtype=np.int64)
        self.rows = np.concatenate([self.rows, fresh.astype(np.uint64).reshape(-1, 1)])
        return ids


_SPREAD = np.uint64(0x9E3779B97F4A7C15)  # Fibonacci hashing: the key's top bits pick a slot


class _HashedNodes:
    """The nodes found so far past DENSE_INDEX_PARTS parts: rows of words with provisional
    ids (their positions in `rows`), found by one 64-bit key per row in an open-addressing
    table probed for all rows of a batch at once.

    A child's key is its provisional id, given when it is first found. Every row is then
    compared word by word with the node its key names; the rare row whose key names another
    node (a hash collision) is looked up in an exact dictionary instead.
    """

    def __init__(self, assembly: Assembly) -> None:
        self.words = n_words(assembly.n_parts)
        self._rows = words_of_ints([assembly.product], self.words)
        self.count = 1
        self.slots = np.zeros(0, dtype=np.uint64)
        self.slot_ids = np.zeros(0, dtype=np.int64)
        self.used = 0
        self._grow(1 << 12)
        self._insert(row_keys(self._rows), np.zeros(1, dtype=np.int64))
        self.wave_start = 1
        self.wave_keys: list[np.ndarray] = []  # keys of the rows appended in this wave
        self.exact: dict[int, int] | None = None  # built at the first collision

    @property
    def rows(self) -> np.ndarray:
        return self._rows[: self.count]

    def found(self) -> int:
        return self.count

    def keys(self, rows: np.ndarray) -> np.ndarray:
        keys = row_keys(rows)
        ids = self._find(keys)
        absent = np.flatnonzero(ids < 0)
        if len(absent):
            distinct, first = np.unique(keys[absent], return_index=True)
            new_ids = self._append(rows[absent[first]], distinct)
            self._insert(distinct, new_ids)
            ids[absent] = new_ids[np.searchsorted(distinct, keys[absent])]
        wrong = np.flatnonzero(~same_masks(self._rows[ids], rows))
        if len(wrong):
            ids[wrong] = self._exact_ids(rows[wrong])
        return ids.astype(np.int32)

    def next_frontier(self) -> np.ndarray:
        """The nodes first found since the last call, in key order."""
        ids = np.arange(self.wave_start, self.count, dtype=np.int64)
        if self.wave_keys:
            ids = ids[np.argsort(np.concatenate(self.wave_keys), kind="stable")]
        self.wave_start, self.wave_keys = self.count, []
        return ids

    def _append(self, rows: np.ndarray, keys: np.ndarray) -> np.ndarray:
        if self.count + len(rows) > len(self._rows):
            grown = np.zeros((2 * (self.count + len(rows)), self.words), dtype=np.uint64)
            grown[: self.count] = self._rows[: self.count]
            self._rows = grown
        ids = np.arange(self.count, self.count + len(rows), dtype=np.int64)
        self._rows[ids] = rows
        self.count += len(rows)
        self.wave_keys.append(keys)
        return ids

    def _exact_ids(self, rows: np.ndarray) -> np.ndarray:
        if self.exact is None:
            self.exact = {m: k for k, m in enumerate(mask_ints(self.rows))}
        out = np.empty(len(rows), dtype=np.int64)
        for k, mask in enumerate(mask_ints(rows)):
            if mask not in self.exact:
                row = rows[k : k + 1]
                self.exact[mask] = int(self._append(row, row_keys(row))[0])
            out[k] = self.exact[mask]
        return out

    def _slot(self, keys: np.ndarray) -> np.ndarray:
        with np.errstate(over="ignore"):
            return ((keys * _SPREAD) >> np.uint64(self.shift)).astype(np.int64)

    def _find(self, keys: np.ndarray) -> np.ndarray:
        out = np.full(len(keys), -1, dtype=np.int64)
        todo = np.arange(len(keys))
        slot = self._slot(keys)
        while len(todo):
            ids = self.slot_ids[slot]
            taken = ids >= 0
            match = taken & (self.slots[slot] == keys[todo])
            out[todo[match]] = ids[match]
            probe = taken & ~match  # another key there: the next slot
            todo, slot = todo[probe], (slot[probe] + 1) & (len(self.slots) - 1)
        return out

    def _insert(self, keys: np.ndarray, ids: np.ndarray) -> None:
        """Keys absent from the table, distinct, with their ids."""
        if 2 * (self.used + len(keys)) > len(self.slots):  # at most half full
            self._grow(1 << (4 * (self.used + len(keys))).bit_length())
        self.used += len(keys)
        todo = np.arange(len(keys))
        slot = self._slot(keys)
        while len(todo):
            free = self.slot_ids[slot] < 0
            claim = np.flatnonzero(free)
            # Several keys may claim one slot: the last write wins, the others move on.
            self.slot_ids[slot[claim]] = -2 - todo[claim]
            won = claim[self.slot_ids[slot[claim]] == -2 - todo[claim]]
            self.slots[slot[won]] = keys[todo[won]]
            self.slot_ids[slot[won]] = ids[todo[won]]
            again = np.ones(len(todo), dtype=bool)
            again[won] = False
            todo, slot = todo[again], (slot[again] + 1) & (len(self.slots) - 1)

    def _grow(self, size: int) -> None:
        keep = self.slot_ids >= 0
        keys, ids = self.slots[keep], self.slot_ids[keep]
        self.slots = np.zeros(size, dtype=np.uint64)
        self.slot_ids = np.full(size, -1, dtype=np.int64)
        self.shift = 64 - (size.bit_length() - 1)
        self.used = 0
        if len(keys):
            self._insert(keys, ids)


@dataclass(eq=False)
class _Chunk:
    """The hyperarcs of one batch of expanded nodes, each node's as one run in batch order.

    `nodes` are provisional ids, `degree` the hyperarcs of each; `base` and `moving` are the
    children as masks (int32, dense index) or provisional ids (int32, once the wave is over;
    rows of words until then).
    """

    nodes: np.ndarray
    degree: np.ndarray
    base: np.ndarray
    moving: np.ndarray
    directions: np.ndarray


def _too_many(max_nodes: int, expanded: int, n_arcs: int) -> LimitExceeded:
    return LimitExceeded(
        f"generation stopped: more than {max_nodes} nodes found "
        f"({expanded} expanded, {n_arcs} hyperarcs so far); raise {{max_nodes}}",
        parameters=("max_nodes",),
    )


class PastReach(LimitExceeded):
    """`generate`'s `reach` stopped it: the complete graph is estimated past `reach` nodes
    (`estimate`, after `waves` waves, `found` nodes found, `expanded` of them expanded).

    Parameters
    ----------
    reach, waves, found, expanded : int
        The limit, and the search's figures when it stopped.
    estimate : float
        The complete graph's estimated nodes (`estimate_nodes`).

    Examples
    --------
    >>> str(PastReach(1000, 2.5e6, 7, 20000, 9000))[:60]
    'generation stopped: the complete graph would have about 2.5e'
    """

    def __init__(self, reach: int, estimate: float, waves: int, found: int, expanded: int):
        self.reach, self.estimate, self.waves = reach, estimate, waves
        self.found, self.expanded = found, expanded
        super().__init__(
            f"generation stopped: the complete graph would have about {estimate:.3g} nodes, "
            f"past {{reach}} {reach} ({self.basis})",
            parameters=("reach",),
        )

    @property
    def basis(self) -> str:
        """What the estimate rests on, as a clause."""
        return (
            f"estimated after {self.waves} waves: {self.found} nodes found, "
            f"{self.expanded} expanded"
        )


def _check_reach(reach: int, by_size: np.ndarray, n_parts: int, waves: int, expanded: int) -> None:
    """`PastReach` when the graph, estimated after `waves` waves, passes `reach` nodes."""
    found = int(by_size.sum())
    if found < REACH_FOUND:
        return
    estimate = estimate_nodes(by_size.tolist(), n_parts, waves)
    if estimate > reach:
        raise PastReach(reach, estimate, waves, found, expanded)


def _direction_dtype(n_directions: int) -> np.dtype:
    for dtype in (np.uint8, np.uint16, np.uint32):
        if n_directions <= 8 * np.dtype(dtype).itemsize:
            return np.dtype(dtype)
    return np.dtype(np.uint64)


def _build_graph(
    assembly: Assembly, seen: np.ndarray, chunks: list[_Chunk], dense: bool
) -> AndOrGraph:
    # Product first, then decreasing size, ties by mask value: every hyperarc points to
    # higher indices.
    order = np.lexsort((*seen.T, -popcounts(seen)))
    final = np.empty(len(seen), dtype=np.int32)
    final[order] = np.arange(len(seen), dtype=np.int32)
    node_masks = public_masks(np.ascontiguousarray(seen[order]))
    if dense:  # children are masks: their final ids by mask
        child_ids = np.zeros(1 << assembly.n_parts, dtype=np.int32)
        child_ids[seen[:, 0].astype(np.int64)] = final
    else:
        child_ids = final
    degree = np.zeros(len(seen), dtype=np.int64)
    for chunk in chunks:
        degree[final[chunk.nodes]] = chunk.degree
    offsets = np.zeros(len(seen) + 1, dtype=np.int64)
    np.cumsum(degree, out=offsets[1:])
    n_arcs = int(offsets[-1])
    base = np.empty(n_arcs, dtype=np.int32)
    moving = np.empty(n_arcs, dtype=np.int32)
    directions = np.empty(n_arcs, dtype=_direction_dtype(len(assembly.directions)))
    # Each chunk's runs go straight to their parents' places in CSR order (no concatenation
    # and no sort); chunks are released as they are written.
    chunks.reverse()
    while chunks:
        chunk = chunks.pop()
        if not len(chunk.base):
            continue
        run_start = np.cumsum(chunk.degree) - chunk.degree
        shift = offsets[final[chunk.nodes]] - run_start
        at = np.repeat(shift, chunk.degree) + np.arange(len(chunk.base))
        base[at] = child_ids[chunk.base]
        moving[at] = child_ids[chunk.moving]
        directions[at] = chunk.directions
    return AndOrGraph(
        assembly=assembly,
        node_masks=node_masks,
        arc_parent=np.repeat(np.arange(len(seen), dtype=np.int32), degree),
        arc_base=base,
        arc_moving=moving,
        arc_directions=directions,
        arc_offsets=offsets,
    )


__all__ = [
    "CHUNK_NODES",
    "DEFAULT_MEMORY_BUDGET",
    "DENSE_INDEX_PARTS",
    "REACH_FOUND",
    "Expander",
    "PastReach",
    "ProgressCallback",
    "Splits",
    "estimate_nodes",
    "expand",
    "generate",
]
