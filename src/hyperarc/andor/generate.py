"""Generation of the complete AND/OR graph by backward (disassembly) search, seed section II.

Starting from the whole product, every node is split in every feasible way; the children
become nodes in turn. Nodes are expanded in waves: every node found in one round is expanded
in the next, all together as numpy arrays. The splits of a batch of nodes come from
`hyperarc.andor.closed_sets` (the enumeration) and pass the checkers of
`hyperarc.feasibility`; `Expander` and `expand` give them to callers that expand nodes one
batch at a time.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from hyperarc.andor.closed_sets import Enumeration, separable_splits
from hyperarc.andor.graph import AndOrGraph
from hyperarc.errors import LimitExceeded, check_integer
from hyperarc.feasibility.checkers import (
    CheckerChain,
    SplitBatch,
    SplitChecker,
    combined_pruning,
    resolve_checkers,
)
from hyperarc.model.assembly import Assembly
from hyperarc.model.masks import (
    MaskIndex,
    as_words,
    group_rows,
    n_words,
    popcounts,
    public_masks,
    words_of_ints,
)

ProgressCallback = Callable[[int, int, int], None]
"""Called as ``progress(nodes_expanded, nodes_found, hyperarcs)`` after each batch of nodes;
`nodes_found` is approximate within a wave (exact once the wave ends)."""

# Nodes expanded together; bounds the memory of one batch of partial enumerations.
CHUNK_NODES = 2048

DEFAULT_MEMORY_BUDGET = 2**30
"""Bytes the generator may hold in partial splits and hyperarcs (1 GiB) unless told otherwise."""


# Up to this many parts, node indices are looked up in a dense table of 2^n entries (a few
# MB at most); beyond, by sorted keys (`MaskIndex`).
DENSE_INDEX_PARTS = 20


@dataclass(frozen=True, eq=False)
class Splits:
    """The feasible splits of a batch of nodes: one row per hyperarc.

    `owner` is the index of each row's node in the batch given to `expand`; `parent`, `base`
    and `moving` are masks (``parent = base | moving``, `base` holds the parent's lowest part)
    in the public shape of `hyperarc.model.masks` (flat ``uint64`` up to 64 parts, rows of
    words beyond; `mask_ints` turns them into Python integers), and `directions` the bits of
    the directions along which `moving` leaves `base`. Rows of one node are contiguous and in
    the order of the batch.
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
    `memory_budget` (bytes, None for no limit) bounds one call's partial splits.
    """

    def __init__(
        self,
        assembly: Assembly,
        checkers: Sequence[SplitChecker] | None = None,
        *,
        replace_defaults: bool = False,
        memory_budget: int | None = DEFAULT_MEMORY_BUDGET,
    ) -> None:
        self.assembly = assembly
        self.checkers = resolve_checkers(assembly, checkers, replace_defaults=replace_defaults)
        self.chain = CheckerChain(self.checkers)
        self.pruning = combined_pruning(assembly, self.checkers)
        self.plan = Enumeration(assembly, self.pruning)
        self.memory_budget = memory_budget
        # Both sides of every split the enumeration returns are connected through this graph.
        graph = self.plan.graph
        self.known_connected = (graph,) if graph is not None else ()

    def split_words(self, nodes: np.ndarray, held: int = 0) -> tuple[np.ndarray, ...]:
        """`Splits` fields as rows of words: ``(owner, parent, base, moving, directions)``."""
        owner, moving, dirs = separable_splits(
            self.assembly,
            nodes,
            self.pruning,
            plan=self.plan,
            budget=self.memory_budget,
            held=held,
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
    """
    return Expander(assembly, checkers, replace_defaults=replace_defaults)(nodes)


def generate(
    assembly: Assembly,
    checkers: Sequence[SplitChecker] | None = None,
    *,
    replace_defaults: bool = False,
    max_nodes: int | None = None,
    progress: ProgressCallback | None = None,
    memory_budget: int | None = DEFAULT_MEMORY_BUDGET,
) -> AndOrGraph:
    """The complete AND/OR graph of `assembly` (seed section II).

    Every separable split is tested by the assembly's attachment and stability rules and
    then by `checkers` (preconditions of your own, see `hyperarc.feasibility`); with
    `replace_defaults`, `checkers` are the only preconditions. `max_nodes` stops the search
    with `LimitExceeded` once more nodes than that have been found (checked after each batch
    of expanded nodes). `memory_budget` (bytes; None for no limit) stops it with
    `LimitExceeded`, naming what it would need, before the partial splits and hyperarcs held
    would pass it — for example a product whose root alone has 2^(n-1) splits.

    >>> from hyperarc.synthetic import chain
    >>> graph = generate(chain(4))  # connected runs of discs: 4*5/2 nodes
    >>> graph.n_nodes, graph.n_hyperarcs
    (10, 10)
    """
    if max_nodes is not None:
        check_integer(max_nodes, "max_nodes", low=1)  # ParameterError (a ValueError) if not
    n = assembly.n_parts
    words = n_words(n)
    expander = Expander(
        assembly, checkers, replace_defaults=replace_defaults, memory_budget=memory_budget
    )
    direction_dtype = _direction_dtype(len(assembly.directions))
    seen = words_of_ints([assembly.product], words)  # provisional id = row in `seen`
    # Up to DENSE_INDEX_PARTS parts a child is kept as its mask (an int32), and the nodes
    # found are flags in a table of 2^n; beyond, children are looked up by sorted keys once
    # a wave has named its new nodes, and kept as provisional ids.
    dense = n <= DENSE_INDEX_PARTS
    found = np.zeros(1 << n if dense else 0, dtype=bool)
    known = np.zeros_like(found)
    if dense:
        found[assembly.product] = known[assembly.product] = True
    frontier_ids = np.zeros(1, dtype=np.int64)
    chunks: list[_Chunk] = []
    held = 0  # bytes of the hyperarcs kept so far
    n_arcs = 0
    n_expanded = 0
    while len(frontier_ids):
        frontier = seen[frontier_ids]
        splittable = popcounts(frontier) >= 2
        frontier, frontier_ids = frontier[splittable], frontier_ids[splittable]
        wave: list[_Chunk] = []
        wave_arcs = 0
        for start in range(0, len(frontier), CHUNK_NODES):
            nodes = frontier[start : start + CHUNK_NODES]
            owner, _, base, moving, dirs = expander.split_words(nodes, held)
            if dense:
                base, moving = base[:, 0].astype(np.int32), moving[:, 0].astype(np.int32)
                found[base] = True
                found[moving] = True
            chunk = _Chunk(
                frontier_ids[start : start + CHUNK_NODES],
                np.bincount(owner, minlength=len(nodes)),
                base,
                moving,
                dirs.astype(direction_dtype),
            )
            wave.append(chunk)
            held += chunk.nbytes()
            n_arcs += len(owner)
            wave_arcs += len(owner)
            n_expanded += len(nodes)
            if progress is not None:
                progress(n_expanded, len(seen) + wave_arcs, n_arcs)
            if max_nodes is not None and _distinct_children(chunk.base) > max_nodes:
                raise _too_many(max_nodes, n_expanded, n_arcs)
        # New nodes: the children not seen before get the next provisional ids.
        if dense:
            fresh = np.flatnonzero(found & ~known)
            known[fresh] = True
            new = fresh.astype(np.uint64).reshape(-1, 1)
        else:
            children = np.concatenate(
                [np.concatenate([c.base, c.moving]) for c in wave]
                or [np.empty((0, words), dtype=np.uint64)]
            )
            order, starts = group_rows(children)
            candidates = children[order[starts]]
            new = candidates[MaskIndex(seen).find(candidates) < 0]
        frontier_ids = np.arange(len(seen), len(seen) + len(new), dtype=np.int64)
        seen = np.concatenate([seen, new])
        if not dense:
            index = MaskIndex(seen)
            for chunk in wave:
                held -= chunk.nbytes()
                chunk.base = index.find(chunk.base).astype(np.int32)
                chunk.moving = index.find(chunk.moving).astype(np.int32)
                held += chunk.nbytes()
        chunks.extend(wave)
        if max_nodes is not None and len(seen) > max_nodes:
            raise _too_many(max_nodes, n_expanded, n_arcs)
    return _build_graph(assembly, seen, chunks, dense)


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

    def nbytes(self) -> int:
        return sum(a.nbytes for a in (self.degree, self.base, self.moving, self.directions))


def _distinct_children(base: np.ndarray) -> int:
    """A lower bound on the nodes of the graph from one batch of splits: its distinct bases
    (each is a node), so `max_nodes` can stop a search before the wave ends."""
    if base.ndim == 1:
        return len(np.unique(base))
    return len(group_rows(base)[1]) if len(base) else 0


def _too_many(max_nodes: int, expanded: int, n_arcs: int) -> LimitExceeded:
    return LimitExceeded(
        f"generation stopped: more than {max_nodes} nodes found "
        f"({expanded} expanded, {n_arcs} hyperarcs so far); raise {{max_nodes}}",
        parameters=("max_nodes",),
    )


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
