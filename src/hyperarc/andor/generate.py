"""Generation of the complete AND/OR graph by backward (disassembly) search, seed section II.

Starting from the whole product, every node is split in every feasible way; the children
become nodes in turn. Nodes are expanded in waves: every node found in one round is expanded
in the next, all together as numpy arrays.

Output-sensitive enumeration. For one direction d, the parts that can leave a node S
together along d form a set closed under "hits along d" within S: if i leaves and i hits j,
j must leave too. The splits of S along d are thus the closed sets of the blocking digraph
restricted to S. They are enumerated by placing the parts one at a time in a fixed order —
a free part either joins the moving set with all it reaches within S, or stays with all that
reaches it; a part already forced by an earlier choice has one way — which never produces a
dead branch of the blocking test. Only one direction of each opposite pair is enumerated:
the complement of a closed set along d is the moving set along -d.

Connectivity, when a checker asks that both sides be connected through a graph (stability
through contacts), is tracked while parts are placed, as in frontier-based enumeration of
connected subgraphs: the placed parts that still have unplaced neighbours (the frontier) carry
a label naming their component within their side. When a component loses its last unplaced
neighbour it is closed: a side with a closed component and anything else is dead at once, a
side whose only component is closed is complete (every unplaced part goes to the other side),
and a split whose parts are all placed is connected by construction, so no flood fill runs at
the end. A split settled early (every unplaced part forced to one side) is connected when that
side's unplaced parts are; that is read from a second frontier sweep in the reverse order.

Masks are rows of 64-bit words (one word up to 64 parts), so products of any size take the
same path.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from hyperarc.andor.graph import AndOrGraph
from hyperarc.errors import LimitExceeded, check_integer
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
    MaskIndex,
    UnionTable,
    any_bits,
    as_words,
    connected,
    group_rows,
    lowest_bit,
    n_words,
    popcounts,
    public_masks,
    row_keys,
    same_masks,
    words_of_ints,
)

ProgressCallback = Callable[[int, int, int], None]
"""Called as ``progress(nodes_expanded, nodes_found, hyperarcs)`` after each batch of nodes;
`nodes_found` is approximate within a wave (exact once the wave ends)."""

# Nodes expanded together; bounds the memory of one batch of partial enumerations.
CHUNK_NODES = 2048

DEFAULT_MEMORY_BUDGET = 2**30
"""Bytes the generator may hold in partial splits and hyperarcs (1 GiB) unless told otherwise."""

# Largest dense move table per step (entries) before falling back to a dictionary.
DENSE_MOVES = 1 << 18

# Widest frontier (parts placed with unplaced neighbours) tracked by frontier states.
MAX_FRONTIER = 24

# Up to this many parts, node indices are looked up in a dense table of 2^n entries (a few
# MB at most); beyond, by sorted keys (`MaskIndex`).
DENSE_INDEX_PARTS = 20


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


@dataclass(frozen=True, eq=False)
class _Step:
    """Placing one part: where its bit is, and how the frontier changes (see `_Frontier`)."""

    part: int
    word: int
    bit: np.uint64
    placed: np.ndarray  # (words,) every part placed once this step is done
    slot: int = -1  # the part's frontier slot
    joins: tuple[int, ...] = ()  # slots of its neighbours placed before it
    watched: tuple[int, ...] = ()  # slots occupied once it is placed
    later: np.ndarray | None = None  # (len(watched), words): their still unplaced neighbours
    freed: tuple[int, ...] = ()  # slots whose part has no unplaced neighbour left


class _Frontier:
    """The steps of placing parts in `order`, with the frontier of `neighbours` along them.

    A placed part occupies a slot while it has unplaced neighbours; slots are reused, so the
    label arrays are as wide as the widest frontier (1 or 2 for a chain, about a side for a
    grid).
    """

    def __init__(
        self, order: Sequence[int], neighbours: Sequence[int] | None, n_parts: int
    ) -> None:
        words = n_words(n_parts)
        steps: list[_Step] = []
        placed = 0
        if neighbours is None:
            for p in order:
                placed |= 1 << p
                steps.append(_step_bits(p, placed, words))
            self.steps, self.width = steps, 0
            return
        pos = {p: k for k, p in enumerate(order)}
        last = {p: max([pos[q] for q in bits(neighbours[p])] + [pos[p]]) for p in order}
        slot: dict[int, int] = {}
        free: list[int] = []
        occupied: list[int] = []
        width = 0
        for k, p in enumerate(order):
            if free:
                slot[p] = free.pop()
            else:
                slot[p], width = width, width + 1
            placed |= 1 << p
            occupied.append(p)
            base = _step_bits(p, placed, words)
            leaving = [q for q in occupied if last[q] == k]
            steps.append(
                _Step(
                    base.part,
                    base.word,
                    base.bit,
                    base.placed,
                    slot=slot[p],
                    joins=tuple(slot[q] for q in bits(neighbours[p]) if pos[q] < k),
                    watched=tuple(slot[q] for q in occupied),
                    later=words_of_ints([neighbours[q] & ~placed for q in occupied], words),
                    freed=tuple(slot[q] for q in leaving),
                )
            )
            occupied = [q for q in occupied if last[q] > k]
            free.extend(slot[q] for q in leaving)
        self.steps, self.width = steps, width


def _step_bits(part: int, placed: int, words: int) -> _Step:
    w, b = divmod(part, 64)
    return _Step(part, w, np.uint64(1 << b), words_of_ints([placed], words)[0])


class _FrontierStates:
    """Frontier states along one `_Frontier`, numbered as they are met, with their moves.

    A state says, for each frontier slot, whether it holds a placed part of the row's node,
    on which side, and which slots share a component; plus how many inside and outside
    components have closed (no unplaced neighbour left in the node), counted up to 2. Rows
    of partial splits carry only a state number: a placing step maps (state, side of the new
    part, which slots still have unplaced neighbours in the node) to the next state through a
    table filled on first use, so the cost per row is a few array look-ups whatever the
    frontier's width. Distinct states stay few (partitions of a narrow frontier).
    """

    def __init__(self, frontier: _Frontier) -> None:
        self.frontier = frontier
        self.width = frontier.width
        empty = (-1,) * self.width + (0, 0)
        self.states: list[tuple[int, ...]] = [empty]
        self.number: dict[tuple[int, ...], int] = {empty: 0}
        self.moves: list[dict[int, int]] = [{} for _ in frontier.steps]
        self.frees: list[dict[int, int]] = [{} for _ in frontier.steps]
        self._facts = np.zeros((0, 11), dtype=np.int64)
        self._luts: list[np.ndarray | None] = [None for _ in frontier.steps]

    def _id(self, slots: list[int], closed_in: int, closed_out: int) -> int:
        relabel: dict[int, int] = {}
        canon = []
        for e in slots:
            if e < 0:
                canon.append(-1)
                continue
            label = relabel.setdefault(e >> 1, len(relabel))
            canon.append(2 * label + (e & 1))
        key = (*canon, min(closed_in, 2), min(closed_out, 2))
        found = self.number.get(key)
        if found is None:
            found = self.number[key] = len(self.states)
            self.states.append(key)
        return found

    def _place(self, state: int, k: int, side: int, open_slots: int) -> int:
        step = self.frontier.steps[k]
        w = self.width
        slots = list(self.states[state][:w])
        closed = list(self.states[state][w:])
        fresh = 2 * (w + 1) + side  # a label no slot uses yet
        merged = {slots[t] for t in step.joins if slots[t] >= 0 and slots[t] & 1 == side}
        slots = [fresh if e in merged else e for e in slots]
        slots[step.slot] = fresh
        for label in {e for e in slots if e >= 0}:
            members = [u for u in range(w) if slots[u] == label]
            if not any(open_slots >> u & 1 for u in members):
                closed[label & 1] += 1
                for u in members:
                    slots[u] = -1
        for u in step.freed:
            slots[u] = -1
        return self._id(slots, *closed)

    def _free(self, state: int, k: int) -> int:
        w = self.width
        slots = list(self.states[state][:w])
        for u in self.frontier.steps[k].freed:
            slots[u] = -1
        return self._id(slots, *self.states[state][w:])

    def place(
        self, k: int, state: np.ndarray, side: np.ndarray, open_slots: np.ndarray
    ) -> np.ndarray:
        """Next state of each row once step k's part joins `side` (0 inside, 1 outside)."""
        key = (state.astype(np.int64) * 2 + side) << np.int64(self.width)
        key |= open_slots.astype(np.int64)
        span = len(self.states) * (2 << self.width)
        if span > DENSE_MOVES:
            return self._apply(key, self.moves[k], lambda c: self._move(k, c))
        # A dense table per step, grown with the states: one gather per row, and Python only
        # for the (state, side, open slots) combinations not met before.
        lut = self._luts[k]
        if lut is None or len(lut) < span:
            grown = np.full(max(span, 2 * len(lut) if lut is not None else span), -1, np.int32)
            if lut is not None:
                grown[: len(lut)] = lut
            lut = self._luts[k] = grown
        found = lut[key]
        missing = found < 0
        if missing.any():
            for c in np.unique(key[missing]).tolist():
                lut[c] = self._move(k, c)
            found = lut[key]
        return found

    def _move(self, k: int, c: int) -> int:
        w = self.width
        return self._place(c >> (w + 1), k, c >> w & 1, c & ((1 << w) - 1))

    def free(self, k: int, state: np.ndarray) -> np.ndarray:
        """Each row's state once step k's leaving slots are forgotten (its part not placed).

        Only rows whose state holds one of those slots change.
        """
        freed = self.frontier.steps[k].freed
        if not freed or not len(state):
            return state
        gone = sum(1 << u for u in freed)
        touched = np.flatnonzero(self.facts()[state, 10] & gone)
        if not len(touched):
            return state
        out = state.copy()
        out[touched] = self._apply(
            state[touched].astype(np.int64), self.frees[k], lambda c: self._free(int(c), k)
        )
        return out

    @staticmethod
    def _apply(key: np.ndarray, cache: dict[int, int], move) -> np.ndarray:
        distinct, inverse = np.unique(key, return_inverse=True)
        result = np.empty(len(distinct), dtype=np.int32)
        for j, c in enumerate(distinct.tolist()):
            found = cache.get(c)
            if found is None:
                found = cache[c] = move(c)
            result[j] = found
        return result[inverse.reshape(-1)]

    def facts(self) -> np.ndarray:
        """Per state: closed inside, closed outside, open inside, open outside, components
        inside, components outside (closed plus distinct frontier labels), dead (a closed
        component beside another of its side), inside complete, outside complete, and both
        sides one closed component, and the bits of the occupied slots."""
        if len(self._facts) < len(self.states):
            w = self.width
            rows = []
            for st in self.states[len(self._facts) :]:
                slots, (ci, co) = st[:w], st[w:]
                labels = {e for e in slots if e >= 0}
                li = sum(1 for e in labels if e & 1 == 0)
                lo = len(labels) - li
                dead = ci >= 2 or co >= 2 or (ci == 1 and li > 0) or (co == 1 and lo > 0)
                full_i = ci == 1 and li == 0
                full_o = co == 1 and lo == 0
                both_one = ci == 1 and co == 1
                occupied = sum(1 << u for u, e in enumerate(slots) if e >= 0)
                fact = [ci, co, li > 0, lo > 0, ci + li, co + lo, dead, full_i, full_o, both_one]
                rows.append((*fact, occupied))
            self._facts = np.concatenate([self._facts, np.array(rows, dtype=np.int64)])
        return self._facts


