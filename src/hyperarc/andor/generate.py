"""Generation of the complete AND/OR graph by backward (disassembly) search, seed section II.

Starting from the whole product, every node is split in every feasible way; the children
become nodes in turn. Nodes are expanded level by level in decreasing size, so that when a
level is expanded every node of that size has already been found (all its parents are
larger).

Output-sensitive enumeration. For one direction d, the parts that can leave a node S
together along d form a set closed under "hits along d" within S: if i leaves and i hits j,
j must leave too. The splits of S along d are thus the closed sets of the blocking digraph
restricted to S. They are enumerated by deciding the parts one at a time — a part either
joins the moving set with all it reaches within S, or stays with all that reaches it — which
never produces a dead branch, so the work is linear in the number of closed sets times the
number of parts, instead of 2^|S| per node. All nodes of a level and all their partial
decisions are processed together as numpy arrays. Only one direction of each opposite pair is
enumerated: the complement of a closed set along d is the moving set along -d.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from hyperarc.andor.graph import AndOrGraph
from hyperarc.errors import LimitExceeded
from hyperarc.feasibility.checkers import (
    CheckerChain,
    Pruning,
    SplitBatch,
    SplitChecker,
    combined_pruning,
    resolve_checkers,
)
from hyperarc.model.assembly import Assembly, bits
from hyperarc.model.masks import (
    UnionTable,
    as_masks,
    lowest_bit,
    mask_dtype,
    mask_scalar,
    popcounts,
    reaches_all,
    unique_masks,
    zeros,
)

ProgressCallback = Callable[[int, int, int], None]
"""Called as ``progress(nodes_expanded, nodes_found, hyperarcs)`` after each batch of nodes;
`nodes_found` is approximate within a wave (exact once the wave ends)."""

# Nodes expanded together; bounds the memory of one batch of partial enumerations.
CHUNK_NODES = 2048


def _bit(k: int, dtype: np.dtype) -> int | np.uint64:
    return mask_scalar(1 << k, dtype)


def _unique(masks: np.ndarray) -> np.ndarray:
    if masks.dtype.kind == "O":
        return unique_masks(masks)[0]
    return np.unique(masks)  # without the inverse: cheaper on millions of masks


def reach_within(nodes: np.ndarray, successors: Sequence[int], n_parts: int) -> np.ndarray:
    """``R[s, i]``: the parts reachable from part i inside node s (i itself included).

    Paths may only pass through parts of the node: a part outside it is not there to push.
    Bitset Floyd–Warshall over all nodes at once.
    """
    if nodes.dtype.kind == "O":
        return _reach_within_words(nodes, successors, n_parts)
    reach = np.empty((len(nodes), n_parts), dtype=np.uint64)
    for i in range(n_parts):
        inside = (nodes & _bit(i, nodes.dtype)) != 0
        reach[:, i] = np.where(inside, nodes & np.uint64(successors[i]), np.uint64(0))
    for k in range(n_parts):
        has_k = (reach & _bit(k, nodes.dtype)) != 0
        if has_k.any():
            reach = np.where(has_k, reach | reach[:, k : k + 1], reach)
    for i in range(n_parts):
        reach[:, i] |= nodes & _bit(i, nodes.dtype)
    return reach


_WORD = (1 << 64) - 1


def _reach_within_words(nodes: np.ndarray, successors: Sequence[int], n_parts: int) -> np.ndarray:
    """`reach_within` for Python-integer masks, computed on 64-bit words.

    Element-wise operations on object arrays cost a Python call each; splitting the masks
    into words keeps the n^2 Floyd–Warshall steps in machine integers, and only the result is
    joined back into Python integers.
    """
    words = -(-n_parts // 64)
    succ = np.empty(n_parts, dtype=object)
    succ[:] = [int(x) for x in successors]
    node_w = np.stack([((nodes >> (64 * w)) & _WORD).astype(np.uint64) for w in range(words)], 1)
    succ_w = np.stack([((succ >> (64 * w)) & _WORD).astype(np.uint64) for w in range(words)], 1)
    reach = np.zeros((len(nodes), n_parts, words), dtype=np.uint64)
    inside = np.empty((len(nodes), n_parts), dtype=bool)
    for i in range(n_parts):
        w, b = divmod(i, 64)
        inside[:, i] = ((node_w[:, w] >> np.uint64(b)) & np.uint64(1)).astype(bool)
        reach[inside[:, i], i] = node_w[inside[:, i]] & succ_w[i]
    for k in range(n_parts):
        w, b = divmod(k, 64)
        has_k = ((reach[:, :, w] >> np.uint64(b)) & np.uint64(1)).astype(bool)
        if has_k.any():
            reach |= np.where(has_k[:, :, None], reach[:, k : k + 1, :], np.uint64(0))
    for i in range(n_parts):
        w, b = divmod(i, 64)
        reach[inside[:, i], i, w] |= np.uint64(1 << b)
    joined = reach[:, :, 0].astype(object)
    for w in range(1, words):
        joined = joined | (reach[:, :, w].astype(object) << (64 * w))
    return joined


def decision_order(assembly: Assembly, pruning: Pruning) -> list[int]:
    """Parts in breadth-first order of the first connectivity graph (file order otherwise).

    Deciding neighbours one after the other lets the connectivity pruning bite early.
    """
    n = assembly.n_parts
    if not pruning.connected_through:
        return list(range(n))
    neighbours = pruning.connected_through[0]
    order: list[int] = []
    seen = 0
    for start in range(n):
        if seen >> start & 1:
            continue
        queue = [start]
        seen |= 1 << start
        while queue:
            part = queue.pop(0)
            order.append(part)
            for other in bits(neighbours[part] & ~seen):
                seen |= 1 << other
                queue.append(other)
    return order


class _Pruner:
    """Rejects partial splits that no completion could make feasible (see `Pruning`)."""

    def __init__(self, assembly: Assembly, pruning: Pruning, dtype: np.dtype) -> None:
        self.tables = [UnionTable(g, assembly.n_parts) for g in pruning.connected_through]
        self.never_cut = [mask_scalar(m, dtype) for m in pruning.never_cut]

    def __bool__(self) -> bool:
        return bool(self.tables or self.never_cut)

    def keep(self, node: np.ndarray, inside: np.ndarray, outside: np.ndarray) -> np.ndarray:
        ok = np.ones(len(node), dtype=bool)
        for m in self.never_cut:
            ok &= ~(((inside & m) != 0) & ((outside & m) != 0))
        for table in self.tables:
            # Each side must lie within one connected piece of what the other side leaves.
            for side, other in ((inside, outside), (outside, inside)):
                rows = np.flatnonzero(ok & (side != 0))
                if not len(rows):
                    continue
                region = node[rows] & ~other[rows]
                ok[rows[~reaches_all(side[rows], region, table)]] = False
        return ok


def closed_sets(
    nodes: np.ndarray,
    successors: Sequence[int],
    predecessors: Sequence[int],
    n_parts: int,
    order: Sequence[int] | None = None,
    pruner: _Pruner | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """All sets C within each node that are closed under `successors` (restricted to it).

    Returns ``(owner, sets)``: for each closed set, the index of its node in `nodes`.
    The empty set and the whole node are included unless `pruner` rejects them; `pruner`
    drops partial decisions that cannot end in a feasible split.
    """
    dtype = nodes.dtype
    down = reach_within(nodes, successors, n_parts)
    up = reach_within(nodes, predecessors, n_parts)
    owner = np.arange(len(nodes), dtype=np.int64)
    inside = zeros(len(nodes), n_parts)
    outside = zeros(len(nodes), n_parts)
    for i in order if order is not None else range(n_parts):
        bit = _bit(i, dtype)
        undecided = ((nodes[owner] & bit) != 0) & (((inside | outside) & bit) == 0)
        if not undecided.any():
            continue
        rows = np.flatnonzero(undecided)
        o = owner[rows]
        inc, exc = inside[rows], outside[rows]
        joined = inc | down[o, i]
        ok_join = (joined & exc) == 0
        stayed = exc | up[o, i]
        ok_stay = (stayed & inc) == 0
        keep = ~undecided
        owner = np.concatenate([owner[keep], o[ok_join], o[ok_stay]])
        inside = _concat([inside[keep], joined[ok_join], inc[ok_stay]], dtype)
        outside = _concat([outside[keep], exc[ok_join], stayed[ok_stay]], dtype)
        if pruner:
            alive = pruner.keep(nodes[owner], inside, outside)
            owner, inside, outside = owner[alive], inside[alive], outside[alive]
    return owner, inside


def separable_splits(
    assembly: Assembly, nodes: np.ndarray, pruning: Pruning | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every split of each node that declared blocking allows along some direction.

    Returns ``(parent, moving, directions)`` arrays, one row per distinct split, where
    `moving` excludes the parent's lowest part and `directions` has the bits of the
    directions along which `moving` leaves the rest. With `pruning`, splits violating its
    necessary conditions may be left out early (the checkers reject them anyway).
    """
    pruning = pruning or Pruning()
    order = decision_order(assembly, pruning)
    pruner = _Pruner(assembly, pruning, nodes.dtype)
    n = assembly.n_parts
    dtype = nodes.dtype
    hits = assembly.hits
    opposite = assembly.directions.opposite
    low = lowest_bit(nodes)
    parents, movers, dirs = [], [], []
    for d in assembly.directions.representatives():
        owner, sets = closed_sets(nodes, hits[d], hits[opposite[d]], n, order, pruner)
        parent = nodes[owner]
        proper = (sets != 0) & (sets != parent)
        owner, sets, parent = owner[proper], sets[proper], parent[proper]
        holds_low = (sets & low[owner]) != 0
        moving = np.where(holds_low, parent ^ sets, sets)
        bit_d, bit_o = np.uint64(1 << d), np.uint64(1 << opposite[d])
        parents.append(owner)
        movers.append(moving)
        dirs.append(np.where(holds_low, bit_o, bit_d))
    if not parents:
        empty = np.empty(0, dtype=np.int64)
        return empty, zeros(0, n), np.empty(0, dtype=np.uint64)
    owner = np.concatenate(parents)
    moving = np.concatenate(movers) if dtype.kind != "O" else _concat_obj(movers)
    bits = np.concatenate(dirs)
    return _merge_directions(owner, moving, bits)


