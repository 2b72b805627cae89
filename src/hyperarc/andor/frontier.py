"""Frontier states: connectivity of both sides tracked while parts are placed.

Used by `hyperarc.andor.closed_sets` when a checker asks that both sides of a split be
connected through a graph (stability through contacts). As in frontier-based enumeration of
connected subgraphs, the placed parts that still have unplaced neighbours (the frontier) carry
a label naming their component within their side. When a component loses its last unplaced
neighbour it is closed: a side with a closed component and anything else is dead at once, a
side whose only component is closed is complete (every unplaced part goes to the other side),
and a split whose parts are all placed is connected by construction, so no flood fill runs at
the end. A split settled early (every unplaced part forced to one side) is connected when that
side's unplaced parts are; that is read from a second frontier sweep in the reverse order
(`unplaced_connected`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from hyperarc.model.assembly import bits
from hyperarc.model.masks import (
    any_bits,
    n_words,
    words_of_ints,
)

# Largest dense move table per step (entries) before falling back to a dictionary.
DENSE_MOVES = 1 << 18

# Widest frontier (parts placed with unplaced neighbours) tracked by frontier states.
MAX_FRONTIER = 24


@dataclass(frozen=True, eq=False)
class Step:
    """Placing one part: where its bit is, and how the frontier changes (see `Frontier`)."""

    part: int
    word: int
    bit: np.uint64
    placed: np.ndarray  # (words,) every part placed once this step is done
    slot: int = -1  # the part's frontier slot
    joins: tuple[int, ...] = ()  # slots of its neighbours placed before it
    watched: tuple[int, ...] = ()  # slots occupied once it is placed
    later: np.ndarray | None = None  # (len(watched), words): their still unplaced neighbours
    freed: tuple[int, ...] = ()  # slots whose part has no unplaced neighbour left


class Frontier:
    """The steps of placing parts in `order`, with the frontier of `neighbours` along them.

    A placed part occupies a slot while it has unplaced neighbours; slots are reused, so the
    label arrays are as wide as the widest frontier (1 or 2 for a chain, about a side for a
    grid).
    """

    def __init__(
        self, order: Sequence[int], neighbours: Sequence[int] | None, n_parts: int
    ) -> None:
        words = n_words(n_parts)
        steps: list[Step] = []
        placed = 0
        if neighbours is None:
            for p in order:
                placed |= 1 << p
                steps.append(step_bits(p, placed, words))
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
            base = step_bits(p, placed, words)
            leaving = [q for q in occupied if last[q] == k]
            steps.append(
                Step(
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


def step_bits(part: int, placed: int, words: int) -> Step:
    w, b = divmod(part, 64)
    return Step(part, w, np.uint64(1 << b), words_of_ints([placed], words)[0])


class FrontierStates:
    """Frontier states along one `Frontier`, numbered as they are met, with their moves.

    A state says, for each frontier slot, whether it holds a placed part of the row's node,
    on which side, and which slots share a component; plus how many inside and outside
    components have closed (no unplaced neighbour left in the node), counted up to 2. Rows
    of partial splits carry only a state number: a placing step maps (state, side of the new
    part, which slots still have unplaced neighbours in the node) to the next state through a
    table filled on first use, so the cost per row is a few array look-ups whatever the
    frontier's width. Distinct states stay few (partitions of a narrow frontier).
    """

    def __init__(self, frontier: Frontier) -> None:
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


def open_slot_bits(nodes: np.ndarray, step: Step) -> np.ndarray:
    """Bits of the frontier slots whose part still has an unplaced neighbour in each node."""
    out = np.zeros(len(nodes), dtype=np.int64)
    assert step.later is not None
    for j, s in enumerate(step.watched):
        out |= any_bits(nodes & step.later[j]).astype(np.int64) << np.int64(s)
    return out


def unplaced_connected(
    nodes: np.ndarray, order: Sequence[int], states: FrontierStates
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
            state[rows] = states.place(j, state[rows], zero, open_slot_bits(nodes[rows], step))
        state[rest] = states.free(j, state[rest])
        k = n - 2 - j
        if k >= 0:
            out[:, k] = states.facts()[state, 4] <= 1
    return out