def _open_slots(nodes: np.ndarray, step: _Step) -> np.ndarray:
    """Bits of the frontier slots whose part still has an unplaced neighbour in each node."""
    out = np.zeros(len(nodes), dtype=np.int64)
    assert step.later is not None
    for j, s in enumerate(step.watched):
        out |= any_bits(nodes & step.later[j]).astype(np.int64) << np.int64(s)
    return out


def _unplaced_connected(
    nodes: np.ndarray, order: Sequence[int], states: _FrontierStates
) -> np.ndarray:
    """``C[s, k]``: whether the parts of node s placed after step k induce a connected graph.

    One frontier sweep in the reverse order over the nodes (not over partial splits).
    """
    n = len(order)
    out = np.ones((len(nodes), n), dtype=bool)
    state = np.zeros(len(nodes), dtype=np.int32)
    for j, step in enumerate(states.frontier.steps):
        has = (nodes[:, step.word] & step.bit) != 0
        rows = np.flatnonzero(has)
        rest = np.flatnonzero(~has)
        if len(rows):
            zero = np.zeros(len(rows), dtype=np.int64)
            state[rows] = states.place(j, state[rows], zero, _open_slots(nodes[rows], step))
        state[rest] = states.free(j, state[rest])
        k = n - 2 - j
        if k >= 0:
            out[:, k] = states.facts()[state, 4] <= 1
    return out