def _concat_obj(arrays: list[np.ndarray]) -> np.ndarray:
    out = np.empty(sum(len(a) for a in arrays), dtype=object)
    if len(out):
        out[:] = [x for a in arrays for x in a]
    return out


def _merge_directions(
    owner: np.ndarray, moving: np.ndarray, bits: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One row per (owner, moving), with the OR of its direction bits."""
    if not len(owner):
        return owner, moving, bits
    if moving.dtype.kind == "O":
        merged: dict[tuple[int, int], int] = {}
        for o, m, b in zip(owner.tolist(), moving.tolist(), bits.tolist(), strict=True):
            merged[(o, m)] = merged.get((o, m), 0) | b
        keys = sorted(merged)
        out_m = np.empty(len(keys), dtype=object)
        out_m[:] = [k[1] for k in keys]
        return (
            np.array([k[0] for k in keys], dtype=np.int64),
            out_m,
            np.array([merged[k] for k in keys], dtype=np.uint64),
        )
    width = int(moving.max()).bit_length()
    if int(owner.max()).bit_length() + width <= 63:
        # One integer key per row sorts faster than a two-key lexsort.
        key = (owner.astype(np.uint64) << np.uint64(width)) | moving
        order = np.argsort(key)
    else:
        order = np.lexsort((moving, owner))
    owner, moving, bits = owner[order], moving[order], bits[order]
    start = np.ones(len(owner), dtype=bool)
    start[1:] = (owner[1:] != owner[:-1]) | (moving[1:] != moving[:-1])
    first = np.flatnonzero(start)
    return owner[first], moving[first], np.bitwise_or.reduceat(bits, first)


@dataclass(frozen=True, eq=False)
class Splits:
    """The feasible splits of a batch of nodes: one row per hyperarc.

    `owner` is the index of each row's node in the batch given to `expand`; `parent`, `base`
    and `moving` are masks (``parent = base | moving``, `base` holds the parent's lowest part)
    and `directions` the bits of the directions along which `moving` leaves `base`. Rows of
    one node are contiguous and in the order of the batch.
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
    """

    def __init__(
        self,
        assembly: Assembly,
        checkers: Sequence[SplitChecker] | None = None,
        *,
        replace_defaults: bool = False,
    ) -> None:
        self.assembly = assembly
        self.checkers = resolve_checkers(assembly, checkers, replace_defaults=replace_defaults)
        self.chain = CheckerChain(self.checkers)
        self.pruning = combined_pruning(assembly, self.checkers)
        self.dtype = mask_dtype(assembly.n_parts)

    def __call__(self, nodes: np.ndarray | Sequence[int]) -> Splits:
        if not isinstance(nodes, np.ndarray) or nodes.dtype != self.dtype:
            nodes = as_masks([int(m) for m in nodes], self.assembly.n_parts)
        owner, moving, dirs = separable_splits(self.assembly, nodes, self.pruning)
        parent = nodes[owner]
        base = parent ^ moving
        dirs = self.chain.admit(self.assembly, SplitBatch(parent, base, moving, dirs))
        keep = dirs != 0
        return Splits(owner[keep], parent[keep], base[keep], moving[keep], dirs[keep])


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
) -> AndOrGraph:
    """The complete AND/OR graph of `assembly` (seed section II).

    Every separable split is tested by the assembly's attachment and stability rules and
    then by `checkers` (preconditions of your own, see `hyperarc.feasibility`); with
    `replace_defaults`, `checkers` are the only preconditions. `max_nodes`
    stops the search with `LimitExceeded` once more nodes than that have been found; it is
    checked after each wave of expansion, so one wave may run past it.

    >>> from hyperarc.synthetic import chain
    >>> graph = generate(chain(4))  # connected runs of discs: 4*5/2 nodes
    >>> graph.n_nodes, graph.n_hyperarcs
    (10, 10)
    """
    n = assembly.n_parts
    dtype = mask_dtype(n)
    expander = Expander(assembly, checkers, replace_defaults=replace_defaults)
    seen = as_masks([assembly.product], n)
    frontier = seen
    arc_parent: list[np.ndarray] = []
    arc_moving: list[np.ndarray] = []
    arc_dirs: list[np.ndarray] = []
    expanded = 0
    n_arcs = 0
    dense = np.zeros(1 << n, dtype=bool) if n <= DENSE_INDEX_PARTS else None
    # Waves: expand every node found in the previous wave together, so the number of rounds
    # is the depth of the graph rather than the number of parts.
    while len(frontier):
        splittable = frontier[popcounts(frontier) >= 2]
        found: list[np.ndarray] = []
        for start in range(0, len(splittable), CHUNK_NODES):
            chunk = splittable[start : start + CHUNK_NODES]
            splits = expander(chunk)
            arc_parent.append(splits.parent)
            arc_moving.append(splits.moving)
            arc_dirs.append(splits.directions)
            n_arcs += len(splits)
            if dense is not None:
                dense[splits.base.astype(np.int64)] = True
                dense[splits.moving.astype(np.int64)] = True
            else:
                found.append(_unique(_concat([splits.base, splits.moving], dtype)))
            expanded += len(chunk)
            if progress is not None:
                progress(expanded, len(seen) + sum(len(f) for f in found), n_arcs)
        if dense is not None:
            # Marks in a table of 2^n flags replace sorting and set differences.
            dense[seen.astype(np.int64)] = False
            frontier = np.flatnonzero(dense).astype(np.uint64)
            dense[frontier.astype(np.int64)] = False
        else:
            frontier = _new_masks(_unique(_concat(found, dtype)), seen)
        seen = _unique(_concat([seen, frontier], dtype))
        if max_nodes is not None and len(seen) > max_nodes:
            raise LimitExceeded(
                f"generation stopped: more than {max_nodes} nodes found "
                f"({expanded} expanded, {n_arcs} hyperarcs so far); raise {{max_nodes}}",
                parameters=("max_nodes",),
            )
    return _build_graph(assembly, seen, arc_parent, arc_moving, arc_dirs, dtype)


def _new_masks(candidates: np.ndarray, seen: np.ndarray) -> np.ndarray:
    """The masks of `candidates` (unique) that are not in `seen` (unique, sorted)."""
    if candidates.dtype.kind == "O":
        known = set(seen.tolist())
        fresh = [m for m in candidates.tolist() if m not in known]
        out = np.empty(len(fresh), dtype=object)
        out[:] = fresh
        return out
    return np.setdiff1d(candidates, seen, assume_unique=True)


def _concat(arrays: list[np.ndarray], dtype: np.dtype) -> np.ndarray:
    if dtype.kind == "O":
        return _concat_obj(arrays)
    if not arrays:
        return np.empty(0, dtype=np.uint64)
    return np.concatenate(arrays)


# Up to this many parts, node indices are looked up in a dense table of 2^n entries (a few
# MB at most); beyond, by binary search in the sorted node masks.
DENSE_INDEX_PARTS = 20


def _group_by_parent(parent: np.ndarray) -> np.ndarray:
    """A permutation putting hyperarcs in parent order, keeping each parent's own order.

    The generator emits each parent's hyperarcs as one contiguous run, so it is enough to
    order the runs, not the hyperarcs.
    """
    if not len(parent):
        return np.arange(0)
    starts = np.flatnonzero(np.r_[True, parent[1:] != parent[:-1]])
    lengths = np.diff(np.r_[starts, len(parent)])
    if len(np.unique(parent[starts])) != len(starts):  # runs split: fall back to a sort
        return np.argsort(parent, kind="stable")
    run_order = np.argsort(parent[starts], kind="stable")
    sorted_starts, sorted_lengths = starts[run_order], lengths[run_order]
    run_begin = np.cumsum(sorted_lengths) - sorted_lengths
    return np.repeat(sorted_starts - run_begin, sorted_lengths) + np.arange(len(parent))


def _build_graph(
    assembly: Assembly,
    nodes: np.ndarray,
    arc_parent: list[np.ndarray],
    arc_moving: list[np.ndarray],
    arc_dirs: list[np.ndarray],
    dtype: np.dtype,
) -> AndOrGraph:
    # Product first, then decreasing size: every hyperarc points to higher indices.
    node_masks = nodes[np.lexsort((np.arange(len(nodes)), -popcounts(nodes)))]
    parent = _concat(arc_parent, dtype)
    moving = _concat(arc_moving, dtype)
    dirs = np.concatenate(arc_dirs) if arc_dirs else np.empty(0, dtype=np.uint64)
    base = parent ^ moving if len(parent) else parent
    if dtype.kind == "O":
        index = {int(m): k for k, m in enumerate(node_masks)}

        def ids(masks: np.ndarray) -> np.ndarray:
            return np.fromiter((index[int(m)] for m in masks), dtype=np.int64, count=len(masks))
    elif assembly.n_parts <= DENSE_INDEX_PARTS:
        table = np.full(1 << assembly.n_parts, -1, dtype=np.int32)
        table[node_masks.astype(np.int64)] = np.arange(len(node_masks))

        def ids(masks: np.ndarray) -> np.ndarray:
            return table[masks.astype(np.int64)].astype(np.int64)
    else:
        order = np.argsort(node_masks, kind="stable")
        sorted_masks = node_masks[order]

        def ids(masks: np.ndarray) -> np.ndarray:
            return order[np.searchsorted(sorted_masks, masks)].astype(np.int64)

    p_id, b_id, m_id = ids(parent), ids(base), ids(moving)
    arc_order = _group_by_parent(p_id)
    p_id, b_id, m_id, dirs = p_id[arc_order], b_id[arc_order], m_id[arc_order], dirs[arc_order]
    offsets = np.zeros(len(node_masks) + 1, dtype=np.int64)
    np.cumsum(np.bincount(p_id, minlength=len(node_masks)), out=offsets[1:])
    return AndOrGraph(
        assembly=assembly,
        node_masks=node_masks,
        arc_parent=p_id,
        arc_base=b_id,
        arc_moving=m_id,
        arc_directions=dirs.astype(np.uint64),
        arc_offsets=offsets,
    )
