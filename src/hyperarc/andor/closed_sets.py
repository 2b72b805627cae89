"""Output-sensitive enumeration of the splits of many nodes at once (seed section II).

For one direction d, the parts that can leave a node S together along d form a set closed
under "hits along d" within S: if i leaves and i hits j, j must leave too. The splits of S
along d are thus the closed sets of the blocking digraph restricted to S. They are enumerated
by placing the parts one at a time in a fixed order — a free part either joins the moving set
with all it reaches within S, or stays with all that reaches it; a part already forced by an
earlier choice has one way — which never produces a dead branch of the blocking test. Only one
direction of each opposite pair is enumerated: the complement of a closed set along d is the
moving set along -d.

Connectivity, when a checker asks for it, is tracked by the frontier states of
`hyperarc.andor.frontier` while the parts are placed. Masks are rows of 64-bit words (one
word up to 64 parts), so products of any size take the same path.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache

import numpy as np

from hyperarc.andor.frontier import (
    MAX_FRONTIER,
    Frontier,
    FrontierStates,
    open_slot_bits,
    unplaced_connected,
)
from hyperarc.errors import LimitExceeded
from hyperarc.feasibility.checkers import (
    Pruning,
)
from hyperarc.model.assembly import Assembly, bits
from hyperarc.model.masks import (
    UnionTable,
    any_bits,
    as_words,
    connected,
    lowest_bit,
    n_words,
    popcounts,
    row_keys,
    same_masks,
    words_of_ints,
)


@lru_cache(maxsize=64)
def _transitive(successors: tuple[int, ...]) -> bool:
    """Whether "i reaches j" is already "i hits j" (self-loops aside)."""
    for i, succ in enumerate(successors):
        for j in bits(succ):
            if j != i and successors[j] & ~(succ | (1 << i)):
                return False
    return True


def reach_within(nodes: np.ndarray, successors: Sequence[int], n_parts: int) -> np.ndarray:
    """``R[s, i]``: the parts reachable from part i inside node s (i itself included).

    `nodes` are rows of words; the result has shape (nodes, parts, words). Paths may only pass
    through parts of the node: a part outside it is not there to push. When the relation is
    transitive (every synthetic family, most real blocking) the direct hits are the answer;
    otherwise a bitset Floyd–Warshall over all nodes at once.
    """
    words = nodes.shape[1]
    own = words_of_ints([1 << i for i in range(n_parts)], words)
    holds = _part_bits(nodes, n_parts)
    reach = np.where(
        holds[:, :, None],
        nodes[:, None, :] & words_of_ints(list(successors), words)[None, :, :],
        np.uint64(0),
    )
    if not _transitive(tuple(successors)):
        for k in range(n_parts):
            w, b = divmod(k, 64)
            has_k = (reach[:, :, w] & np.uint64(1 << b)) != 0
            if has_k.any():
                reach |= np.where(has_k[:, :, None], reach[:, k : k + 1, :], np.uint64(0))
    reach |= np.where(holds[:, :, None], own[None, :, :], np.uint64(0))
    return reach


def _part_bits(nodes: np.ndarray, n_parts: int) -> np.ndarray:
    """``B[s, i]``: whether node s holds part i (rows of words unpacked to booleans)."""
    as_bytes = np.ascontiguousarray(nodes.astype("<u8")).view(np.uint8)
    return np.unpackbits(as_bytes, axis=1, bitorder="little")[:, :n_parts].astype(bool)


def decision_order(assembly: Assembly, pruning: Pruning) -> list[int]:
    """Parts in breadth-first order of the first connectivity graph (file order otherwise).

    Placing neighbours one after the other keeps the frontier narrow, so components close
    (and dead branches die) early.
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