class _Enumeration:
    """What stays fixed while one assembly's nodes are enumerated: order, frontiers, cuts."""

    def __init__(self, assembly: Assembly, pruning: Pruning) -> None:
        n = assembly.n_parts
        self.n_parts = n
        self.words = n_words(n)
        self.order = decision_order(assembly, pruning)
        graph = pruning.connected_through[0] if pruning.connected_through else None
        self.forward = _Frontier(self.order, graph, n)
        self.backward = _Frontier(self.order[::-1], graph, n) if graph is not None else None
        if self.backward is not None and self.backward.width > MAX_FRONTIER:
            # The reverse sweep only tells early-settled splits apart; without it they get
            # a flood fill (a part touching every other one makes it as wide as the product).
            self.backward = None
        if self.forward.width > MAX_FRONTIER:
            # State keys pack the open slots into one integer: wider frontiers (rare: a
            # product whose contact graph has no narrow ordering) leave it to the checkers.
            graph, self.backward = None, None
            self.forward = _Frontier(self.order, None, n)
        self.graph = graph
        self.table = UnionTable(graph, n) if graph is not None else None
        self.states = _FrontierStates(self.forward) if graph is not None else None
        self.back_states = _FrontierStates(self.backward) if self.backward else None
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
    nodes: np.ndarray, down: np.ndarray, up: np.ndarray, plan: _Enumeration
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
    plan: _Enumeration,
    budget: int | None = None,
    held: int = 0,
    uconn: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The proper closed sets (moving sets along one direction) of each node of `nodes`.

    `down[s, i]` / `up[s, i]` are the parts that part i reaches / that reach it within node s.
    Returns ``(owner, inside, pool_owner, pool_inside)``: splits known to satisfy the plan's
    connectivity, and splits whose connectivity still needs a flood fill (settled early, with
    disconnected unplaced parts). `budget` bounds the bytes of the partial splits plus `held`.
    `uconn` is `_unplaced_connected` of `nodes` (needed with a connectivity graph).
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
            open_slots = _open_slots(a_node[: len(at)], step)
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
    key = row_keys(moving)
    owner_bits = int(owner.max()).bit_length()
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


