"""AO* over the implicit AND/OR graph: the cheapest plan without generating the whole graph.

Seed section II: "for some given evaluation function on the graph, generic search algorithms
such as AO* may be used". AO* (Nilsson's formulation, seed reference [12]) keeps an explicit
part of the graph. Every node there has an estimate f of the cost of its cheapest complete
disassembly: the cost's admissible lower bound (`PlanCost.lower_bound`, plus the direction
changes every disassembly of the node needs, `direction_changes_needed`) until it is expanded,
then the minimum over its splits of the split's weight plus its sides' estimates, with a marked
best choice. Each round follows the marked choices from the product, expands the unexpanded
nodes it reaches (their feasible splits are generated only then, by the same closed-set
enumeration and checkers as `generate`, through `hyperarc.andor.Expander`), and revises the
estimates. It stops when the marked plan reaches only tips: with admissible bounds the plan is
optimal (every estimate is a lower bound and the marked plan's cost equals the product's).

The revision is the dynamic programme of `hyperarc.plans.best` over the explicit part, by
levels of equal size, smallest first (a node's sides are settled before it), over the same
items ``(node, direction of the operation before)`` when the cost has a direction-change
weight, each level in one vectorised pass over its splits and every direction at once. It is
incremental: a level is settled again only when it holds nodes expanded in the round or a
level below changed its estimates or solved flags; with bounds that hold, an expansion
changes nothing above it. A round's fixed cost (one generator call, the revision) dominates
small batches, so besides the marked plan's tips a round also expands nodes that lie on a
partial plan within `SLACK` of the product's estimate, those inside a tip first (largest
first: nodes the tip's own disassembly likely holds, so one round goes down several levels of
the marked plan), then the cheapest. While the product's estimate has not risen above its
bound these extras are a fixed `LOOKAHEAD`; once it has (the bounds are loose) the batch grows
with the explicit graph (`GROWTH`). Extra expansions never change the result; they are made
with an exact bound too (`operations`: |node| - 1) when the product has few splits per part
(`EXACT_LOOKAHEAD`): they save rounds (a chain of 32 discs: 2 rounds of 61 nodes instead of 5
of the 31 nodes of one plan, each round's generator call costing more than the nodes). Among
choices of equal estimate a split whose sides are both solved is marked first (the node is
then solved: every other choice is worth at least its estimate), then the most balanced split
(largest smaller side), then the first: this keeps the depth of the marked plan, and so the
number of rounds, near log2(parts) when many plans tie.

Two shortcuts solve by the dynamic programme over the complete graph instead (same optimum,
`AOStarResult.solved_by` "dp"): a product of at most `DP_PARTS` parts, and a search whose
bounds prove loose (the product's estimate rises above its bound) on a product whose complete
graph holds at most `DP_LIMIT` nodes — then every node found is expanded wave by wave, as
`generate` does, and the revision runs once.

Before the rounds, a product of more than `DESCENT_PARTS` parts with at least
`DESCENT_SPLITS` one-part splits is tried by a descent (`_descend`): from the product down,
each node is split by a one-part split (a part leaving the rest, or the rest leaving the
lowest part) whose weight and direction-change charge plus its larger side's estimate equal
the node's estimate, and its larger side is split next. If it reaches a single part, the
plan's cost is the product's estimate, a lower bound on every plan's cost, so the plan is
optimal without any node's other splits generated (`solved_by` "aostar", one round; a
row of 200 parts on a base under complexity: 199 nodes, under a second, where the rounds'
full expansions, ~20,000 splits each, took minutes). At the first node without such a split
the rounds start from the product as usual. A second descent (`_descend_splits`) splits
each node of a plan by any split of it meeting its estimate, wave by wave; under a cost
whose bound is exact (every split but one with a dead side meets it) it runs on products
with few splits too, `EXACT_DESCENT_SPLITS` (a real product, the 64-part push device:
its plan's 63 nodes, where the rounds expanded 1,888).

`expanded` counts the nodes whose splits were generated (by the descent: its one-part
splits only).
"""

from __future__ import annotations

import bisect
import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from hyperarc.andor import Expander, generate
from hyperarc.andor.generate import CHUNK_NODES, DENSE_INDEX_PARTS, ProgressCallback
from hyperarc.errors import LimitExceeded, check_number
from hyperarc.feasibility.checkers import SplitBatch
from hyperarc.model.assembly import Assembly, bits
from hyperarc.model.masks import (
    as_masks,
    mask_ints,
    n_words,
    popcounts,
    row_keys,
    same_masks,
    unique_masks,
)
from hyperarc.plans.best import DEAD, OPEN, TIP, Goal, Plan, PlanNode, best_plan
from hyperarc.plans.costs import (
    ConnectedBound,
    PlanCost,
    SideWeights,
    contacts_broken,
    direction_changes_needed,
)

#: Nodes expanded per round at least (GROWTH times as many as are expanded already once the
#: bounds prove loose, so the rounds grow geometrically), when partial plans within `SLACK` of
#: the best estimate offer them (`_Search.lookahead`).
LOOKAHEAD = 64
SLACK = 0.3
GROWTH = 2
#: With an exact bound, extra nodes are expanded only when the product has at most this many
#: splits per part: a chain of 32 discs (31 splits) plans in 2 rounds instead of 5, while the
#: pump (42 splits of 22 parts: 251 nodes in 5 rounds instead of 21 in 7, no faster) and a
#: row-on-base of 120 parts (7,140 splits, thousands per node) gain nothing from them.
EXACT_LOOKAHEAD = 1
#: Once the bounds prove loose, AO* expands every node it has found and the nodes they lead
#: to, wave by wave as `generate` does, while the nodes found stay within this many; if the
#: complete graph fits, the dynamic programme over it gives the plan (`AOStarResult.solved_by`
#: "dp"), otherwise the best-first search goes on from the larger explicit graph.
DP_LIMIT = 65_536
#: A level of the explicit graph in more pieces than this (ranges of rows, one per chunk
#: that expanded nodes of its size) is revised as one piece, its ranges joined.
MAX_PIECES = 8
#: ... and so is a level whose pieces hold fewer rows than this on average.
PIECE_ROWS = 16_384
#: `settle_complete` without directions joins a level's pieces only when they hold fewer
#: rows than this on average.
SETTLE_ROWS = 1024
#: `_Search.weigh_deferred` weighs the deferred chunks in one call when they hold fewer rows
#: than this on average.
WEIGH_ROWS = 8192
#: A level's piece of more rows x directions than this is revised one direction at a time
#: (fewer, larger passes below it; no temporaries of that many cells above).
WIDE_CELLS = 1 << 18
#: With the dense table, the new masks of one look-up are found by flagging them in the
#: table when they are at least 2^-FLAG_SHARE of its entries (sorted otherwise).
FLAG_SHARE = 4
#: Products of at most this many parts (at most 255 subassemblies) are solved by the dynamic
#: programme over their complete graph at once (`AOStarResult.solved_by` "dp").
DP_PARTS = 8
#: Products of more than this many parts are first tried by `_descend` (module docstring),
#: which costs little where it fails; below, a node's full expansion is cheap enough (a row
#: of 30 parts on a base: 190 expansions, 0.2 s under complexity) and the search's rounds
#: keep their counts.
DESCENT_PARTS = 32
#: ... whose own one-part splits (allowed by blocking, sides connected) number at least this
#: many. A product with few has few splits in all (a stack or a chain: two), where AO*'s
#: rounds, tens of nodes each, cost less than the descent's one node at a time.
DESCENT_SPLITS = 16
#: `_descend` weighs a node's one-part splits' sides this many at a time, cheapest first
#: (the first group nearly always holds a split meeting the estimate when one does).
DESCENT_GROUP = 8
#: ... and reports its progress every this many nodes.
DESCENT_REPORT = 32
#: The clock `ao_star`'s `time_limit` reads: the process's CPU time, not the wall clock. The
#: search is one process's own work; on a shared machine its CPU time, unlike the time on
#: the wall, does not stretch with other people's load, so one budget buys the same
#: expansions (and the same plan) from run to run. Read when called: tests replace it.
CLOCK: Callable[[], float] = time.process_time


@dataclass(frozen=True)
class AOStarResult:
    """The cheapest plan (None if the product has none) and the search's effort.

    `solved_by`: "aostar" when the best-first search ended on a marked plan reaching only
    tips, or the descent by one-part splits met the product's estimate (module docstring);
    "dp" when the bounds proved loose, the complete graph was small enough (`DP_LIMIT`) and
    was expanded and solved by the dynamic programme (the same optimum).

    Parameters
    ----------
    plan : Plan or None
        The cheapest plan.
    expanded : int
        Nodes expanded.
    generated : int
        Nodes found (expanded or not).
    hyperarcs : int
        Splits found.
    rounds : int
        Rounds of the best-first search (0 when the dynamic programme solved it at once).
    solved_by : str, optional
        ``aostar`` or ``dp``.
    optimal : bool, optional
        Whether the plan is proved the cheapest (False only when `ao_star`'s `time_limit`
        stopped the search first: the plan is then the cheapest complete plan it had).
    lower_bound : float, optional
        A proven lower bound on every plan's cost: the product's estimate when the search
        stopped (admissible: every estimate is a lower bound). Left out (NaN), it is the
        plan's cost when `optimal` (inf without a plan).

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.plans.costs import resolve_cost
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> result = ao_star(satellite, resolve_cost("operations", satellite), dp_limit=0)
    >>> result.plan.cost, result.expanded, result.generated, result.hyperarcs, result.solved_by
    (4.0, 6, 11, 8, 'aostar')
    >>> result.optimal, result.lower_bound, result.gap
    (True, 4.0, 0.0)
    """

    plan: Plan | None
    expanded: int
    generated: int
    hyperarcs: int
    rounds: int
    solved_by: str = "aostar"
    optimal: bool = True
    lower_bound: float = math.nan

    def __post_init__(self) -> None:
        if math.isnan(self.lower_bound) and self.optimal:
            bound = math.inf if self.plan is None else self.plan.cost
            object.__setattr__(self, "lower_bound", bound)

    @property
    def gap(self) -> float:
        """How far the plan's cost may be above the optimum, as a share of the plan's cost
        ((cost - lower_bound) / cost, as MIP solvers give it; 0 for a plan proved optimal or
        costing 0, NaN without a plan)."""
        if self.plan is None:
            return math.nan
        cost = self.plan.cost
        if self.optimal or cost <= 0:
            return 0.0
        return max(0.0, (cost - self.lower_bound) / cost)


def _reaches_all(mask: int, neighbours: tuple[int, ...]) -> bool:
    """Whether the parts of `mask` are connected through `neighbours` (one mask per part),
    by a search over Python integers: for the product alone, no look-up table is built."""
    reached = frontier = mask & -mask
    while frontier:
        grown = 0
        while frontier:
            bit = frontier & -frontier
            frontier ^= bit
            grown |= neighbours[bit.bit_length() - 1]
        frontier = grown & mask & ~reached
        reached |= frontier
    return reached == mask


