"""AO* over the implicit AND/OR graph: the cheapest plan without generating the whole graph.

Seed section II: "for some given evaluation function on the graph, generic search algorithms
such as AO* may be used". AO* (Nilsson's formulation, seed reference [12]) keeps an explicit
part of the graph. Every node there has an estimate f of the cost of its cheapest complete
disassembly, starting at the cost's admissible lower bound (`PlanCost.lower_bound`), and a
marked best choice. Each round it follows the marked choices from the product, expands the
unexpanded nodes it reaches (their feasible splits are generated only then, by the same
closed-set enumeration and checkers as `generate`, through `hyperarc.andor.Expander`),
and revises f bottom-up along marked choices. It stops when the marked plan reaches only
tips: with an admissible bound the plan is optimal.

The revision is the dynamic programme of `hyperarc.plans.best` restricted to the expanded
nodes, over the same items ``(node, direction of the operation before)`` when the cost has a
direction-change weight. Estimates only grow (each revision keeps the larger of the old
estimate and the new one, both lower bounds), so a parent's unmarked choices never become
better than its marked one and only parents whose marked choice uses a revised node need
revising. All unexpanded nodes of the marked plan are expanded together in one batch per
round, so the number of numpy rounds is about the depth of the plan; among choices of equal
estimate the most balanced split (largest smaller side, then the first) is marked, which keeps
that depth near log2(parts) when many plans tie (every plan ties under `operations`).

`expanded` counts the nodes whose splits were generated; with the exact bound of
`operations` (|node| - 1) only the nodes of one plan are expanded.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np

from hyperarc.andor import Expander
from hyperarc.feasibility.checkers import SplitBatch
from hyperarc.model.assembly import Assembly
from hyperarc.model.masks import as_masks, mask_ints, same_masks
from hyperarc.plans.best import DEAD, TIP, Goal, Plan, PlanNode
from hyperarc.plans.costs import PlanCost


@dataclass(frozen=True)
class AOStarResult:
    """The cheapest plan (None if the product has none) and the search's effort."""

    plan: Plan | None
    expanded: int
    generated: int
    hyperarcs: int
    rounds: int