def separable_splits(
    assembly: Assembly,
    nodes: np.ndarray,
    pruning: Pruning | None = None,
    *,
    plan: _Enumeration | None = None,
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
    plan = plan or _Enumeration(assembly, pruning)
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
        uconn = _unplaced_connected(words, plan.order, plan.back_states)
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
        self.plan = _Enumeration(assembly, self.pruning)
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
    seen = words_of_ints([assembly.product], words)  # provisional id = row in `seen`
    frontier_ids = np.zeros(1, dtype=np.int64)
    arcs: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
    expanded = 0
    n_arcs = 0
    dense = np.full(1 << n, -1, dtype=np.int32) if n <= DENSE_INDEX_PARTS else None
    if dense is not None:
        dense[assembly.product] = 0
    # Bytes per stored hyperarc: three int32 node ids and the direction bits (uint64 until
    # the end); while a wave runs, two child masks as well.
    per_arc = 3 * 4 + 8
    while len(frontier_ids):
        frontier = seen[frontier_ids]
        splittable = popcounts(frontier) >= 2
        frontier, frontier_ids = frontier[splittable], frontier_ids[splittable]
        wave: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
        found = 0
        for start in range(0, len(frontier), CHUNK_NODES):
            chunk = frontier[start : start + CHUNK_NODES]
            held = n_arcs * per_arc + sum(len(w[0]) for w in wave) * 16 * words
            owner, _, base, moving, dirs = expander.split_words(chunk, held)
            parent_ids = frontier_ids[start : start + CHUNK_NODES][owner].astype(np.int32)
            wave.append((parent_ids, base, moving, dirs))
            n_arcs += len(owner)
            found += len(owner)
            expanded += len(chunk)
            if progress is not None:
                progress(expanded, len(seen) + found, n_arcs)
            if max_nodes is not None and _distinct_children(base) > max_nodes:
                raise _too_many(max_nodes, expanded, n_arcs)
        # New nodes: the children not seen before get the next provisional ids.
        children = np.concatenate(
            [np.concatenate([w[1], w[2]]) for w in wave] or [np.empty((0, words), dtype=np.uint64)]
        )
        if dense is not None:
            flat = children[:, 0].astype(np.int64)
            fresh = np.unique(flat[dense[flat] < 0])
            dense[fresh] = np.arange(len(seen), len(seen) + len(fresh), dtype=np.int32)
            new = fresh.astype(np.uint64).reshape(-1, 1)
        else:
            order, starts = group_rows(children)
            candidates = children[order[starts]]
            index = MaskIndex(seen)
            new = candidates[index.find(candidates) < 0]
        frontier_ids = np.arange(len(seen), len(seen) + len(new), dtype=np.int64)
        seen = np.concatenate([seen, new])
        lookup = (
            (lambda w: dense[w[:, 0].astype(np.int64)])
            if dense is not None
            else (MaskIndex(seen).find)
        )
        for parent_ids, base, moving, dirs in wave:
            arcs.append(
                (parent_ids, lookup(base).astype(np.int32), lookup(moving).astype(np.int32), dirs)
            )
        if max_nodes is not None and len(seen) > max_nodes:
            raise _too_many(max_nodes, expanded, n_arcs)
    return _build_graph(assembly, seen, arcs)


def _distinct_children(base: np.ndarray) -> int:
    """A lower bound on the nodes of the graph from one batch of splits: its distinct bases
    (each is a node), so `max_nodes` can stop a search before the wave ends."""
    return len(group_rows(base)[1]) if len(base) else 0


def _too_many(max_nodes: int, expanded: int, n_arcs: int) -> LimitExceeded:
    return LimitExceeded(
        f"generation stopped: more than {max_nodes} nodes found "
        f"({expanded} expanded, {n_arcs} hyperarcs so far); raise {{max_nodes}}",
        parameters=("max_nodes",),
    )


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


def _direction_dtype(n_directions: int) -> np.dtype:
    for dtype in (np.uint8, np.uint16, np.uint32):
        if n_directions <= 8 * np.dtype(dtype).itemsize:
            return np.dtype(dtype)
    return np.dtype(np.uint64)


def _build_graph(
    assembly: Assembly,
    seen: np.ndarray,
    arcs: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]],
) -> AndOrGraph:
    # Product first, then decreasing size, ties by mask value: every hyperarc points to
    # higher indices.
    order = np.lexsort((*seen.T, -popcounts(seen)))
    final = np.empty(len(seen), dtype=np.int32)
    final[order] = np.arange(len(seen), dtype=np.int32)
    node_masks = public_masks(np.ascontiguousarray(seen[order]))
    if arcs:
        p_id = final[np.concatenate([a[0] for a in arcs])]
        b_id = final[np.concatenate([a[1] for a in arcs])]
        m_id = final[np.concatenate([a[2] for a in arcs])]
        dirs = np.concatenate([a[3] for a in arcs])
    else:
        p_id = b_id = m_id = np.empty(0, dtype=np.int32)
        dirs = np.empty(0, dtype=np.uint64)
    arc_order = _group_by_parent(p_id)
    p_id, b_id, m_id = p_id[arc_order], b_id[arc_order], m_id[arc_order]
    dirs = dirs[arc_order].astype(_direction_dtype(len(assembly.directions)))
    offsets = np.zeros(len(node_masks) + 1, dtype=np.int64)
    np.cumsum(np.bincount(p_id, minlength=len(node_masks)), out=offsets[1:])
    return AndOrGraph(
        assembly=assembly,
        node_masks=node_masks,
        arc_parent=p_id,
        arc_base=b_id,
        arc_moving=m_id,
        arc_directions=dirs,
        arc_offsets=offsets,
    )