def _segments(keys: np.ndarray) -> np.ndarray:
    """Start offsets of the runs of equal values of a sorted array."""
    if not len(keys):
        return np.zeros(0, dtype=np.intp)
    change = np.empty(len(keys), dtype=bool)  # no np.r_: its index tricks cost microseconds
    change[0] = True
    np.not_equal(keys[1:], keys[:-1], out=change[1:])
    return np.flatnonzero(change)


def _pick(
    vals: np.ndarray, balance: np.ndarray, starts: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Per segment: the index of a row of least `vals` (equal within `_tied`: sums of the
    same weights in another order differ in the last bits), the largest `balance` among
    them, then the first; and that row's value."""
    lengths = np.diff(np.append(starts, len(vals)))
    mins = np.minimum.reduceat(vals, starts)
    at_min = vals <= _tied(np.repeat(mins, lengths))
    best_balance = np.maximum.reduceat(np.where(at_min, balance, -1), starts)
    hit = np.flatnonzero(at_min & (balance == np.repeat(best_balance, lengths)))
    first = hit[np.searchsorted(hit, starts)]
    return vals[first], first


def _tied(values: np.ndarray) -> np.ndarray:
    """The largest value that counts as equal to each of `values` (relative 1e-9)."""
    with np.errstate(invalid="ignore"):
        return values + 1e-9 * np.maximum(1.0, np.abs(values))


def estimates(
    assembly: Assembly,
    cost: PlanCost,
    nodes: np.ndarray,
    goal: Goal | None = None,
    *,
    connected: bool = False,
) -> np.ndarray:
    """AO*'s admissible estimates of `nodes` before they are expanded: one row per node, one
    column per state (the direction of the operation before, the last column none; a single
    column when the cost has no direction-change weight).

    The cost's `lower_bound` plus its direction-change weight times the changes every
    disassembly of the node needs (`direction_changes_needed`). With pieces on hand
    (`goal`), a node holding pieces P_i needs only the operations that join them:
    bound(node) - sum bound(P_i), valid for costs whose bound is a sum of totals every
    complete disassembly pays (`PlanCost.additive_bound`); other costs get 0, and direction
    changes are not counted (the parts of a piece are never separated).

    `connected`: each node is connected through the liaison graph and so is every
    subassembly its disassemblies use (the expander keeps both sides of every split
    connected); a cost offering `ConnectedBound` then gives its tighter bound (without pieces
    on hand: that bound is no sum of totals).

    Parameters
    ----------
    assembly : Assembly
        The product.
    cost : PlanCost
        The cost searched under.
    nodes : numpy.ndarray
        Part masks (uint64).
    goal : Goal, optional
        The pieces on hand (default: none).
    connected : bool, optional
        Whether every subassembly the search meets is connected (see above).

    Returns
    -------
    numpy.ndarray
        float64, shape (len(nodes), states).

    Examples
    --------
    Four operations take the satellite apart, one takes FP apart; with FP already built,
    joining the pieces takes three:

    >>> import hyperarc
    >>> from hyperarc.plans.best import Goal
    >>> from hyperarc.plans.costs import resolve_cost
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> operations = resolve_cost("operations", satellite)
    >>> estimates(satellite, operations, np.asarray([0b11111, 0b00011], dtype=np.uint64)).tolist()
    [[4.0], [1.0]]
    >>> on_hand = Goal(on_hand=frozenset({0b00011}))  # FP already built
    >>> estimates(satellite, operations, np.asarray([0b11111], dtype=np.uint64), on_hand).tolist()
    [[3.0]]
    """
    goal = goal or Goal()
    tracks = cost.direction_change != 0.0
    states = len(assembly.directions) + 1 if tracks else 1
    pieces = sorted(goal.on_hand)
    if connected and not pieces and isinstance(cost, ConnectedBound):
        bound = np.asarray(cost.connected_lower_bound(assembly, nodes), dtype=np.float64)
    else:
        bound = np.asarray(cost.lower_bound(assembly, nodes), dtype=np.float64)
    if not pieces:
        out = np.repeat(bound[:, None], states, axis=1)
        if tracks:
            out += cost.direction_change * direction_changes_needed(assembly, nodes)
        return out
    if not cost.additive_bound:
        return np.zeros((len(nodes), states))
    piece_masks = as_masks(pieces, assembly.n_parts)
    piece_bounds = np.asarray(cost.lower_bound(assembly, piece_masks))
    for k, value in enumerate(piece_bounds.tolist()):
        piece = piece_masks[k]
        bound = bound - np.where(same_masks(nodes & piece, piece), value, 0.0)
    return np.repeat(np.maximum(bound, 0.0)[:, None], states, axis=1)


def sides_connected(assembly: Assembly, expander: Expander) -> bool:
    """Whether `expander` keeps both sides of every split connected through the liaison
    graph (its pruning says so, or every pair of parts touches): `estimates(connected=True)`
    then holds for every split's side, and for the product when it is connected itself."""
    return assembly.all_in_contact or (
        assembly.contact_neighbours in expander.pruning.connected_through
    )


class _Search:
    def __init__(self, assembly: Assembly, cost: PlanCost, goal: Goal, expander: Expander):
        self.assembly = assembly
        self.cost = cost
        self.goal = goal
        self.expander = expander
        self.change = float(cost.direction_change)
        self.n_dirs = len(assembly.directions)
        self.tracks = self.change != 0.0
        self.states = self.n_dirs + 1 if self.tracks else 1
        self.none = self.states - 1
        # Node ids by mask: a dense table of 2^n entries for small products (vectorised
        # look-ups, as `generate` does), a dict of Python integers beyond.
        self.dense = (
            np.full(1 << assembly.n_parts, -1, dtype=np.int64)
            if assembly.n_parts <= DENSE_INDEX_PARTS
            else None
        )
        self._flags: np.ndarray | None = None  # scratch flags by mask (`add_nodes`)
        # Up to 64 parts (one word), sorted keys and their ids, searched; beyond, a dict.
        self.sorted_keys = np.zeros(0, dtype=np.uint64)
        self.sorted_ids = np.zeros(0, dtype=np.int64)
        self.flat = self.dense is None and n_words(assembly.n_parts) == 1
        self.index: dict[int, int] = {}
        self.masks: list[int] = []
        self._mask_chunks: list[np.ndarray] = []  # the same masks as arrays, joined on read
        self.unweighed = False  # rows whose weights wait for `weigh_deferred` (NaN)
        self.unbalanced: list[int] = []  # chunks whose balance waits for `balance_deferred`
        # The per-node columns below are views of the first `len(masks)` rows of buffers
        # that grow by doubling (`_reserve`): a batch of new nodes is written in place,
        # not concatenated onto every column.
        self._buffers: dict[str, np.ndarray] = {}
        s = self.states
        self.sizes = self._column("sizes", np.int64)
        self.status = self._column("status", np.int8)
        self.is_expanded = self._column("is_expanded", bool)
        # A cost whose split weight is a value per side: that value per node, computed once.
        self.sided = isinstance(cost, SideWeights)
        self.side = self._column("side", np.float64)
        # Whether a node's estimate is its bound; False for nodes found while every node is
        # being expanded (`expand_all`): their estimate is 0 (admissible: weights are never
        # negative) until `bound_deferred` computes the bound, should the search go on.
        self.bounded = self._column("bounded", bool)
        # Per node: its bound per state, then its estimate, solved flag and marked choice
        # (a row of the splits, -1 for none) per state, kept from round to round.
        self.estimate = self._column("estimate", np.float64, s)
        self.f = self._column("f", np.float64, s)
        self.solved = self._column("solved", bool, s)
        self.choice = self._column("choice", np.int64, s)
        self.choice_dir = self._column("choice_dir", np.int64, s)
        # The explicit graph's splits (owner, base, moving, directions, weight, balance), one
        # tuple of columns per expanded chunk (row ids run on from chunk to chunk), joined
        # only when every row is read at once (`split_rows`; the chunks then become views of
        # the joined columns). A chunk's nodes are expanded smallest first, so its rows are
        # ordered by the size of their owner; per size, the (chunk, first row, end) ranges
        # of that level (each owner's rows contiguous: a node is expanded once).
        self._chunks: list[tuple[np.ndarray, ...]] = []
        self._chunk_starts: list[int] = []
        self._rows: tuple[np.ndarray, ...] = ()
        self._joined = 0  # chunks held in `_rows`
        self.n_rows = 0
        self._levels: dict[int, list[tuple[int, int, int]]] = {}
        self.fresh_levels: set[int] = set()  # levels with nodes expanded since the revision
        self.dead_levels: set[int] = set()  # ... and those of them without splits
        self.hyperarcs = 0
        # Every split's sides are connected through the liaison graph (or every pair of parts
        # touches): the sides' tighter bounds hold (`estimates`); the product is checked.
        self.liaison = assembly.contact_neighbours
        self.connected_sides = sides_connected(assembly, expander)
        # Among equal choices, mark a split whose sides are solved (the node is then solved:
        # the other choices' values are at least their estimates), then one whose sides are
        # expanded or tips (the marked plan goes on through nodes already expanded, several
        # levels a round, where many splits tie), then the most balanced (shallow marked
        # plans, few rounds); `solved_bonus` outweighs any balance.
        self.solved_bonus = assembly.n_parts + 1

    def _column(self, name: str, dtype: type, states: int | None = None) -> np.ndarray:
        shape = (0,) if states is None else (0, states)
        self._buffers[name] = np.zeros(shape, dtype=dtype)
        return self._buffers[name]

    def _reserve(self, end: int) -> None:
        """Room for `end` nodes in every per-node column (capacity doubled when short), and
        the columns as views of their first `end` rows."""
        have = len(self.masks)
        if end > len(self._buffers["f"]):
            room = max(end, 2 * len(self._buffers["f"]), 64)
            for name, old in self._buffers.items():
                grown = np.empty((room, *old.shape[1:]), dtype=old.dtype)
                grown[:have] = old[:have]
                self._buffers[name] = grown
        for name, buffer in self._buffers.items():
            setattr(self, name, buffer[:end])

    @property
    def expanded(self) -> int:
        return int(np.count_nonzero(self.is_expanded))

    @property
    def split_rows(self) -> tuple[np.ndarray, ...]:
        """The splits' columns, every chunk joined (for passes over all rows)."""
        if self._joined < len(self._chunks):
            parts = [self._rows, *self._chunks[self._joined :]] if self._rows else self._chunks
            self._rows = tuple(np.concatenate(c) for c in zip(*parts, strict=True))
            ends = [*self._chunk_starts[1:], self.n_rows]
            self._chunks = [
                tuple(column[lo:hi] for column in self._rows)
                for lo, hi in zip(self._chunk_starts, ends, strict=True)
            ]
            self._joined = len(self._chunks)
        return self._rows

    def row(self, r: int) -> tuple[int, int, int, int, float]:
        """Owner, base, moving, directions and weight of the split of row `r`."""
        c = bisect.bisect_right(self._chunk_starts, r) - 1
        at = r - self._chunk_starts[c]
        owner, base, moving, dirs, w, _ = self._chunks[c]
        return int(owner[at]), int(base[at]), int(moving[at]), int(dirs[at]), float(w[at])

    def level_rows(self, size: int) -> np.ndarray | None:
        """Row ids of the level of owners of `size` parts (None for none)."""
        pieces = self._levels.get(size)
        if pieces is None:
            return None
        starts = self._chunk_starts
        return np.concatenate([np.arange(starts[c] + lo, starts[c] + hi) for c, lo, hi in pieces])

    def level_pieces(
        self, size: int, *, most: int = MAX_PIECES, least: int = PIECE_ROWS
    ) -> list[tuple[tuple[np.ndarray, ...], np.ndarray | int]]:
        """The level of owners of `size` parts as (columns, row ids) pieces: views of a
        chunk's rows and the id of the first. A level in more than `most` ranges, or in
        ranges of fewer than `least` rows on average, is one piece, its ranges joined (each
        piece costs a pass of a few dozen array operations)."""
        pieces = self._levels[size]
        starts = self._chunk_starts
        if len(pieces) > 1:
            total = sum(hi - lo for _, lo, hi in pieces)
            if len(pieces) > most or total < least * len(pieces):
                joined = tuple(
                    np.concatenate([self._chunks[c][k][lo:hi] for c, lo, hi in pieces])
                    for k in range(len(self._chunks[0]))
                )
                rows = np.concatenate(
                    [np.arange(starts[c] + lo, starts[c] + hi) for c, lo, hi in pieces]
                )
                return [(joined, rows)]
        return [
            (tuple(column[lo:hi] for column in self._chunks[c]), starts[c] + lo)
            for c, lo, hi in pieces
        ]

    # ----------------------------------------------------------------- nodes
    def _lookup(self, unique: np.ndarray) -> tuple[np.ndarray, list[int] | None]:
        """Ids of distinct masks (-1 for new ones) and, beyond the dense table, their ints."""
        if self.dense is not None:
            return self.dense[unique.astype(np.int64)], None
        if self.flat:
            at = np.searchsorted(self.sorted_keys, unique)
            ids = np.full(len(unique), -1, dtype=np.int64)
            hit = np.flatnonzero(at < len(self.sorted_keys))
            hit = hit[self.sorted_keys[at[hit]] == unique[hit]]
            ids[hit] = self.sorted_ids[at[hit]]
            return ids, None
        keys = mask_ints(unique)
        return np.fromiter((self.index.get(m, -1) for m in keys), np.int64, len(keys)), keys

    def add_nodes(self, masks: np.ndarray, *, defer: bool = False) -> np.ndarray:
        """Ids of the node masks `masks` (the public mask shape), creating records (estimate
        = bound, or 0 with `defer`) for new ones."""
        if not len(masks):
            return np.zeros(0, dtype=np.int64)
        if self.dense is not None:  # a table look-up per row; only the new masks sorted
            where = masks.astype(np.int64)
            known = self.dense[where]
            new = known < 0
            n_new = np.count_nonzero(new)
            if n_new:
                if n_new >= len(self.dense) >> FLAG_SHARE:
                    # Many new masks (a wave's chunk): flagged in a table of 2^n and read
                    # back in mask order, instead of sorting them. Every row of one mask
                    # writes the same flag.
                    if self._flags is None:
                        self._flags = np.zeros(len(self.dense), dtype=bool)
                    self._flags[where] = new
                    distinct = np.flatnonzero(self._flags)
                    self._flags[distinct] = False
                    self._create(distinct.astype(np.uint64), None, defer)
                else:
                    self._create(np.unique(masks[new]), None, defer)
                known = self.dense[where]
            return known
        if self.flat:  # one word: every mask looked up in the sorted keys, only new ones sorted
            known, _ = self._lookup(masks)
            new = known < 0
            if new.any():
                fresh_masks, where = np.unique(masks[new], return_inverse=True)
                known[new] = self._create(fresh_masks, None, defer)[where.reshape(-1)]
            return known
        unique, inverse = unique_masks(masks)
        known, keys = self._lookup(unique)
        fresh = np.flatnonzero(known < 0)
        if len(fresh):
            picked = None if keys is None else [keys[k] for k in fresh.tolist()]
            known[fresh] = self._create(unique[fresh], picked, defer)
        return known[np.asarray(inverse).reshape(-1)]

    def _create(self, arr: np.ndarray, keys: list[int] | None, defer: bool) -> np.ndarray:
        """Records of the new distinct masks `arr` (sorted; `keys` their Python integers
        beyond one word), and their ids."""
        status = self.goal.status(arr)
        bound = np.zeros((len(arr), self.states)) if defer else self.bounds(arr)
        bound[status == TIP] = 0.0
        bound[status == DEAD] = math.inf
        first = len(self.masks)
        ids = np.arange(first, first + len(arr))
        self._reserve(first + len(arr))
        new = slice(first, first + len(arr))
        self._mask_chunks.append(arr)
        if self.dense is not None:
            self.dense[arr.astype(np.int64)] = ids
            self.masks.extend(arr.tolist())
        elif self.flat:  # `arr` is sorted: merge its keys in
            at = np.searchsorted(self.sorted_keys, arr)
            self.sorted_keys = np.insert(self.sorted_keys, at, arr)
            self.sorted_ids = np.insert(self.sorted_ids, at, ids)
            self.masks.extend(arr.tolist())
        else:
            assert keys is not None
            self.index.update(zip(keys, ids.tolist(), strict=True))
            self.masks.extend(keys)
        self.sizes[new] = popcounts(arr)
        if self.sided and not defer:
            assert isinstance(self.cost, SideWeights)
            self.side[new] = self.cost.side_weights(self.assembly, arr)
        else:
            self.side[new] = math.nan  # computed when needed (`weigh_deferred`), if sided
        self.status[new] = status
        self.is_expanded[new] = False
        self.bounded[new] = not defer
        self.estimate[new] = bound
        self.f[new] = bound
        self.solved[new] = (status != OPEN)[:, None]
        self.choice[new] = -1
        self.choice_dir[new] = -1
        return ids

    def bounds(self, arr: np.ndarray) -> np.ndarray:
        """The estimates of splits' sides `arr` (the product's: `expand_product`)."""
        return estimates(self.assembly, self.cost, arr, self.goal, connected=self.connected_sides)

    def expand_product(self) -> None:
        """The first round: the product (found with `defer`) expanded, the bounds of it and
        of the nodes found in one `estimates` call, their side weights in one call, and the
        revision. Bounding and weighing the product apart costs two calls more, each mostly
        its fixed cost (pump under freedom: about 1.3 of the 40 ms of the whole search)."""
        self.expand([0], defer=True)
        ids = np.flatnonzero(self.status == OPEN)  # the product and its open sides
        # The product is no split's side: its bound is the tighter one only if it is
        # connected itself (else it is bounded apart).
        if not self.connected_sides or _reaches_all(self.masks[0], self.liaison):
            bound = self.bounds(self.mask_rows[ids])
        else:
            product = estimates(self.assembly, self.cost, self.mask_rows[:1], self.goal)
            bound = np.concatenate([product, self.bounds(self.mask_rows[ids[1:]])])
        self.estimate[ids] = bound
        sides = ids[1:]  # the product's value is its splits' (inf without any), not its bound
        self.f[sides] = bound[1:]
        self.bounded[:] = True
        self.revise()

    def bound_deferred(self) -> None:
        """The bounds of the unexpanded open nodes found by `expand_all`, so the best-first
        search can go on; every level is settled again (their parents' estimates rise)."""
        ids = np.flatnonzero(~self.bounded & ~self.is_expanded & (self.status == OPEN))
        self.bounded[:] = True
        if not len(ids):
            return
        bound = self.bounds(as_masks([self.masks[i] for i in ids.tolist()], self.assembly.n_parts))
        self.estimate[ids] = bound
        self.f[ids] = bound
        self.fresh_levels.update(self._levels)

    def unexpanded(self) -> np.ndarray:
        """Ids of the open nodes found and not expanded."""
        return np.flatnonzero((self.status == OPEN) & ~self.is_expanded)

    def expand(
        self,
        ids: list[int],
        *,
        defer: bool = False,
        limit: int | None = None,
        spent: Callable[[], bool] | None = None,
    ) -> bool:
        """Expand the nodes `ids` in chunks, as `generate` does: one call's partial splits
        stay within the expander's memory budget however large the round's batch grows (a
        round's chunk the budget refuses is split in halves). With `limit`, stop after the
        chunk past which more than `limit` nodes are found (False then); with `spent`, after
        the chunk past which it says True (the time limit: a round's batch grows with the
        graph, and one round may take as long as all before it). The nodes left out stay
        unexpanded, their estimates lower bounds as before."""
        if defer:
            chunks = self._wave_chunks(np.asarray(ids, dtype=np.int64))
        else:
            chunks = [ids[lo : lo + CHUNK_NODES] for lo in range(0, len(ids), CHUNK_NODES)]
        chunks.reverse()  # a stack: the first chunk last
        while chunks:
            chunk = chunks.pop()
            try:
                self._expand_chunk(chunk, defer)
            except LimitExceeded:
                # The expander's memory budget refused the chunk before any change. A round's
                # batch is the search's own choice (its lookahead grows with the graph: the
                # push device under complexity asked 1.3 GB for 2,048 nodes of 60 parts), so
                # its halves are tried; a single node refused, or a wave of `expand_all`
                # (which gives up its complete graph then), is the caller's to handle.
                if defer or len(chunk) == 1:
                    raise
                half = len(chunk) // 2
                chunks += [chunk[half:], chunk[:half]]
                continue
            if limit is not None and len(self.masks) > limit:
                return False
            if spent is not None and chunks and spent():
                return False
        return True

    def _wave_chunks(self, at: np.ndarray) -> list[list[int]]:
        """A wave of nodes cut into chunks as `generate` cuts its frontier: in key order
        (the mask itself up to 64 parts). A chunk of neighbouring masks costs the
        enumeration less than one of nodes of one size (shear mold: about 10 % of its
        closed-set time). Within a chunk the nodes go smallest first, so the chunk's rows
        come ordered by the size of their owner (the expander keeps its batch's order) and
        its levels are ranges, with no sort of the rows (`_expand_chunk`)."""
        masks = self.mask_rows[at]
        keys = masks if masks.ndim == 1 else row_keys(masks)
        at = at[np.argsort(keys, kind="stable")]
        chunks = []
        for lo in range(0, len(at), CHUNK_NODES):
            chunk = at[lo : lo + CHUNK_NODES]
            chunks.append(chunk[np.argsort(self.sizes[chunk], kind="stable")].tolist())
        return chunks

    def _expand_chunk(self, ids: list[int], defer: bool) -> None:
        """Expand the nodes `ids` in one expander call; with `defer` (every node found is
        being expanded, `_wave_chunks`) the nodes come smallest first, the new nodes get no
        bound, and the rows' weights and balance are left to `weigh_deferred` and
        `balance_deferred`."""
        id_array = np.asarray(ids, dtype=np.int64)
        splits = self.expander(self.mask_rows[id_array])
        self.is_expanded[id_array] = True
        self.hyperarcs += len(splits)
        sides = self.add_nodes(np.concatenate([splits.base, splits.moving]), defer=defer)
        base, moving = sides[: len(splits)], sides[len(splits) :]
        if defer:  # weighed all at once before the revision (`weigh_deferred`)
            weights = np.full(len(splits), math.nan)
            self.unweighed = True
        elif self.sided:
            weights = self._checked(self.side[base] + self.side[moving])
        else:
            batch = SplitBatch(splits.parent, splits.base, splits.moving, splits.directions)
            weights = self._checked(self.cost.split_weights(self.assembly, batch))
        # Ids as int32, balance as int16: the rows of a large graph are millions.
        owner = id_array.astype(np.int32)[splits.owner]
        sizes = self.sizes
        if defer:  # only `revise` reads it, and the dynamic programme's path may not
            balance = np.zeros(len(owner), dtype=np.int16)
            self.unbalanced.append(len(self._chunks))
        else:
            balance = np.minimum(sizes[base], sizes[moving]).astype(np.int16)
        dirs = np.asarray(splits.directions, dtype=np.uint64)
        chunk = len(self._chunks)
        self._chunk_starts.append(self.n_rows)
        self._chunks.append(
            (owner, base.astype(np.int32), moving.astype(np.int32), dirs, weights, balance)
        )
        self.n_rows += len(owner)
        # The expanded nodes are settled afresh at the next revision, by their splits; one
        # without splits is a dead end at inf now, a change its parents' levels must see.
        node_sizes = sizes[id_array]
        self.fresh_levels.update(node_sizes.tolist())
        counts = np.bincount(np.asarray(splits.owner, dtype=np.int64), minlength=len(ids))
        split_none = id_array[counts == 0]
        if len(split_none):
            self.f[split_none] = math.inf
            self.solved[split_none] = False
            self.dead_levels.update(sizes[split_none].tolist())
        if not len(owner):
            return
        if defer:  # nodes smallest first: the rows are in order; each size's rows from the
            # nodes' split counts
            ends = np.cumsum(counts)
            cuts = _segments(node_sizes)
            bounds = [0, *ends[cuts[1:] - 1].tolist(), len(owner)]
            for k, size in enumerate(node_sizes[cuts].tolist()):
                if bounds[k + 1] > bounds[k]:
                    self._levels.setdefault(size, []).append((chunk, bounds[k], bounds[k + 1]))
            return
        # The rows by size of owner: a stable sort (it keeps each owner's rows together)
        # and the chunk's rows in that order, unless they are in order already.
        owner_sizes = sizes[owner]
        if np.any(owner_sizes[1:] < owner_sizes[:-1]):
            order = np.argsort(owner_sizes, kind="stable")
            self._chunks[chunk] = tuple(column[order] for column in self._chunks[chunk])
            owner_sizes = owner_sizes[order]
        cuts = _segments(owner_sizes).tolist()
        for lo, hi in zip(cuts, [*cuts[1:], len(owner_sizes)], strict=True):
            self._levels.setdefault(int(owner_sizes[lo]), []).append((chunk, lo, hi))

    def _checked(self, weights: np.ndarray) -> np.ndarray:
        weights = np.asarray(weights, dtype=np.float64)
        if len(weights) and (not np.all(np.isfinite(weights)) or weights.min() < 0):
            raise ValueError(
                f"cost '{self.cost.name}' gave a weight that is negative or not finite"
            )
        return weights

    @property
    def mask_rows(self) -> np.ndarray:
        """Every node's mask (public shape), by id."""
        if len(self._mask_chunks) > 1:
            self._mask_chunks[:] = [np.concatenate(self._mask_chunks)]
        return self._mask_chunks[0]

    def weigh_deferred(self) -> None:
        """The weights of the splits found by `expand_all` (still NaN, written into their
        chunks): a `SideWeights` cost's value of every node found, in one call, then per
        chunk the sum over its sides; any other cost per chunk, or in one call when the
        chunks are small (fewer than `WEIGH_ROWS` rows on average: a call's fixed cost
        then outweighs joining their rows; the pump under entropy, 6 chunks of ~2,800
        rows: 0.65 ms in one call against 1.2 ms in six)."""
        if not self.unweighed:
            return
        self.unweighed = False
        masks = self.mask_rows
        if self.sided:
            assert isinstance(self.cost, SideWeights)
            fresh = np.flatnonzero(np.isnan(self.side))
            self.side[fresh] = self.cost.side_weights(self.assembly, masks[fresh])
        todo = [c for c in self._chunks if len(c[4]) and np.isnan(c[4][0])]
        if (
            not self.sided
            and len(todo) > 1
            and sum(len(c[4]) for c in todo) < WEIGH_ROWS * len(todo)
        ):
            owner, base, moving, dirs = (np.concatenate([c[k] for c in todo]) for k in range(4))
            batch = SplitBatch(masks[owner], masks[base], masks[moving], dirs)
            weights = self._checked(self.cost.split_weights(self.assembly, batch))
            cuts = np.cumsum([len(c[4]) for c in todo])[:-1]
            for c, part in zip(todo, np.split(weights, cuts), strict=True):
                c[4][:] = part
            return
        for owner, base, moving, dirs, w, _ in todo:
            if self.sided:
                w[:] = self._checked(self.side[base] + self.side[moving])
            else:
                batch = SplitBatch(masks[owner], masks[base], masks[moving], dirs)
                w[:] = self._checked(self.cost.split_weights(self.assembly, batch))

    def balance_deferred(self) -> None:
        """The balance (smaller side's parts) of the rows found by `expand_all`, written
        into their chunks: `revise` breaks ties by it, `settle_complete` does not."""
        sizes = self.sizes
        for c in self.unbalanced:
            _, base, moving, _, _, balance = self._chunks[c]
            balance[:] = np.minimum(sizes[base], sizes[moving])
        self.unbalanced.clear()

    # ----------------------------------------------------------------- revision
    def revise(self) -> None:
        """Estimates, solved flags and marked choices of the explicit graph's expanded nodes,
        level by level from the smallest: a level is settled again when it holds nodes
        expanded since the last revision or a level below changed (its nodes' estimates or
        solved flags); the others keep theirs."""
        self.weigh_deferred()
        self.balance_deferred()
        changed_below = False
        for size in sorted(set(self._levels) | self.dead_levels):
            if size not in self._levels or not (changed_below or size in self.fresh_levels):
                changed_below |= size in self.dead_levels
                continue
            pieces = self.level_pieces(size)
            # Each owner's rows are contiguous, in one piece.
            owners = np.concatenate([c[0][_segments(c[0])] for c, _ in pieces])
            watch = not changed_below and size not in self.dead_levels
            if watch:
                before_f = self.f[owners]  # fancy indexing: copies
                before_solved = self.solved[owners]
            self.f[owners] = math.inf
            self.solved[owners] = False
            self.choice[owners] = -1
            self.choice_dir[owners] = -1
            for columns, rows in pieces:
                self._revise_level(self.f, self.solved, self.choice, self.choice_dir, columns, rows)
            if watch:
                changed_below = not (
                    np.array_equal(before_f, self.f[owners])
                    and np.array_equal(before_solved, self.solved[owners])
                )
            else:
                changed_below = True
        self.fresh_levels.clear()
        self.dead_levels.clear()
        # Expanded dead ends (no split): settled at inf.
        self.solved |= ~np.isfinite(self.f)

    def settle_complete(self) -> None:
        """The one revision of a graph expanded completely: the dynamic programme of
        `hyperarc.plans.best.cost_table`, each node's value and first cheapest split per
        state (ties to the lowest direction), smallest nodes first, each level once; none of
        `revise`'s checks of what changed, nor its tie-breaks for the marked plan. A level
        is settled piece by piece on views of the chunks' rows (`level_pieces`)."""
        self.weigh_deferred()
        # Without directions, one pass over each row: joining a level's pieces (the waves'
        # chunks give a level one per chunk) would copy every row once more, which costs
        # more than a piece's few dozen array operations unless the pieces are small. With
        # directions a piece costs a few dozen operations per direction: joined as in
        # `revise` (shear mold under complexity: 0.27 s against 0.36 s unjoined).
        most, least = (MAX_PIECES, PIECE_ROWS) if self.tracks else (len(self._chunks), SETTLE_ROWS)
        for size in sorted(self._levels):
            for columns, rows in self.level_pieces(size, most=most, least=least):
                self._settle_piece(columns, rows)
        self.solved[:] = True  # every value is final: nothing is left to expand
        self.fresh_levels.clear()
        self.dead_levels.clear()

    def _settle_piece(self, columns: tuple[np.ndarray, ...], rows: np.ndarray | int) -> None:
        """`settle_complete` on the owners of the splits `columns` (each owner's rows
        contiguous, all of one level), whose row ids are `rows` (an array, or the first)."""
        owner, base, moving, dirs, w, balance = columns
        f = self.f
        starts = _segments(owner)
        nodes = owner[starts]
        if self.tracks:
            sides = (base, moving, dirs, w, balance)
            per_dir, per_row = self._per_direction(f, sides, starts)
            self._settle_states(
                f, self.solved, self.choice, self.choice_dir, sides, rows, nodes, per_dir, per_row
            )
            return
        vals = w + f[base, 0] + f[moving, 0]
        mins = np.minimum.reduceat(vals, starts)
        lengths = np.diff(np.append(starts, len(vals)))
        hit = np.flatnonzero(vals == np.repeat(mins, lengths))
        first = hit[np.searchsorted(hit, starts)]
        f[nodes, 0] = mins
        self.choice[nodes, 0] = rows + first if isinstance(rows, int) else rows[first]
        low = dirs[first] & (~dirs[first] + np.uint64(1))  # the lowest direction
        self.choice_dir[nodes, 0] = np.log2(np.maximum(low, 1).astype(np.float64)).astype(np.int64)

    def _revise_level(
        self,
        f: np.ndarray,
        solved: np.ndarray,
        choice: np.ndarray,
        choice_dir: np.ndarray,
        columns: tuple[np.ndarray, ...],
        rows: np.ndarray | int,
    ) -> None:
        """Settle the owners of the splits `columns` (of one level; each owner's rows
        contiguous), whose row ids are `rows` (an array, or the first of a range)."""
        owner, base, moving, dirs, w, balance = columns
        balance = balance.astype(np.int64)
        starts = _segments(owner)
        nodes = owner[starts]
        if not self.tracks:
            vals = w + f[base, 0] + f[moving, 0]
            done = solved[base, 0] & solved[moving, 0]
            known = self.is_expanded | (self.status != OPEN)  # expanded, tip or dead
            ready = known[base] & known[moving]
            key = balance + self.solved_bonus * (2 * done + (done | ready))
            mins, first = _pick(vals, key, starts)
            f[nodes, 0] = mins
            choice[nodes, 0] = rows + first if isinstance(rows, int) else rows[first]
            low = dirs[first] & (~dirs[first] + np.uint64(1))
            choice_dir[nodes, 0] = np.log2(np.maximum(low, 1).astype(np.float64)).astype(np.int64)
            solved[nodes, 0] = solved[base[first], 0] & solved[moving[first], 0]
            return
        nd = self.n_dirs
        sides = (base, moving, dirs, w, balance)
        per_dir, per_row, per_balance = self._per_direction_balanced(f, solved, sides, starts)
        big = np.iinfo(np.int64).max
        for e in range(self.states):
            charged = per_dir + (0.0 if e == self.none else self.change)
            if e != self.none:
                charged[:, e] = per_dir[:, e]
            low = charged.min(axis=1)
            near = charged <= _tied(low)[:, None]
            key = np.where(
                near & (per_row >= 0),
                (nd + 1) * (-per_balance) + np.arange(nd),
                big,
            )
            d_pick = key.argmin(axis=1)
            low = charged[np.arange(len(nodes)), d_pick]  # the chosen one's value
            ok = np.isfinite(low)
            f[nodes, e] = low
            r = per_row[np.arange(len(nodes)), d_pick]
            choice[nodes[ok], e] = rows + r[ok] if isinstance(rows, int) else rows[r[ok]]
            choice_dir[nodes[ok], e] = d_pick[ok]
            tb, tm = base[r[ok]], moving[r[ok]]
            solved[nodes[ok], e] = solved[tb, d_pick[ok]] & solved[tm, d_pick[ok]]

    def _per_direction(
        self, f: np.ndarray, sides: tuple[np.ndarray, ...], starts: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Per owner of the level's rows and direction d: the cheapest split done along d
        and its row (-1 for none), the first among equal ones (the dynamic programme's pass,
        `hyperarc.plans.best.cost_table`), every direction at once."""
        base, moving, dirs, w, _ = sides
        nd = self.n_dirs
        lengths = np.diff(np.append(starts, len(w)))
        if len(w) * nd > WIDE_CELLS:  # one direction at a time: no (rows, |D|) temporaries
            per_dir = np.full((len(starts), nd), math.inf)
            per_row = np.full((len(starts), nd), -1, dtype=np.int64)
            for d in range(nd):
                allowed = (dirs & np.uint64(1 << d)) != 0
                if not allowed.any():
                    continue
                vals = np.where(allowed, w + f[base, d] + f[moving, d], math.inf)
                mins = np.minimum.reduceat(vals, starts)
                hit = np.flatnonzero((vals == np.repeat(mins, lengths)) & allowed)
                at = np.searchsorted(hit, starts)
                found = np.isfinite(mins)
                per_dir[:, d] = mins
                per_row[found, d] = hit[at[found]]
            return per_dir, per_row
        shifts = np.arange(nd, dtype=np.uint64)
        allowed_2d = (dirs[:, None] >> shifts[None, :]) & np.uint64(1) != 0
        vals_2d = np.where(allowed_2d, w[:, None] + f[base, :nd] + f[moving, :nd], math.inf)
        per_dir = np.minimum.reduceat(vals_2d, starts, axis=0)
        hit_2d = (vals_2d == np.repeat(per_dir, lengths, axis=0)) & allowed_2d
        last = len(w)
        index = np.where(hit_2d, np.arange(last)[:, None], last)
        first = np.minimum.reduceat(index, starts, axis=0)
        return per_dir, np.where(first < last, first, -1)

    def _settle_states(
        self,
        f: np.ndarray,
        solved: np.ndarray,
        choice: np.ndarray,
        choice_dir: np.ndarray,
        sides: tuple[np.ndarray, ...],
        rows: np.ndarray | int,
        nodes: np.ndarray,
        per_dir: np.ndarray,
        per_row: np.ndarray,
    ) -> None:
        """The owners' estimate, choice and solved flag in every state e at once, from the
        cheapest split per direction (`_per_direction`), ties to the lowest direction:
        coming in along e, a split done along d != e pays the change (none: no charge)."""
        base, moving = sides[0], sides[1]
        nd, k = self.n_dirs, len(nodes)
        exists = per_row >= 0
        charged = per_dir + self.change  # along d, after an operation along another direction
        low = np.empty((k, self.states))
        low[:, :nd] = np.minimum(per_dir, charged.min(axis=1)[:, None])  # along e: no charge
        low[:, nd] = per_dir.min(axis=1)
        # pick[r, e]: the lowest direction d of equal value (d == e uncharged; none: none).
        equal = charged[:, None, :] == low[:, :nd, None]
        equal[:, np.arange(nd), np.arange(nd)] = per_dir == low[:, :nd]
        equal = np.concatenate([equal, (per_dir == low[:, nd, None])[:, None, :]], axis=1)
        equal &= exists[:, None, :]
        pick = equal.argmax(axis=2)
        ok = np.isfinite(low)
        at = np.arange(k)[:, None]
        r = per_row[at, pick]
        f[nodes] = low
        chosen = rows + r if isinstance(rows, int) else rows[r]
        choice[nodes] = np.where(ok, chosen, -1)
        choice_dir[nodes] = np.where(ok, pick, -1)
        done = solved[base[r], pick] & solved[moving[r], pick]
        solved[nodes] = ok & done

    def _per_direction_balanced(
        self,
        f: np.ndarray,
        solved: np.ndarray,
        columns: tuple[np.ndarray, ...],
        starts: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """`_per_direction`, among equal splits one whose sides are solved, then the most
        balanced, then the first, every direction at once; and the key of each choice (-1
        for none)."""
        base, moving, dirs, w, balance = columns
        nd = self.n_dirs
        done = solved[base, :nd] & solved[moving, :nd]
        known = self.is_expanded | (self.status != OPEN)  # expanded, tip or dead
        ready = (known[base] & known[moving])[:, None] | done
        key = balance[:, None] + self.solved_bonus * (2 * done + ready)
        # Every direction at once: per row and direction d, the split's value done along d
        # (inf where d is not one of its directions), then per node and d the cheapest row,
        # the most balanced among equal ones, then the first (`_pick`, column-wise).
        shifts = np.arange(nd, dtype=np.uint64)
        allowed = (dirs[:, None] >> shifts[None, :]) & np.uint64(1) != 0
        vals = np.where(allowed, w[:, None] + f[base, :nd] + f[moving, :nd], math.inf)
        lengths = np.diff(np.append(starts, len(vals)))
        per_dir = np.minimum.reduceat(vals, starts, axis=0)
        at_min = (vals <= _tied(np.repeat(per_dir, lengths, axis=0))) & allowed
        weighed = np.where(at_min, key, -1)
        best_balance = np.maximum.reduceat(weighed, starts, axis=0)
        hit = at_min & (key == np.repeat(best_balance, lengths, axis=0))
        last = len(vals)
        index = np.where(hit, np.arange(last)[:, None], last)
        first = np.minimum.reduceat(index, starts, axis=0)
        found = first < last
        chosen = np.where(found, first, 0)
        per_dir = np.where(found, vals[chosen, np.arange(nd)[None, :]], math.inf)
        return per_dir, np.where(found, first, -1), np.where(found, best_balance, -1)

    # ----------------------------------------------------------------- the marked plan
    def _marked_split(self, node: int, e: int) -> tuple[int, int, int, int]:
        """Row, direction, base and moving of the node's marked split in state e."""
        row, d = int(self.choice[node, e]), int(self.choice_dir[node, e])
        _, base, moving, _, _ = self.row(row)
        return row, d, base, moving

    def walk(self) -> list[int]:
        """Unexpanded open nodes the marked choices reach from the product."""
        tips: list[int] = []
        seen: set[tuple[int, int]] = set()
        stack = [(0, self.none)]
        while stack:
            node, e = stack.pop()
            if (node, e) in seen or self.status[node] != OPEN:
                continue
            seen.add((node, e))
            if not self.is_expanded[node]:
                tips.append(node)
                continue
            if self.choice[node, e] < 0 or self.solved[node, e]:
                continue
            _, d, b, m = self._marked_split(node, e)
            t = d if self.tracks else 0
            stack += [(m, t), (b, t)]
        return list(dict.fromkeys(tips))

    def lookahead(self, budget: int, tips: list[int]) -> list[int]:
        """Up to `budget` unexpanded open nodes that lie on a partial plan whose estimate is
        within `SLACK` of the product's: first those inside a tip of the marked plan, largest
        first, then the others, cheapest first (module docstring).

        A known node inside a tip is likely a node of the tip's own disassembly, one the
        marked plan reaches in a later round once the nodes between are expanded; taking the
        largest first expands down the marked plan several levels per round (a plan that
        peels one part at a time off a stack of 200 is 199 levels deep, all of whose nodes
        the product's first expansion already finds).

        A node's outside cost is the least estimate of the rest of a partial plan through it
        (0 at the product; through a split of a parent: the parent's outside cost plus the
        split's weight and its other side's estimate), computed from the largest nodes down;
        outside cost plus the node's own estimate is the best partial plan through it.
        """
        if budget <= 0:
            return []
        owner, base, moving, _, w, _ = self.split_rows
        f = self.f.min(axis=1)
        outside = np.full(len(f), math.inf)
        outside[0] = 0.0
        for size in sorted(self._levels, reverse=True):
            rows = self.level_rows(size)
            assert rows is not None
            b, m = base[rows], moving[rows]
            through = outside[owner[rows]] + w[rows]
            # The rest of the plan beside each side (inf where the other side is dead).
            np.minimum.at(outside, b, through + f[m])
            np.minimum.at(outside, m, through + f[b])
        best = outside + f
        open_ = (self.status == OPEN) & ~self.is_expanded
        limit = float(self.f[0, self.none]) * (1.0 + SLACK) + 1e-9
        fresh = np.flatnonzero(open_ & (best <= limit))
        fresh = fresh[np.argsort(best[fresh], kind="stable")]
        if len(fresh) <= budget or not tips:
            return fresh[:budget].tolist()
        n = self.assembly.n_parts
        masks = self.mask_rows[fresh]  # rows already held: no Python int converted again
        inside = np.zeros(len(fresh), dtype=bool)
        for tip in as_masks([self.masks[t] for t in tips], n):
            inside |= same_masks(masks & tip, masks)
        sizes = self.sizes[fresh]
        first = fresh[inside][np.argsort(-sizes[inside], kind="stable")]
        return np.concatenate([first, fresh[~inside]])[:budget].tolist()

    def plan_node(self, node: int, e: int) -> PlanNode:
        mask = self.masks[node]
        if self.status[node] == TIP:
            return PlanNode(mask)
        row, d, b, m = self._marked_split(node, e)
        t = d if self.tracks else 0
        charge = self.change if self.tracks and e != self.none and d != e else 0.0
        _, _, _, dirs, w = self.row(row)
        return PlanNode(mask, self.plan_node(b, t), self.plan_node(m, t), d, w, charge, None, dirs)


def ao_star(
    assembly: Assembly,
    cost: PlanCost,
    goal: Goal | None = None,
    *,
    expander: Expander | None = None,
    max_expanded: int | None = None,
    progress: ProgressCallback | None = None,
    dp_limit: int = DP_LIMIT,
    time_limit: float | None = None,
) -> AOStarResult:
    """The cheapest plan of `assembly` under `cost` by AO* (module docstring).

    `expander` generates the splits of node batches (default: the assembly's own checkers);
    `max_expanded` stops with `LimitExceeded` past that many expanded nodes. `progress` is
    called after each round as ``progress(nodes_expanded, nodes_found, hyperarcs)``, the
    shape `hyperarc.andor.generate` reports in. `dp_limit`: once the product's estimate has
    risen above its bound (the bounds are loose and the best-first search would expand most
    of the graph), every node found is expanded, wave by wave, while at most that many
    nodes are found; a complete graph within it is solved by the dynamic programme
    (`AOStarResult.solved_by` "dp"), a larger one leaves the search to go on best-first.
    0: never.

    `time_limit`: seconds of the process's CPU time (`CLOCK`: one budget buys the same
    search whatever else the machine runs) after which the best-first search stops,
    checked between rounds and between a round's expander calls. The result's plan is then
    the cheapest complete plan known: the marked plan, each of its unexpanded tips completed
    by a greedy descent (`_Greedy`: each node split by its split of least weight plus
    direction-change charge plus sides' estimates; backing off to the next split below a
    dead end), or the greedy descent from the product when that costs less. Its cost is the sum
    of the cost's own weights over its operations. `AOStarResult.lower_bound` is the
    product's estimate at the stop, a proven lower bound (every estimate is admissible),
    and `optimal` is False unless the plan's cost meets that bound. The descents before the
    rounds and the completion are not counted against the limit: the completion expands at
    most one node per operation of the plan not expanded yet. None: no limit.

    Parameters
    ----------
    assembly : Assembly
        The product.
    cost : PlanCost
        The cost to minimise.
    goal : Goal, optional
        The pieces on hand (default: none, plans down to single parts).
    expander : Expander, optional
        Splits node batches (default: the assembly's own checkers).
    max_expanded : int, optional
        The most nodes expanded before `LimitExceeded`.
    progress : callable, optional
        ``progress(nodes_expanded, nodes_found, hyperarcs)`` after each round.
    dp_limit : int, optional
        The most nodes the dynamic programme takes over at (0: never).
    time_limit : float, optional
        Seconds of CPU time after which the search returns the cheapest plan it knows and
        a proven lower bound (default: none, search to the optimum).

    Returns
    -------
    AOStarResult
        The plan and the search's effort (`optimal` False and `lower_bound` when the
        time limit stopped it).

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.plans.costs import resolve_cost
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> rounds = []
    >>> result = ao_star(satellite, resolve_cost("operations", satellite), dp_limit=0,
    ...                  progress=lambda *counts: rounds.append(counts))
    >>> result.plan.cost, rounds
    (4.0, [(1, 5, 2), (3, 6, 4), (4, 10, 6), (6, 11, 8)])
    >>> ao_star(satellite, resolve_cost("operations", satellite)).solved_by  # 5 parts: by DP
    'dp'

    With no time at all, the first round's marked plan completed greedily, and its gap:

    >>> stopped = ao_star(satellite, resolve_cost("freedom", satellite), dp_limit=0,
    ...                   time_limit=0)
    >>> stopped.optimal, stopped.plan.cost, stopped.lower_bound, stopped.gap
    (False, 5.0, 4.0, 0.2)

    (5 is the optimum here, but the search stopped before proving it.)
    """
    from hyperarc.andor.explain import inseparable_pair  # loaded when a search runs

    if time_limit is not None:
        time_limit = check_number(time_limit, "time_limit", low=0.0)
    started = CLOCK()

    def spent() -> bool:
        return time_limit is not None and CLOCK() - started >= time_limit

    goal = goal or Goal()
    if dp_limit > 0 and assembly.n_parts <= DP_PARTS:
        return _small_by_dp(assembly, cost, goal, expander, max_expanded, progress)
    expander = expander or Expander(assembly)
    if inseparable_pair(assembly, expander.checkers, goal.on_hand) is not None:
        # No plan, proved by two parts no split separates: the search would only find it by
        # exhausting every node (no bound rises while some plan might still reach the tips).
        return AOStarResult(None, 0, 1, 0, 0)
    if (
        assembly.n_parts > DESCENT_PARTS
        and not goal.on_hand
        and (max_expanded is None or max_expanded >= assembly.n_parts - 1)
    ):
        descended = _descend(assembly, cost, expander, progress)
        if descended is not None:
            return descended
    if assembly.n_parts > SPLIT_DESCENT_PARTS and not goal.on_hand:
        # No one-part plan meets the estimate: one taking groups off may (`_descend_splits`).
        descended = _descend_splits(assembly, cost, expander, progress, max_expanded)
        if descended is not None:
            return descended
    search = _Search(assembly, cost, goal, expander)
    search.add_nodes(as_masks([assembly.product], assembly.n_parts), defer=True)
    if search.status[0] != OPEN:  # the product is a tip (one part, or on hand) or dead
        total = 0.0 if search.status[0] == TIP else math.inf
        tip = search.status[0] == TIP
        plan = Plan(total, PlanNode(assembly.product), assembly.parts) if tip else None
        return AOStarResult(plan, 0, 1, 0, 0)

    def report() -> None:
        if max_expanded is not None and search.expanded > max_expanded:
            raise LimitExceeded(
                f"AO* stopped: more than {max_expanded} nodes expanded; raise {{max_expanded}}",
                parameters=("max_expanded",),
            )
        if progress is not None:
            progress(search.expanded, len(search.masks), search.hyperarcs)

    search.expand_product()
    rounds = 1
    report()
    # Whether the product's estimate has risen above its bound: the bounds are loose, and
    # rounds grow with the explicit graph; while it has not, a fixed batch, mostly down the
    # marked plan (`_Search.lookahead`).
    start = float(search.estimate[0, search.none])

    def risen() -> bool:
        now = float(search.f[0, search.none])
        return now > start + 1e-9 * max(1.0, abs(start))

    loose = risen()
    # Extra nodes per round (`_Search.lookahead`); with an exact bound only while nodes have
    # few splits (the product's first expansion at most `EXACT_LOOKAHEAD` per part), where
    # the rounds saved cost more than the extra nodes.
    look = not cost.exact_bound or search.hyperarcs <= EXACT_LOOKAHEAD * assembly.n_parts
    tried_dp = dp_limit <= 0
    solved_by = "aostar"
    stopped = False
    while not search.solved[0, search.none]:
        if spent():
            stopped = True
            break
        if loose and not tried_dp:
            tried_dp = True
            limit = dp_limit if max_expanded is None else min(dp_limit, max_expanded)
            rounds, complete = _expand_all(search, limit, rounds, report, spent)
            if complete:
                search.settle_complete()
                solved_by = "dp"
                break
            search.revise()
            search.bound_deferred()
            search.revise()
            continue
        tips = search.walk()
        if not tips:
            break
        if look:
            grown = GROWTH * search.expanded if loose else 0
            budget = max(LOOKAHEAD, grown) - len(tips)
            tips = list(dict.fromkeys([*tips, *search.lookahead(budget, tips)]))
        rounds += 1
        search.expand(tips, spent=spent if time_limit is not None else None)
        search.revise()
        report()
        loose = loose or risen()
    total = float(search.f[0, search.none])
    if stopped and math.isfinite(total):
        plan = _Greedy(search).complete()
        # A plan costing the bound (within `_tied`) is proved optimal all the same.
        proved = plan is not None and plan.cost <= float(_tied(np.asarray(total)))
        return AOStarResult(
            plan,
            search.expanded,
            len(search.masks),
            search.hyperarcs,
            rounds,
            solved_by,
            optimal=proved,
            lower_bound=total,
        )
    plan = None
    if math.isfinite(total):
        plan = Plan(total, search.plan_node(0, search.none), assembly.parts)
    return AOStarResult(
        plan, search.expanded, len(search.masks), search.hyperarcs, rounds, solved_by
    )


class _Greedy:
    """The cheapest complete plan a search stopped by its time limit knows (`ao_star`).

    From the product, expanded nodes follow their marked choice (the revision's cheapest
    split in the state reached); an unexpanded open node is completed by a greedy descent:
    expanded apart (the expander alone, one call per node), each of its splits and allowed
    directions valued as the search values them (weight, direction-change charge, both
    sides' estimates) and tried cheapest first, then the most balanced, a split whose side
    leads only to dead ends passed over for the next. The descent is memoised per node and
    state, so a node shared by several splits is expanded once and a dead end found once.
    The plan's cost is then its operations' weights and charges, the cost's own figures.
    """

    def __init__(self, search: _Search):
        self.search = search
        self.memo: dict[tuple[int, int], PlanNode | None] = {}

    def complete(self) -> Plan | None:
        """The cheaper of the marked plan completed and the greedy descent from the product
        (None if neither is a plan). Neither is always the cheaper: on the push device the
        marked plan completed costs 202.2 under complexity against the descent's 200.25,
        and 331.8 under freedom against 335.8; the descent shares the completion's
        expansions (`memo`) and costs at most one expansion per operation."""
        s = self.search
        found = [self.marked(0, s.none), self.dive(s.masks[0], s.none)]
        plans = [root for root in found if root is not None]
        if not plans:
            return None
        root = min(plans, key=lambda plan: plan.cost)  # the marked plan first among equals
        return Plan(root.cost, root, s.assembly.parts)

    def marked(self, node: int, e: int) -> PlanNode | None:
        s = self.search
        mask = s.masks[node]
        if s.status[node] == TIP:
            return PlanNode(mask)
        if s.status[node] != OPEN:
            return None
        if not s.is_expanded[node]:
            return self.dive(mask, e)
        if s.choice[node, e] < 0 or not math.isfinite(float(s.f[node, e])):
            return None
        row, d, b, m = s._marked_split(node, e)
        t = d if s.tracks else 0
        charge = s.change if s.tracks and e != s.none and d != e else 0.0
        base = self.marked(b, t)
        moving = None if base is None else self.marked(m, t)
        if base is None or moving is None:
            return None
        _, _, _, dirs, w = s.row(row)
        return PlanNode(mask, base, moving, d, w, charge, None, dirs)

    def dive(self, mask: int, e: int) -> PlanNode | None:
        """The greedy plan of the open node `mask` reached in state `e`, or None."""
        key = (mask, e)
        if key in self.memo:
            return self.memo[key]
        self.memo[key] = None  # a side is smaller than its node: no cycle, but be safe
        s = self.search
        n = s.assembly.n_parts
        try:
            splits = s.expander(as_masks([mask], n))
        except LimitExceeded:  # the expander's memory budget: no plan through this node
            return None
        if not len(splits):
            return None
        k = len(splits)
        if s.sided:
            assert isinstance(s.cost, SideWeights)
            sides = s.cost.side_weights(s.assembly, np.concatenate([splits.base, splits.moving]))
            weights = s._checked(sides[:k] + sides[k:])
        else:
            batch = SplitBatch(splits.parent, splits.base, splits.moving, splits.directions)
            weights = s._checked(s.cost.split_weights(s.assembly, batch))
        unique, inverse = unique_masks(np.concatenate([splits.base, splits.moving]))
        inverse = np.asarray(inverse).reshape(-1)
        status = s.goal.status(unique)
        est = s.bounds(unique)
        est[status == TIP] = 0.0
        est[status == DEAD] = math.inf
        dirs = np.asarray(splits.directions, dtype=np.uint64)
        # value[c, d]: split c along direction d, inf where d is not allowed.
        value = np.full((k, s.n_dirs), math.inf)
        for d in range(s.n_dirs):
            t = d if s.tracks else 0
            charge = s.change if s.tracks and e != s.none and d != e else 0.0
            allowed = (dirs >> np.uint64(d)) & np.uint64(1) != 0
            v = weights + charge + est[inverse[:k], t] + est[inverse[k:], t]
            value[allowed, d] = v[allowed]
        balance = np.minimum(popcounts(splits.base), popcounts(splits.moving))
        flat = value.reshape(-1)
        order = np.lexsort((-np.repeat(balance, s.n_dirs), flat))
        order = order[np.isfinite(flat[order])]
        base_ints, moving_ints = mask_ints(splits.base), mask_ints(splits.moving)
        result = None
        for cell in order.tolist():
            c, d = divmod(cell, s.n_dirs)
            t = d if s.tracks else 0
            base = self.side(base_ints[c], int(status[inverse[c]]), t)
            if base is None:
                continue
            moving = self.side(moving_ints[c], int(status[inverse[k + c]]), t)
            if moving is None:
                continue
            charge = s.change if s.tracks and e != s.none and d != e else 0.0
            result = PlanNode(mask, base, moving, d, float(weights[c]), charge, None, int(dirs[c]))
            break
        self.memo[key] = result
        return result

    def side(self, mask: int, status: int, t: int) -> PlanNode | None:
        if status == TIP:
            return PlanNode(mask)
        if status == DEAD:
            return None
        return self.dive(mask, t)


def _small_by_dp(
    assembly: Assembly,
    cost: PlanCost,
    goal: Goal,
    expander: Expander | None,
    max_expanded: int | None,
    progress: ProgressCallback | None,
) -> AOStarResult:
    """A product of at most `DP_PARTS` parts: the complete graph (at most 2^n - 1 nodes)
    generated with the expander's checkers and solved by the dynamic programme of
    `hyperarc.plans.best` (AO*'s bounds and rounds cost more than the whole graph)."""
    graph = generate(assembly, progress=progress, expander=expander)  # None: its own
    opened = goal.status(graph.node_masks) == OPEN  # splittable, not on hand, not dead
    expanded = int(np.count_nonzero(opened))
    if max_expanded is not None and expanded > max_expanded:
        raise LimitExceeded(
            f"AO* stopped: more than {max_expanded} nodes expanded; raise {{max_expanded}}",
            parameters=("max_expanded",),
        )
    plan = best_plan(graph, cost, goal)
    return AOStarResult(plan, expanded, graph.n_nodes, graph.n_hyperarcs, 0, "dp")


def _expand_all(
    search: _Search,
    limit: int,
    rounds: int,
    report: Callable[[], None],
    spent: Callable[[], bool] | None = None,
) -> tuple[int, bool]:
    """Expand every open node found, and those they lead to, wave by wave, while at most
    `limit` nodes are found (and, with `spent`, until it says the time is up); the rounds
    made, and whether no open node is left unexpanded (the explicit graph is then the
    complete graph reachable from the product)."""
    while True:
        todo = search.unexpanded()
        if not len(todo):
            return rounds, True
        if len(search.masks) > limit or (spent is not None and spent()):
            return rounds, False
        rounds += 1
        try:
            within = search.expand(todo.tolist(), defer=True, limit=limit)
        except LimitExceeded:  # the expander's memory budget: a chunk refused before any
            return rounds, False  # change, so the best-first search goes on from here
        report()
        if not within:
            return rounds, False


def _cut_parts(mask: int, neighbours: tuple[int, ...]) -> tuple[int, int]:
    """The parts of `mask` reached from its lowest through `neighbours` (one mask per part)
    inside it, and those of them whose removal disconnects the rest (the articulation
    points, by Hopcroft and Tarjan's depth-first search, here without recursion)."""
    root = (mask & -mask).bit_length() - 1
    order = {root: 0}  # discovery rank
    low = {root: 0}  # the least rank reachable from the subtree by one back edge
    cut = 0
    root_children = 0
    stack = [(root, -1, neighbours[root] & mask)]
    while stack:
        v, parent, rest = stack[-1]
        if rest:
            bit = rest & -rest
            stack[-1] = (v, parent, rest ^ bit)
            w = bit.bit_length() - 1
            if w in order:
                if w != parent:
                    low[v] = min(low[v], order[w])
            else:
                order[w] = low[w] = len(order)
                stack.append((w, v, neighbours[w] & mask))
            continue
        stack.pop()
        if parent < 0:
            continue
        low[parent] = min(low[parent], low[v])
        if parent == root:
            root_children += 1
        elif low[v] >= order[parent]:
            cut |= 1 << parent
    if root_children >= 2:
        cut |= 1 << root
    return sum(1 << v for v in order), cut


def _one_part_splits(
    assembly: Assembly, mask: int, graphs: tuple[tuple[int, ...], ...]
) -> tuple[list[int], list[int], list[int], tuple[tuple[int, ...], ...]]:
    """The splits of `mask` with a single part on one side, as `separable_splits` writes
    them (the base holds the lowest part): each other part leaving the rest, then the rest
    leaving the lowest part; ``(base, moving, directions, known)`` with the directions
    declared blocking allows (no part of the moving side hits one of the base along them),
    those with none left out. Through each graph of `graphs` (the expander's pruning) that
    connects `mask`, the splits whose larger side it would leave disconnected (a part whose
    removal cuts it) are left out too, and `known` lists those graphs: both sides of every
    split returned are connected through them, so the checkers need not test it again."""
    hits = assembly.hits
    nd = len(hits)
    low = (mask & -mask).bit_length() - 1
    rest = mask ^ (1 << low)
    cuts = 0
    known = []
    for graph in graphs:
        reached, cut = _cut_parts(mask, graph)
        if reached == mask:
            cuts |= cut
            known.append(graph)
    bases, movings, dirs = [], [], []
    hit_low = 0  # the directions along which some part of the rest hits the lowest part
    for i in bits(rest):
        allowed = 0
        base = mask ^ (1 << i)
        for d in range(nd):
            row = hits[d][i]
            if not row & base:
                allowed |= 1 << d
            if row >> low & 1:
                hit_low |= 1 << d
        if allowed and not cuts >> i & 1:
            bases.append(base)
            movings.append(1 << i)
            dirs.append(allowed)
    complement = ((1 << nd) - 1) & ~hit_low
    if rest & (rest - 1) and complement and not cuts >> low & 1:  # the rest leaves it
        bases.append(1 << low)
        movings.append(rest)
        dirs.append(complement)
    return bases, movings, dirs, tuple(known)


@dataclass(frozen=True)
class _DescentStart:
    """What both descents read before their first node: the product's size, its directions,
    the cost's direction-change states (`none` the state before any operation), whether
    the sides' connected bounds hold, and the product's estimate in state `none`."""

    n: int
    nd: int
    tracks: bool
    change: float
    none: int
    connected: bool
    root: float


def _descent_start(
    assembly: Assembly, cost: PlanCost, expander: Expander, least: int | None = None
) -> _DescentStart | None:
    """The descents' common start, or None where it does not run: a product with fewer
    than `least` (default `DESCENT_SPLITS`) one-part splits has few splits in all (a
    stack, a chain: the rounds' extra nodes are cheap there; told without expanding the
    product, which the search would do again), or a product whose estimate is not
    finite."""
    n = assembly.n_parts
    nd = len(assembly.directions)
    tracks = cost.direction_change != 0.0
    none = nd if tracks else 0
    connected = sides_connected(assembly, expander)
    product = assembly.product
    graphs = expander.pruning.connected_through
    least = DESCENT_SPLITS if least is None else least  # read when called: tests patch it
    if len(_one_part_splits(assembly, product, graphs)[0]) < least:
        return None
    whole = connected and _reaches_all(product, assembly.contact_neighbours)
    root = float(estimates(assembly, cost, as_masks([product], n), connected=whole)[0, none])
    if not math.isfinite(root):
        return None
    return _DescentStart(n, nd, tracks, float(cost.direction_change), none, connected, root)


def _descent_weights(assembly: Assembly, cost: PlanCost, batch: SplitBatch) -> np.ndarray | None:
    """The weights of `batch`'s splits (a `SideWeights` cost: the sum of its two sides'
    values, in one call over both), or None if one is negative or not finite (the search,
    which the descent then leaves the product to, reports the cost's fault)."""
    if isinstance(cost, SideWeights):
        sides = cost.side_weights(assembly, np.concatenate([batch.base, batch.moving]))
        weights = np.asarray(sides[: len(batch)] + sides[len(batch) :], dtype=np.float64)
    else:
        weights = np.asarray(cost.split_weights(assembly, batch), dtype=np.float64)
    if not np.all(np.isfinite(weights)) or (len(weights) and weights.min() < 0):
        return None
    return weights


def _proved_total(paid: list[tuple[float, float]], root: float) -> float | None:
    """A descended plan's cost (the sum of its operations' weights and charges, `paid`), or
    None when it exceeds the product's estimate `root` past `_tied`'s tolerance (each
    node's slack within the tolerance can add up past it): only a plan costing the
    estimate is proved optimal."""
    total = math.fsum(w + charge for w, charge in paid)
    return None if total > float(_tied(np.asarray(root))) else total


def _descend(
    assembly: Assembly,
    cost: PlanCost,
    expander: Expander,
    progress: ProgressCallback | None,
) -> AOStarResult | None:
    """A plan whose cost is the product's estimate, made of one-part splits, or None.

    From the product down, each node S, reached along direction e, is split by a one-part
    split (`_one_part_splits`, admitted by the expander's checkers) whose weight plus
    direction-change charge plus its larger side's estimate (the single part is a tip)
    equals S's estimate within `_tied`: the first such split in order of weight, its
    cheapest direction. The larger side is split next. The plan's cost, the sum of its
    operations' weights and charges, is then the product's estimate, a lower bound on every
    plan's cost: it is optimal, proven without generating S's other splits. A row of 200
    parts on a base has ~20,000 splits per node, and all of them, generated and bounded
    for each of the 199 nodes of a plan, took minutes; here a node costs its one-part
    splits' checks and the estimates of a few of their sides.

    None as soon as a node has no such split (the bound is not tight there, or the
    cheapest plans take larger subassemblies apart): the search then starts from the
    product as usual, and what the descent did is lost (per node passed, the checks of at
    most |S| splits and two estimate calls).
    """
    start = _descent_start(assembly, cost, expander)
    if start is None:
        return None
    n, tracks, change, none = start.n, start.tracks, start.change, start.none
    connected, graphs = start.connected, expander.pruning.connected_through
    node, e, target = assembly.product, none, start.root
    steps: list[tuple[int, int, int, int, float, float, int]] = []
    found, arcs = 1 + n, 0  # the product and its parts (tips), then each side weighed
    while node & (node - 1):
        bases, movings, dirs, known = _one_part_splits(assembly, node, graphs)
        if not bases:
            return None
        k = len(bases)
        batch = SplitBatch(
            as_masks([node] * k, n),
            as_masks(bases, n),
            as_masks(movings, n),
            np.asarray(dirs, dtype=np.uint64),
            connected_through=known,
        )
        admitted = np.asarray(expander.chain.admit(assembly, batch), dtype=np.uint64)
        keep = np.flatnonzero(admitted != 0)
        if not len(keep):
            return None
        batch = SplitBatch(batch.parent[keep], batch.base[keep], batch.moving[keep], admitted[keep])
        weights = _descent_weights(assembly, cost, batch)
        if weights is None:
            return None  # the search reports the cost's fault
        arcs += len(keep)
        # The side to split next: the base, unless it is the lowest part alone.
        big = [bases[c] if bases[c] & (bases[c] - 1) else movings[c] for c in keep.tolist()]
        order = np.argsort(weights, kind="stable")
        limit = float(_tied(np.asarray(target)))
        chosen = None
        for group in (order[:DESCENT_GROUP], order[DESCENT_GROUP:]):
            if not len(group):
                continue
            sides_est = estimates(
                assembly, cost, as_masks([big[c] for c in group.tolist()], n), connected=connected
            )
            found += len(group)
            for row, c in enumerate(group.tolist()):
                best = None
                for d in bits(int(batch.directions[c])):
                    t = d if tracks else 0
                    charge = change if tracks and e != none and d != e else 0.0
                    value = float(weights[c]) + charge + float(sides_est[row, t])
                    if value <= limit and (best is None or value < best[0]):
                        best = (value, d, t, charge)
                if best is not None:
                    chosen = (c, row, best)
                    break
            if chosen is not None:
                break
        if chosen is None:
            return None
        c, row, (_, d, t, charge) = chosen
        c_all = int(keep[c])
        steps.append(
            (
                node,
                bases[c_all],
                movings[c_all],
                d,
                float(weights[c]),
                charge,
                int(batch.directions[c]),
            )
        )
        if progress is not None and len(steps) % DESCENT_REPORT == 0:
            progress(len(steps), found, arcs)
        node, e = big[c], t
        target = float(sides_est[row, t])
    total = _proved_total([(w, charge) for *_, w, charge, _ in steps], start.root)
    if total is None:
        return None
    plan = PlanNode(node)
    for parent, base, moving, d, w, charge, allowed in reversed(steps):
        tip = PlanNode(moving if base & (base - 1) else base)
        below = (plan, tip) if base & (base - 1) else (tip, plan)
        plan = PlanNode(parent, below[0], below[1], d, w, charge, None, allowed)
    if progress is not None:
        progress(len(steps), found, arcs)
    return AOStarResult(Plan(total, plan, assembly.parts), len(steps), found, arcs, 1)


#: Products of more than this many parts whose first expansion gives at least
#: `SPLIT_DESCENT_SPLITS` and at most `SPLIT_DESCENT_MOST` splits per part are first tried by
#: `_descend_splits`. Past the most, bounding every side of the product's splits is itself
#: the cost (a 6 x 6 grid of tiles: 1.1 million splits, ~10 s under freedom), and the
#: search, which does it again if the descent fails, would pay it twice.
SPLIT_DESCENT_PARTS = 32
SPLIT_DESCENT_SPLITS = 8
SPLIT_DESCENT_MOST = 1024
#: Under a cost with an exact bound, `_descend_splits` runs on products with at least this
#: many one-part splits (`_one_part_splits`), whatever their splits per part: the push
#: device (64 parts, 9 one-part splits, 9 splits at the product) plans in 63 expansions
#: instead of the rounds' 1,888 (0.5 s against 3.6 s CPU), while a stack or a chain (2)
#: keeps the rounds, whose lookahead follows their one plan down (chain 48 under operations:
#: 0.05 s CPU by the rounds, 0.09 s by the descent).
EXACT_DESCENT_SPLITS = 4


def _descend_splits(
    assembly: Assembly,
    cost: PlanCost,
    expander: Expander,
    progress: ProgressCallback | None,
    max_expanded: int | None,
) -> AOStarResult | None:
    """A plan whose cost is the product's estimate, found by expanding only its own nodes,
    or None.

    Wave by wave from the product: each node S, reached in state e with estimate h(S), is
    expanded, and split by one of its splits whose weight plus direction-change charge plus
    both sides' estimates equals h(S) within `_tied` (the least such value, then the most
    balanced split, then the first); both sides of two parts or more go to the next wave
    with their estimates. If every node reached has such a split, the plan's cost (the sum
    of its operations' weights and charges) equals the product's estimate, a lower bound
    on every plan's cost, within the ties' tolerance: it is optimal. Where the cheapest
    plans take groups of parts off (a row on a base under `freedom`: runs of 64, 32, ...
    parts), a one-part descent finds no such split, and the rounds' lookahead expands far
    more nodes than the plan's n - 1 (each with thousands of splits); here only the plan's
    nodes are expanded, in as many expander calls as the plan has levels.

    None at the first node without such a split, or a dead one, or past `max_expanded`
    (the search then starts from the product: at most the plan's nodes were expanded for
    nothing), or past the expander's memory budget, or when the product has fewer than
    `SPLIT_DESCENT_SPLITS` splits per part (few splits per node: the rounds' extra nodes are
    cheap there) or more than `SPLIT_DESCENT_MOST`.
    """
    # With an exact bound every split of a node meets its estimate but those with a dead
    # side, so the descent fails only at a dead end, and with few splits per node it still
    # expands only the plan's n - 1 nodes where the rounds' extra nodes may not lead down
    # one plan (`EXACT_DESCENT_SPLITS`).
    exact = bool(cost.exact_bound)
    start = _descent_start(
        assembly, cost, expander, EXACT_DESCENT_SPLITS if exact else DESCENT_SPLITS
    )
    if start is None:
        return None
    n, nd, tracks, change, none = start.n, start.nd, start.tracks, start.change, start.none
    connected, root, product = start.connected, start.root, assembly.product
    # Per node of the plan: (base, moving, direction, weight, charge, allowed directions).
    chosen: dict[int, tuple[int, int, int, float, float, int]] = {}
    wave: list[tuple[int, int, float]] = [(product, none, root)]
    expanded = found = arcs = levels = 0
    while wave:
        levels += 1
        following: list[tuple[int, int, float]] = []
        for lo in range(0, len(wave), CHUNK_NODES):
            part = wave[lo : lo + CHUNK_NODES]
            if max_expanded is not None and expanded + len(part) > max_expanded:
                return None
            try:
                splits = expander(as_masks([mask for mask, _, _ in part], n))
            except LimitExceeded:  # the expander's memory budget: the search says so
                return None
            expanded += len(part)
            arcs += len(splits)
            if levels == 1 and not (
                (exact or SPLIT_DESCENT_SPLITS * n <= len(splits))
                and len(splits) <= SPLIT_DESCENT_MOST * n
            ):
                return None
            owner = np.asarray(splits.owner, dtype=np.int64)
            if np.any(np.bincount(owner, minlength=len(part)) == 0):
                return None  # a dead end: the search says why
            batch = SplitBatch(splits.parent, splits.base, splits.moving, splits.directions)
            weights = _descent_weights(assembly, cost, batch)
            if weights is None:
                return None  # the search reports the cost's fault
            unique, inverse = unique_masks(np.concatenate([splits.base, splits.moving]))
            inverse = np.asarray(inverse).reshape(-1)
            found += len(unique)
            est = estimates(assembly, cost, unique, connected=connected)
            est[popcounts(unique) == 1] = 0.0  # a single part is a tip
            k = len(splits)
            est_base, est_moving = est[inverse[:k]], est[inverse[k:]]
            dirs = np.asarray(splits.directions, dtype=np.uint64)
            state = np.asarray([e for _, e, _ in part], dtype=np.int64)[owner]
            value = np.full(k, math.inf)
            pick = np.zeros(k, dtype=np.int64)  # the direction used
            for d in range(nd):  # the least value over the allowed directions, the first
                allowed = (dirs >> np.uint64(d)) & np.uint64(1) != 0
                t = d if tracks else 0
                charged = np.where(tracks & (state != none) & (state != d), change, 0.0)
                v = weights + charged + est_base[:, t] + est_moving[:, t]
                better = allowed & (v < value)
                value[better] = v[better]
                pick[better] = d
            target = np.asarray([h for _, _, h in part])[owner]
            tight = value <= _tied(target)
            sizes_b = popcounts(splits.base)
            sizes_m = popcounts(splits.moving)
            balance = np.minimum(sizes_b, sizes_m)
            # Among the tight splits the most balanced (a shallow plan: few waves, small
            # nodes soon), then the fewest contacts cut: a split leaving ragged sides (a run
            # taken out of the middle of a row) can meet the estimate as well as one taking
            # an end off, but its sides' bounds are looser, and the next wave finds no tight
            # split. Then the least value, the first.
            cut = np.full(k, np.inf)
            rows = np.flatnonzero(tight)
            cut[rows] = contacts_broken(
                assembly,
                SplitBatch(splits.parent[rows], splits.base[rows], splits.moving[rows], dirs[rows]),
            )
            order = np.lexsort((np.arange(k), value, cut, -balance, ~tight, owner))
            starts = order[np.searchsorted(owner[order], np.arange(len(part)))]
            if not np.all(tight[starts]):
                return None
            base_ints, moving_ints = (
                mask_ints(splits.base[starts]),
                mask_ints(splits.moving[starts]),
            )
            for r, c in enumerate(starts.tolist()):
                mask, e, _ = part[r]
                d = int(pick[c])
                t = d if tracks else 0
                charge = change if tracks and e != none and d != e else 0.0
                b, m = base_ints[r], moving_ints[r]
                chosen[mask] = (b, m, d, float(weights[c]), charge, int(dirs[c]))
                if sizes_b[c] >= 2:
                    following.append((b, t, float(est_base[c, t])))
                if sizes_m[c] >= 2:
                    following.append((m, t, float(est_moving[c, t])))
            if progress is not None:
                progress(expanded, found, arcs)
        wave = following
    total = _proved_total([(w, charge) for _, _, _, w, charge, _ in chosen.values()], root)
    if total is None:
        return None
    return AOStarResult(
        Plan(total, _plan_from(product, chosen), assembly.parts),
        expanded,
        found,
        arcs,
        levels,
    )


def _plan_from(mask: int, chosen: dict[int, tuple[int, int, int, float, float, int]]) -> PlanNode:
    """The plan below `mask` by the splits of `chosen` (a tip where it has none), built
    from the leaves up without recursion (a plan may be as deep as the product has parts)."""
    built: dict[int, PlanNode] = {}
    stack = [(mask, False)]
    while stack:
        node, ready = stack.pop()
        split = chosen.get(node)
        if split is None:
            built[node] = PlanNode(node)
            continue
        base, moving, d, w, charge, allowed = split
        if not ready:
            stack += [(node, True), (base, False), (moving, False)]
            continue
        built[node] = PlanNode(node, built[base], built[moving], d, w, charge, None, allowed)
    return built[mask]


__all__ = [
    "CLOCK",
    "DP_LIMIT",
    "DP_PARTS",
    "EXACT_LOOKAHEAD",
    "GROWTH",
    "LOOKAHEAD",
    "SLACK",
    "AOStarResult",
    "ao_star",
    "estimates",
]