class Enumeration:
    """What stays fixed while one assembly's nodes are enumerated: order, frontiers, cuts."""

    def __init__(self, assembly: Assembly, pruning: Pruning) -> None:
        n = assembly.n_parts
        self.n_parts = n
        self.words = n_words(n)
        self.order = decision_order(assembly, pruning)
        graph = pruning.connected_through[0] if pruning.connected_through else None
        self.forward = Frontier(self.order, graph, n)
        self.backward = Frontier(self.order[::-1], graph, n) if graph is not None else None
        if self.backward is not None and self.backward.width > MAX_FRONTIER:
            # The reverse sweep only tells early-settled splits apart; without it they get
            # a flood fill (a part touching every other one makes it as wide as the product).
            self.backward = None
        if self.forward.width > MAX_FRONTIER:
            # State keys pack the open slots into one integer: wider frontiers (rare: a
            # product whose contact graph has no narrow ordering) leave it to the checkers.
            graph, self.backward = None, None
            self.forward = Frontier(self.order, None, n)
        self.graph = graph
        self.table = UnionTable(graph, n) if graph is not None else None
        self.states = FrontierStates(self.forward) if graph is not None else None
        self.back_states = FrontierStates(self.backward) if self.backward else None
        self.never_cut = [words_of_ints([m], self.words)[0] for m in pruning.never_cut]
        self.n_directions = max(1, len(assembly.directions.representatives()))
        # A partial split: owner, inside, outside, frontier state, and room to grow (x2).
        self.row_bytes = 2 * (8 + 2 * 8 * self.words + 4 + 1)
        # A finished split on its way out: owner and inside, then parent, moving and the
        # direction bits, and the sort that merges directions (about six copies in all).
        self.split_bytes = 6 * (8 + 8 * self.words)


def _refuse(needed_bytes: int, budget: int, what: str) -> LimitExceeded:
    return LimitExceeded(
        f"generation stopped: {what} needs at least {needed_bytes / 2**20:,.0f} MB, more than "
        f"the memory budget of {budget / 2**20:,.0f} MB (the memory_budget of "
        "hyperarc.andor.generate)",
    )


def _unrelated_after(
    nodes: np.ndarray, down: np.ndarray, up: np.ndarray, plan: Enumeration
) -> np.ndarray:
    """``F[s, k]``: whether no part of node s placed after step k reaches another of them.

    Then every way of dealing those parts out is a closed set, so a partial split that
    reaches step k can be completed in all 2^r ways at once instead of in r more steps.
    """
    steps = plan.forward.steps
    out = np.ones((len(nodes), len(steps)), dtype=bool)
    later = np.zeros_like(nodes)  # the parts of each node placed after step k
    for k in range(len(steps) - 2, -1, -1):
        step = steps[k + 1]
        rows = np.flatnonzero((nodes[:, step.word] & step.bit) != 0)
        out[:, k] = out[:, k + 1]
        related = any_bits((down[rows, step.part] | up[rows, step.part]) & later[rows])
        out[rows, k] &= ~related
        later[rows, step.word] |= step.bit
    return out