class _Grow:
    """A 2-D float table with rows appended in blocks (one row per node)."""

    def __init__(self, columns: int, fill: float) -> None:
        self.data = np.full((1024, columns), fill)
        self.fill = fill
        self.size = 0

    def add(self, rows: np.ndarray) -> None:
        need = self.size + len(rows)
        if need > len(self.data):
            grown = np.full((max(need, 2 * len(self.data)), self.data.shape[1]), self.fill)
            grown[: self.size] = self.data[: self.size]
            self.data = grown
        self.data[self.size : need] = rows
        self.size = need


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
        self.index: dict[int, int] = {}
        self.masks: list[int] = []
        self.sizes: list[int] = []
        self.status: list[int] = []
        self.f = _Grow(self.states, 0.0)
        self.solved = _Grow(self.states, 0.0)  # 1.0 = solved
        self.bound: list[float] = []
        # Per expanded node: child ids, direction words, weights; choice per state.
        self.split_base: dict[int, np.ndarray] = {}
        self.split_moving: dict[int, np.ndarray] = {}
        self.split_dirs: dict[int, np.ndarray] = {}
        self.split_weight: dict[int, np.ndarray] = {}
        self.split_balance: dict[int, np.ndarray] = {}  # size of the smaller side
        self.choice: dict[int, np.ndarray] = {}  # (states, 2): split index, direction
        self.parents: dict[int, set[int]] = {}
        self.chosen: dict[int, set[int]] = {}  # children used by the marked choices
        self.hyperarcs = 0
        # Direction bookkeeping for the vectorised revision: charges[e, d] is paid when
        # direction d follows an operation along e (none for the last row).
        nd = self.n_dirs
        self.dir_shifts = np.arange(nd, dtype=np.uint64)
        self.dir_range = np.arange(nd)
        self.charges = np.where(np.eye(nd, dtype=bool), 0.0, self.change)
        self.charges = np.vstack([self.charges, np.zeros(nd)])

    # ----------------------------------------------------------------- nodes
    def add_nodes(self, masks: list[int]) -> list[int]:
        """Ids of `masks`, creating records (estimate = bound) for new ones."""
        fresh = [m for m in dict.fromkeys(masks) if m not in self.index]
        if fresh:
            arr = as_masks(fresh, self.assembly.n_parts)
            status = self.goal.status(arr)
            bound = self.bounds(arr)
            f = np.repeat(bound[:, None], self.states, axis=1)
            f[status == TIP] = 0.0
            f[status == DEAD] = math.inf
            solved = np.zeros((len(fresh), self.states))
            solved[status != 0] = 1.0  # tips are solved; dead nodes are settled (at inf)
            for m, s, b in zip(fresh, status.tolist(), bound.tolist(), strict=True):
                self.index[m] = len(self.masks)
                self.masks.append(m)
                self.sizes.append(m.bit_count())
                self.status.append(s)
                self.bound.append(b)
            self.f.add(f)
            self.solved.add(solved)
        return [self.index[m] for m in masks]

    def bounds(self, arr: np.ndarray) -> np.ndarray:
        """Admissible estimates of the nodes `arr` for this goal.

        With pieces on hand, a node holding pieces P_i needs only the operations that join
        them: bound(node) - sum bound(P_i), valid for costs whose bound is a sum of totals
        every complete disassembly pays (`additive_bound`); other costs get 0.
        """
        bound = np.asarray(self.cost.lower_bound(self.assembly, arr), dtype=np.float64)
        pieces = sorted(self.goal.on_hand)
        if not pieces:
            return bound
        if not getattr(self.cost, "additive_bound", False):
            return np.zeros(len(arr))
        piece_masks = as_masks(pieces, self.assembly.n_parts)
        piece_bounds = np.asarray(self.cost.lower_bound(self.assembly, piece_masks))
        for k, value in enumerate(piece_bounds.tolist()):
            piece = piece_masks[k]
            bound = bound - np.where(same_masks(arr & piece, piece), value, 0.0)
        return np.maximum(bound, 0.0)

    def expand(self, ids: list[int]) -> None:
        masks = [self.masks[i] for i in ids]
        splits = self.expander(as_masks(masks, self.assembly.n_parts))
        self.hyperarcs += len(splits)
        weights = np.asarray(
            self.cost.split_weights(
                self.assembly,
                SplitBatch(splits.parent, splits.base, splits.moving, splits.directions),
            ),
            dtype=np.float64,
        )
        if len(weights) and (not np.all(np.isfinite(weights)) or weights.min() < 0):
            raise ValueError(
                f"cost '{self.cost.name}' gave a weight that is negative or not finite"
            )
        base_ids = np.asarray(self.add_nodes(mask_ints(splits.base)), dtype=np.int64)
        moving_ids = np.asarray(self.add_nodes(mask_ints(splits.moving)), dtype=np.int64)
        owner = np.asarray(splits.owner, dtype=np.int64)
        sizes = np.asarray(self.sizes, dtype=np.int64)
        base_sizes, moving_sizes = sizes[base_ids], sizes[moving_ids]
        dirs = np.asarray(splits.directions, dtype=np.uint64)
        starts = np.searchsorted(owner, np.arange(len(ids) + 1))
        for k, node in enumerate(ids):
            lo, hi = int(starts[k]), int(starts[k + 1])
            self.split_base[node] = base_ids[lo:hi]
            self.split_moving[node] = moving_ids[lo:hi]
            self.split_dirs[node] = dirs[lo:hi]
            self.split_weight[node] = weights[lo:hi]
            self.split_balance[node] = np.minimum(base_sizes[lo:hi], moving_sizes[lo:hi])
            for child in {*base_ids[lo:hi].tolist(), *moving_ids[lo:hi].tolist()}:
                self.parents.setdefault(child, set()).add(node)

    # ----------------------------------------------------------------- revision
    def revise(self, node: int) -> bool:
        """Recompute the node's estimates and choices; True if anything changed."""
        base, moving = self.split_base[node], self.split_moving[node]
        w, dirs = self.split_weight[node], self.split_dirs[node]
        balance = self.split_balance[node]
        f, solved = self.f.data, self.solved.data
        s = self.states
        new_f = np.full(s, math.inf)
        new_choice = np.full((s, 2), -1, dtype=np.int64)
        new_solved = np.zeros(s)
        if len(w):
            if not self.tracks:
                vals = w + f[base, 0] + f[moving, 0]
                tied = np.flatnonzero(vals == vals.min())
                pick = int(tied[np.argmax(balance[tied])])
                new_f[0] = vals[pick]
                low = dirs[pick] & (~dirs[pick] + np.uint64(1))
                new_choice[0] = (pick, int(low).bit_length() - 1)
                new_solved[0] = solved[base[pick], 0] * solved[moving[pick], 0]
            else:
                nd = self.n_dirs
                allowed = ((dirs[:, None] >> self.dir_shifts) & np.uint64(1)).astype(bool)
                vals = np.where(allowed, w[:, None] + f[base, :nd] + f[moving, :nd], math.inf)
                lowest = vals.min(axis=0)
                per_pick = np.where(vals == lowest[None, :], balance[:, None], -1).argmax(axis=0)
                per_dir = vals[per_pick, self.dir_range]
                charged = per_dir[None, :] + self.charges  # (states, nd)
                best = charged.min(axis=1)
                spread = int(balance.max()) - balance[per_pick]
                key = np.where(charged == best[:, None], spread * nd + self.dir_range, -1)
                key = np.where(key < 0, np.iinfo(np.int64).max, key)
                d_pick = key.argmin(axis=1)
                p_pick = per_pick[d_pick]
                ok = np.isfinite(best)
                new_f = np.where(ok, best, math.inf)
                new_choice[ok, 0] = p_pick[ok]
                new_choice[ok, 1] = d_pick[ok]
                new_solved = np.where(
                    ok, solved[base[p_pick], d_pick] * solved[moving[p_pick], d_pick], 0.0
                )
        # Dead end: no split at all; infinite everywhere and settled.
        if not len(w):
            new_solved[:] = 1.0
        new_f = np.maximum(new_f, f[node])
        unsolvable = ~np.isfinite(new_f)
        new_solved[unsolvable] = 1.0
        old_choice = self.choice.get(node)
        changed = (
            not np.array_equal(new_f, f[node])
            or not np.array_equal(new_solved, solved[node])
            or old_choice is None
            or not np.array_equal(old_choice, new_choice)
        )
        f[node] = new_f
        solved[node] = new_solved
        self.choice[node] = new_choice
        picks = new_choice[:, 0]
        picks = picks[picks >= 0]
        self.chosen[node] = {*base[picks].tolist(), *moving[picks].tolist()}
        return changed

    def uses(self, parent: int, child: int) -> bool:
        return child in self.chosen.get(parent, ())

    def propagate(self, start: list[int]) -> None:
        heap = [(self.sizes[n], n) for n in dict.fromkeys(start)]
        heapq.heapify(heap)
        queued = set(start)
        while heap:
            _, node = heapq.heappop(heap)
            queued.discard(node)
            if not self.revise(node):
                continue
            for parent in self.parents.get(node, ()):
                if parent not in queued and self.uses(parent, node):
                    queued.add(parent)
                    heapq.heappush(heap, (self.sizes[parent], parent))

    # ----------------------------------------------------------------- the marked plan
    def tips_to_expand(self) -> list[int]:
        """Unexpanded open nodes reached by the marked choices from the product."""
        out: list[int] = []
        seen: set[tuple[int, int]] = set()
        stack = [(0, self.none)]
        while stack:
            node, e = stack.pop()
            if (node, e) in seen:
                continue
            seen.add((node, e))
            if self.status[node] != 0:
                continue
            if node not in self.choice:
                out.append(node)
                continue
            pick, d = (int(x) for x in self.choice[node][e])
            if pick < 0 or self.solved.data[node, e]:
                continue
            t = d if self.tracks else 0
            stack.append((int(self.split_moving[node][pick]), t))
            stack.append((int(self.split_base[node][pick]), t))
        return list(dict.fromkeys(out))

    def plan_node(self, node: int, e: int) -> PlanNode:
        mask = self.masks[node]
        if self.status[node] == TIP:
            return PlanNode(mask)
        pick, d = (int(x) for x in self.choice[node][e])
        t = d if self.tracks else 0
        charge = self.change if self.tracks and e != self.none and d != e else 0.0
        return PlanNode(
            mask,
            self.plan_node(int(self.split_base[node][pick]), t),
            self.plan_node(int(self.split_moving[node][pick]), t),
            d,
            float(self.split_weight[node][pick]),
            charge,
            None,
        )


def ao_star(
    assembly: Assembly,
    cost: PlanCost,
    goal: Goal | None = None,
    *,
    expander: Expander | None = None,
    max_expanded: int | None = None,
) -> AOStarResult:
    """The cheapest plan of `assembly` under `cost` by AO* (module docstring).

    `expander` generates the splits of node batches (default: the assembly's own checkers);
    `max_expanded` stops with `LimitExceeded` past that many expanded nodes.
    """
    from hyperarc.errors import LimitExceeded

    search = _Search(assembly, cost, goal or Goal(), expander or Expander(assembly))
    search.add_nodes([assembly.product])
    rounds = 0
    expanded = 0
    while True:
        if search.solved.data[0, search.none] or not math.isfinite(search.f.data[0, search.none]):
            break
        tips = search.tips_to_expand()
        if not tips:
            break
        rounds += 1
        search.expand(tips)
        expanded += len(tips)
        if max_expanded is not None and expanded > max_expanded:
            raise LimitExceeded(
                f"AO* stopped: more than {max_expanded} nodes expanded; raise {{max_expanded}}",
                parameters=("max_expanded",),
            )
        search.propagate(tips)
    total = float(search.f.data[0, search.none])
    plan = None
    if math.isfinite(total):
        plan = Plan(total, search.plan_node(0, search.none))
    return AOStarResult(plan, expanded, len(search.masks), search.hyperarcs, rounds)