def _deal_out(
    owner: np.ndarray, inside: np.ndarray, free: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Every ``inside | X`` for X a subset of `free`, per row: ``(owner, inside)`` rows."""
    owners, insides = [], []
    sizes = popcounts(free)
    for r in np.unique(sizes).tolist():
        group = np.flatnonzero(sizes == r)
        o, inc, rem = owner[group], inside[group], free[group].copy()
        for _ in range(r):
            low = lowest_bit(rem)
            rem ^= low
            o = np.concatenate([o, o])
            inc = np.concatenate([inc, inc | np.tile(low, (len(inc) // len(low), 1))])
        owners.append(o)
        insides.append(inc)
    return np.concatenate(owners), np.concatenate(insides)


class _Rows:
    """Partial splits stored in place with spare room: a step touches only the rows whose
    node holds the part being placed; settled rows are marked and swept out now and then."""

    def __init__(self, m: int, words: int) -> None:
        cap = max(1024, 2 * m)
        self.owner = np.zeros(cap, dtype=np.int64)
        self.inside = np.zeros((cap, words), dtype=np.uint64)
        self.outside = np.zeros((cap, words), dtype=np.uint64)
        self.state = np.zeros(cap, dtype=np.int32)
        self.alive = np.zeros(cap, dtype=bool)
        self.owner[:m] = np.arange(m)
        self.alive[:m] = True
        self.size = m
        self.live = m

    def append(
        self, owner: np.ndarray, inside: np.ndarray, outside: np.ndarray, state: np.ndarray
    ) -> np.ndarray:
        k = len(owner)
        if self.size + k > len(self.owner):
            cap = max(2 * len(self.owner), self.size + k)
            for name in ("owner", "inside", "outside", "state", "alive"):
                old = getattr(self, name)
                grown = np.zeros((cap, *old.shape[1:]), dtype=old.dtype)
                grown[: self.size] = old[: self.size]
                setattr(self, name, grown)
        at = np.arange(self.size, self.size + k)
        self.owner[at], self.inside[at], self.outside[at], self.state[at] = (
            owner,
            inside,
            outside,
            state,
        )
        self.alive[at] = True
        self.size += k
        self.live += k
        return at

    def sweep(self) -> None:
        """Drop settled rows once they are the majority."""
        if self.live * 2 >= self.size or self.size < 4096:
            return
        keep = np.flatnonzero(self.alive[: self.size])
        for name in ("owner", "inside", "outside", "state"):
            array = getattr(self, name)
            array[: len(keep)] = array[keep]
        self.alive[: len(keep)] = True
        self.alive[len(keep) : self.size] = False
        self.size = self.live = len(keep)


def closed_sets(
    nodes: np.ndarray,
    down: np.ndarray,
    up: np.ndarray,
    plan: Enumeration,
    budget: int | None = None,
    held: int = 0,
    uconn: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The proper closed sets (moving sets along one direction) of each node of `nodes`.

    `down[s, i]` / `up[s, i]` are the parts that part i reaches / that reach it within node s.
    Returns ``(owner, inside, pool_owner, pool_inside)``: splits known to satisfy the plan's
    connectivity, and splits whose connectivity still needs a flood fill (settled early, with
    disconnected unplaced parts). `budget` bounds the bytes of the partial splits plus `held`.
    `uconn` is `unplaced_connected` of `nodes` (needed with a connectivity graph).
    """
    m0, words = nodes.shape
    states = plan.states
    rows = _Rows(m0, words)
    unrelated = _unrelated_after(nodes, down, up, plan) if states is None else None
    done_o: list[np.ndarray] = []
    done_i: list[np.ndarray] = []
    pool_o: list[np.ndarray] = []
    pool_i: list[np.ndarray] = []
    done_rows = 0
    for k, step in enumerate(plan.forward.steps):
        if not rows.live:
            break
        size = rows.size
        has = rows.alive[:size] & ((nodes[rows.owner[:size], step.word] & step.bit) != 0)
        if states is not None and step.freed:
            rest = np.flatnonzero(rows.alive[:size] & ~has)
            rows.state[rest] = states.free(k, rows.state[rest])
        at = np.flatnonzero(has)
        inc, exc = rows.inside[at], rows.outside[at]
        in_o = (exc[:, step.word] & step.bit) != 0
        free = ((inc[:, step.word] & step.bit) == 0) & ~in_o
        if states is None:  # without connectivity, a forced part changes nothing
            at, inc, exc, in_o = at[free], inc[free], exc[free], in_o[free]
            free = np.ones(len(at), dtype=bool)
        if not len(at):
            continue
        fr = np.flatnonzero(free)
        if budget is not None:
            need = (rows.live + len(fr)) * plan.row_bytes + held + done_rows * plan.split_bytes
            if need > budget:
                raise _refuse(
                    need,
                    budget,
                    f"splitting {m0 // plan.n_directions} nodes ({rows.live + len(fr):,} "
                    f"partial splits after placing {k + 1} of {plan.n_parts} parts)",
                )
        o = rows.owner[at]
        joined = inc.copy()
        joined[fr] |= down[o[fr], step.part]
        stay_out = exc[fr] | up[o[fr], step.part]
        new_at = rows.append(o[fr], inc[fr], stay_out, rows.state[at[fr]])
        a_at = np.concatenate([at, new_at])
        a_owner = np.concatenate([o, o[fr]])
        a_node = nodes[a_owner]
        a_in = np.concatenate([joined, inc[fr]])
        a_out = np.concatenate([exc, stay_out])
        dead = np.zeros(len(a_at), dtype=bool)
        if states is not None:
            side = np.concatenate([in_o.astype(np.int64), np.ones(len(fr), dtype=np.int64)])
            open_slots = open_slot_bits(a_node[: len(at)], step)
            a_state = states.place(
                k,
                rows.state[a_at],
                side,
                np.concatenate([open_slots, open_slots[fr]]),
            )
            facts = states.facts()[a_state]
            unplaced = a_node & ~step.placed
            dead |= facts[:, 6] != 0
            # A side whose only component is closed is complete: the rest goes to the other.
            full_i = np.flatnonzero(facts[:, 7] != 0)
            if len(full_i):
                dead[full_i] |= any_bits(a_in[full_i] & unplaced[full_i])
                a_out[full_i] = a_node[full_i] & ~a_in[full_i]
            full_o = np.flatnonzero(facts[:, 8] != 0)
            if len(full_o):
                dead[full_o] |= any_bits(a_out[full_o] & unplaced[full_o])
                a_in[full_o] = a_node[full_o] & ~a_out[full_o]
        for m in plan.never_cut:
            dead |= any_bits(a_in & m) & any_bits(a_out & m)
        settled = same_masks(a_in | a_out, a_node)
        if states is not None:
            complete = ~any_bits(unplaced)
            to_o = ~any_bits(unplaced & ~a_out) & ~complete & ~dead
            to_i = ~any_bits(unplaced & ~a_in) & ~complete & ~dead
            accept = complete & ~dead & (facts[:, 9] != 0)
            pool = np.zeros(len(a_at), dtype=bool)
            if to_o.any() or to_i.any():
                rest_connected = (
                    uconn[a_owner, k] if uconn is not None else np.zeros(len(a_at), dtype=bool)
                )
                one_i = facts[:, 4] == 1
                one_o = facts[:, 5] == 1
                accept |= to_o & one_i & rest_connected
                accept |= to_i & one_o & rest_connected
                pool = (to_o & one_i | to_i & one_o) & ~rest_connected
            # Settled by blocking alone, with unplaced parts on both sides: cheaper to test
            # with one flood fill than to carry through the remaining steps.
            settled &= ~(dead | complete | to_o | to_i)
            pool |= settled
            retire = dead | complete | to_o | to_i | settled
            rows.state[a_at] = a_state
        else:
            accept = settled & ~dead & any_bits(a_in) & ~same_masks(a_in, a_node)
            retire = dead | settled
            pool = np.zeros(len(a_at), dtype=bool)
            assert unrelated is not None
            deal = np.flatnonzero(~retire & unrelated[a_owner, k])
            if len(deal):
                rest_free = a_node[deal] & ~(a_in[deal] | a_out[deal])
                count = int((np.int64(1) << popcounts(rest_free)).sum())
                if budget is not None:
                    need = (count + done_rows) * plan.split_bytes + held
                    if need > budget:
                        raise _refuse(
                            need,
                            budget,
                            f"splitting {m0 // plan.n_directions} nodes ({count:,} candidate "
                            f"splits along {plan.n_directions} directions)",
                        )
                d_owner, d_in = _deal_out(a_owner[deal], a_in[deal], rest_free)
                proper = any_bits(d_in) & ~same_masks(d_in, nodes[d_owner])
                if never_cut_rows := plan.never_cut:
                    d_out = nodes[d_owner] & ~d_in
                    for m in never_cut_rows:
                        proper &= ~(any_bits(d_in & m) & any_bits(d_out & m))
                done_o.append(d_owner[proper])
                done_i.append(d_in[proper])
                done_rows += int(proper.sum())
                retire[deal] = True
        if accept.any():
            done_o.append(a_owner[accept])
            done_i.append(a_in[accept])
            done_rows += int(accept.sum())
        if pool.any():
            pool_o.append(a_owner[pool])
            pool_i.append(a_in[pool])
        rows.inside[a_at], rows.outside[a_at] = a_in, a_out
        rows.alive[a_at[retire]] = False
        rows.live -= int(retire.sum())
        rows.sweep()
    assert not rows.live, "every partial split ends settled"
    return (
        _cat_index(done_o),
        _cat_words(done_i, words),
        _cat_index(pool_o),
        _cat_words(pool_i, words),
    )


def _cat_index(arrays: list[np.ndarray]) -> np.ndarray:
    return np.concatenate(arrays) if arrays else np.empty(0, dtype=np.int64)


def _cat_words(arrays: list[np.ndarray], words: int) -> np.ndarray:
    return np.concatenate(arrays) if arrays else np.empty((0, words), dtype=np.uint64)


def _merge_directions(
    owner: np.ndarray, moving: np.ndarray, bits_: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One row per (owner, moving), with the OR of its direction bits, grouped by owner.

    Up to 64 parts the rows come out in (owner, moving) order; beyond, in owner order and
    then key order.
    """
    if not len(owner):
        return owner, moving, bits_
    owner_bits = int(owner.max()).bit_length()
    if moving.shape[1] == 1:
        packed = _merge_packed(owner, moving[:, 0], bits_, owner_bits)
        if packed is not None:
            return packed
    key = row_keys(moving)
    if moving.shape[1] > 1:
        # Beyond one word the key is a hash anyway: keep its top bits beside the owner, so
        # one integer sort groups the rows (equal rows stay adjacent; the check below is
        # exact).
        key >>= np.uint64(min(owner_bits, 63))
    width = int(key.max()).bit_length()
    if owner_bits + width <= 63:
        # One integer key per row sorts faster than a two-key lexsort.
        order = np.argsort((owner.astype(np.uint64) << np.uint64(width)) | key)
    else:
        order = np.lexsort((key, owner))
    owner, moving, bits_, key = owner[order], moving[order], bits_[order], key[order]
    same = (owner[1:] == owner[:-1]) & (key[1:] == key[:-1])
    if moving.shape[1] > 1 and (same & ~(moving[1:] == moving[:-1]).all(axis=1)).any():
        order = np.lexsort((*moving.T, owner))  # a key collision: sort the words themselves
        owner, moving, bits_ = owner[order], moving[order], bits_[order]
        same = (owner[1:] == owner[:-1]) & (moving[1:] == moving[:-1]).all(axis=1)
    first = np.flatnonzero(np.r_[True, ~same])
    return owner[first], moving[first], np.bitwise_or.reduceat(bits_, first)


def _merge_packed(
    owner: np.ndarray, moving: np.ndarray, bits_: np.ndarray, owner_bits: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """`_merge_directions` for one-word masks whose owner, mask and direction bits fit in
    one 64-bit word together (None otherwise): sorting those words by value, with nothing
    to carry along, is several times faster than an argsort and the gathers after it."""
    mask_bits = int(moving.max()).bit_length()
    dir_bits = int(bits_.max()).bit_length()
    if owner_bits + mask_bits + dir_bits > 64:
        return None
    shift_d, shift_o = np.uint64(dir_bits), np.uint64(mask_bits + dir_bits)
    packed = (owner.astype(np.uint64) << shift_o) | (moving << shift_d) | bits_
    packed.sort()
    split = packed >> shift_d  # owner and mask
    first = np.flatnonzero(np.r_[True, split[1:] != split[:-1]])
    split = split[first]
    merged = np.bitwise_or.reduceat(packed & np.uint64((1 << dir_bits) - 1), first)
    owners = (split >> np.uint64(mask_bits)).astype(owner.dtype)
    masks = split & np.uint64((1 << mask_bits) - 1)
    return owners, masks.reshape(-1, 1), merged.astype(bits_.dtype)


def separable_splits(
    assembly: Assembly,
    nodes: np.ndarray,
    pruning: Pruning | None = None,
    *,
    plan: Enumeration | None = None,
    budget: int | None = None,
    held: int = 0,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every split of each node that declared blocking allows along some direction.

    `nodes` are masks (public shape or rows of words). Returns ``(parent, moving,
    directions)``: one row per distinct split, `parent` indexing `nodes`, `moving` (rows of
    words) excluding the parent's lowest part, `directions` the bits of the directions along
    which `moving` leaves the rest. With `pruning`, splits violating its first connectivity
    graph or its never-cut groups are left out, and the others satisfy them.
    """
    pruning = pruning or Pruning()
    plan = plan or Enumeration(assembly, pruning)
    n = assembly.n_parts
    words = as_words(nodes, n)
    hits = assembly.hits
    opposite = assembly.directions.opposite
    low = lowest_bit(words)
    reps = assembly.directions.representatives()
    m = len(words)
    if not reps or not m:
        return (
            np.empty(0, dtype=np.int64),
            np.empty((0, words.shape[1]), np.uint64),
            np.empty(0, dtype=np.uint64),
        )
    # All directions in one enumeration: row v is node v % m along direction reps[v // m],
    # so each placing step costs one round of array operations for every direction.
    down = np.concatenate([reach_within(words, hits[d], n) for d in reps])
    up = np.concatenate([reach_within(words, hits[opposite[d]], n) for d in reps])
    virtual = np.tile(words, (len(reps), 1))
    uconn = None
    if plan.backward is not None:
        assert plan.back_states is not None
        uconn = unplaced_connected(words, plan.order, plan.back_states)
        uconn = np.tile(uconn, (len(reps), 1))
    owner, sets, pool_owner, pool_sets = closed_sets(virtual, down, up, plan, budget, held, uconn)
    del down, up
    if len(pool_owner):
        assert plan.table is not None
        ok = connected(pool_sets, plan.table)
        ok &= connected(virtual[pool_owner] & ~pool_sets, plan.table)
        owner = np.concatenate([owner, pool_owner[ok]])
        sets = np.concatenate([sets, pool_sets[ok]])
    along, owner = np.divmod(owner, m)
    parent = words[owner]
    holds_low = any_bits(sets & low[owner])
    moving = np.where(holds_low[:, None], parent ^ sets, sets)
    bit_d = np.array([1 << d for d in reps], dtype=np.uint64)[along]
    bit_o = np.array([1 << opposite[d] for d in reps], dtype=np.uint64)[along]
    return _merge_directions(owner, moving, np.where(holds_low, bit_o, bit_d))
