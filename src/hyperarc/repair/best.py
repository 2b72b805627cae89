"""The best complete repair sequence under a `CostModel` (`hyperarc.repair.costs`).

The best sequence is found without enumerating sequences. Bottom-up over the graph, each node
keeps the cheapest subtree per *state* (kept tips, direction of its first step, direction of
its last step); with no direction-change weight the directions drop out of the state. The
kept tips determine the reassembly terminals, and the best reassembly for each distinct
terminal set is one more pass of the same programme; the two are joined at the product, where
the junction between the last disassembly step and the first reassembly step is charged. The
work is O(sum over hyperarcs of directions * |states(base)| * |states(moving)|), with at most
(directions^2 + 1) direction states per kept set.

`best_sequence` is the exact programme; `best_sequence_among` and `best_sequence_best_first`
(disassembly trees cheapest first) serve products whose programme outgrows its guard, and
`sequence_cost` prices one given sequence.
"""

from __future__ import annotations

import heapq
import itertools
import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from hyperarc.andor.graph import AndOrGraph
from hyperarc.plans.costs import PlanCost
from hyperarc.plans.trees import SolutionTree
from hyperarc.progress import StepProgress, report
from hyperarc.repair.costs import FEWEST_OPERATIONS, CostModel
from hyperarc.repair.replace import (
    DEFAULT_MAX_STATES,
    DISASSEMBLY,
    REASSEMBLY,
    Mode,
    RepairProblem,
    RepairSequence,
    _arcs_of,
    _masks,
    check_states,
    reachable_nodes,
    solve_assembly,
)

# A state: (kept tips, direction index of the first step, of the last step); None = no step.
State = tuple[frozenset[int], int | None, int | None]
Entry = tuple[float, tuple[int, int, State, State] | None]


def _join(pieces: list[tuple[int | None, int | None]]) -> tuple[int | None, int | None, int]:
    """First and last direction of concatenated step runs, and the changes at their seams."""
    first = last = None
    changes = 0
    for head, tail in pieces:
        if head is None:
            continue
        if last is not None and head != last:
            changes += 1
        if first is None:
            first = head
        last = tail
    return first, last, changes


def _seam(last: int | None, first: int | None) -> int:
    return int(last is not None and first is not None and last != first)


class _Costs:
    """Per-arc operation costs and direction options, computed once per search."""

    def __init__(self, graph: AndOrGraph, model: CostModel, max_states: int | None = None) -> None:
        self.graph = graph
        self.model = model
        self.max_states = max_states
        self.states = 0
        self._cost: dict[tuple[int, str], float] = {}
        self._dirs: dict[int, tuple[int, ...]] = {}
        # The shared model's weights hold for both phases and come for all arcs at once.
        self._weights: np.ndarray | None = None
        if isinstance(model.operation, PlanCost):
            self._weights = np.asarray(model.operation.arc_weights(graph), dtype=np.float64)

    def cost(self, arc: int, phase: str) -> float:
        if self._weights is not None:
            return float(self._weights[arc])
        key = (arc, phase)
        if key not in self._cost:
            self._cost[key] = float(self.model.operation(self.graph.hyperarc(arc), phase))  # type: ignore[operator]
        return self._cost[key]

    def directions(self, arc: int) -> tuple[int, ...]:
        """Direction indices the operation may use (only the first if they do not matter)."""
        if arc not in self._dirs:
            word = int(self.graph.arc_directions[arc])
            options = tuple(k for k in range(word.bit_length()) if word >> k & 1)
            self._dirs[arc] = options if self.model.tracks_directions else options[:1]
        return self._dirs[arc]

    def combine(
        self,
        arc: int,
        phase: str,
        left: dict[State, Entry],
        right: dict[State, Entry],
        into: dict[State, Entry],
    ) -> None:
        """Add to `into` the cheapest states of subtrees through `arc` over its two sides."""
        w = self.model.direction_change
        track = self.model.tracks_directions
        op = self.cost(arc, phase)
        for d in self.directions(arc):
            step = (d, d) if track else (None, None)
            for kl, (cl, _) in left.items():
                for kr, (cr, _) in right.items():
                    if phase == DISASSEMBLY:
                        pieces = [step, kl[1:], kr[1:]]
                    else:
                        pieces = [kl[1:], kr[1:], step]
                    first, last, changes = _join(pieces)  # type: ignore[arg-type]
                    state = (kl[0] | kr[0], first, last)
                    total = op + cl + cr + w * changes
                    if state not in into or total < into[state][0]:
                        into[state] = (total, (arc, d, kl, kr))


def _graph_table(
    problem: RepairProblem, mode: Mode, phase: str, costs: _Costs
) -> dict[int, dict[State, Entry]]:
    graph = problem.graph
    masks = _masks(graph)
    table: dict[int, dict[State, Entry]] = {}
    for node in reversed(reachable_nodes(graph, mode)):
        mask = masks[node]
        if mode.is_terminal(mask):
            keep = phase == DISASSEMBLY and not problem.holds_target(mask)
            kept = frozenset((mask,)) if keep else frozenset()
            table[node] = {(kept, None, None): (0.0, None)}
            continue
        acc: dict[State, Entry] = {}
        for arc, b, m in _arcs_of(graph, node, mode):
            if table[b] and table[m]:
                costs.combine(arc, phase, table[b], table[m], acc)
        table[node] = acc
        costs.states += len(acc)
        check_states(costs.states, costs.max_states)
    return table


def _rebuild(
    graph: AndOrGraph,
    table: dict[int, dict[State, Entry]],
    node: int,
    state: State,
    phase: str,
    chosen: list[tuple[tuple[str, int], str]],
) -> SolutionTree:
    _, back = table[node][state]
    mask = graph.node_mask(node)
    if back is None:
        return SolutionTree(mask)
    arc, d, kl, kr = back
    chosen.append(((phase, arc), graph.assembly.directions.directions[d].name))
    left = _rebuild(graph, table, int(graph.arc_base[arc]), kl, phase, chosen)
    right = _rebuild(graph, table, int(graph.arc_moving[arc]), kr, phase, chosen)
    return SolutionTree(mask, arc, (left, right))


def best_sequence(
    problem: RepairProblem,
    model: CostModel = FEWEST_OPERATIONS,
    max_states: int | None = DEFAULT_MAX_STATES,
) -> tuple[RepairSequence, float] | None:
    """The cheapest complete repair sequence under `model` and its cost (None if none exists).

    Exact: a dynamic programme over the AND/OR graph (see the module docstring), not an
    enumeration of sequences. Ties go to the first state found in graph order. Raises
    `LimitExceeded` when the tables hold more than `max_states` states in all.

    Parameters
    ----------
    problem : RepairProblem
        The graph and the parts to replace (`repair_problem`).
    model : CostModel, optional
        Cost of operations and direction changes (default: count operations).
    max_states : int or None, optional
        Bound of the dynamic programme's tables (`LimitExceeded` beyond).

    Returns
    -------
    tuple of (RepairSequence, float) or None
        The cheapest sequence and its cost.

    Raises
    ------
    LimitExceeded
        The tables passed `max_states`.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> sequence, cost = best_sequence(problem)
    >>> cost, hyperarc.format_tree(graph, sequence.disassembly)
    (6.0, '(FPMAB FPMB|A (FPMB FPM|B (FPM FP|M (FP) (M)) (B)) (A))')
    """
    graph = problem.graph
    costs = _Costs(graph, model, max_states)
    dis_table = _graph_table(problem, problem.disassembly_mode, DISASSEMBLY, costs)
    re_tables: dict[frozenset[int], dict[int, dict[State, Entry]]] = {}
    best: tuple[float, State, frozenset[int], State] | None = None
    for d_state, (d_cost, _) in dis_table[0].items():
        kept = d_state[0]
        if kept not in re_tables:
            mode = problem.reassembly_mode(kept)
            re_tables[kept] = _graph_table(problem, mode, REASSEMBLY, costs)
        for r_state, (r_cost, _) in re_tables[kept][0].items():
            total = d_cost + r_cost + model.direction_change * _seam(d_state[2], r_state[1])
            if best is None or total < best[0]:
                best = (total, d_state, kept, r_state)
    if best is None:
        return None
    total, d_state, kept, r_state = best
    chosen: list[tuple[tuple[str, int], str]] = []
    disassembly = _rebuild(graph, dis_table, 0, d_state, DISASSEMBLY, chosen)
    reassembly = _rebuild(graph, re_tables[kept], 0, r_state, REASSEMBLY, chosen)
    sequence = RepairSequence(
        disassembly, reassembly, kept, problem.reassembly_terminals(kept), tuple(chosen)
    )
    return sequence, total


# ------------------------------------------------------------------ one given sequence
@dataclass(frozen=True)
class _Fixed:
    table: dict[State, Entry]
    children: tuple[_Fixed, ...]
    arc: int | None


def _fixed_table(tree: SolutionTree, phase: str, costs: _Costs) -> _Fixed:
    if tree.arc is None:
        return _Fixed({(frozenset(), None, None): (0.0, None)}, (), None)
    left = _fixed_table(tree.children[0], phase, costs)
    right = _fixed_table(tree.children[1], phase, costs)
    acc: dict[State, Entry] = {}
    costs.combine(tree.arc, phase, left.table, right.table, acc)
    return _Fixed(acc, (left, right), tree.arc)


def _fixed_choices(
    graph: AndOrGraph,
    fixed: _Fixed,
    state: State,
    phase: str,
    out: list[tuple[tuple[str, int], str]],
) -> None:
    _, back = fixed.table[state]
    if back is None:
        return
    arc, d, kl, kr = back
    out.append(((phase, arc), graph.assembly.directions.directions[d].name))
    _fixed_choices(graph, fixed.children[0], kl, phase, out)
    _fixed_choices(graph, fixed.children[1], kr, phase, out)


def sequence_cost(
    problem: RepairProblem, sequence: RepairSequence, model: CostModel = FEWEST_OPERATIONS
) -> tuple[float, RepairSequence]:
    """Cost of one complete sequence under `model`, with the cheapest direction choices.

    Returns the cost and the sequence with its `directions` filled in.

    Parameters
    ----------
    problem : RepairProblem
        The graph and the parts to replace (`repair_problem`).
    sequence : RepairSequence
        A complete repair.
    model : CostModel, optional
        Cost of operations and direction changes (default: count operations).

    Returns
    -------
    tuple of (float, RepairSequence)
        Its cost and the sequence with its directions chosen.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> from hyperarc.repair import replace_part
    >>> sequence_cost(problem, next(replace_part(problem)))[0]
    6.0
    """
    costs = _Costs(problem.graph, model)
    dis = _fixed_table(sequence.disassembly, DISASSEMBLY, costs)
    re = _fixed_table(sequence.reassembly, REASSEMBLY, costs)
    best: tuple[float, State, State] | None = None
    for ds, (dc, _) in dis.table.items():
        for rs, (rc, _) in re.table.items():
            total = dc + rc + model.direction_change * _seam(ds[2], rs[1])
            if best is None or total < best[0]:
                best = (total, ds, rs)
    assert best is not None  # a tree always has at least one state
    total, ds, rs = best
    chosen: list[tuple[tuple[str, int], str]] = []
    _fixed_choices(problem.graph, dis, ds, DISASSEMBLY, chosen)
    _fixed_choices(problem.graph, re, rs, REASSEMBLY, chosen)
    return total, RepairSequence(
        sequence.disassembly,
        sequence.reassembly,
        sequence.kept,
        sequence.reassembly_terminals,
        tuple(chosen),
    )


_Best = tuple[float, SolutionTree, frozenset[int], _Fixed, State, State]


def _improve_with_tree(
    problem: RepairProblem,
    tree: SolutionTree,
    model: CostModel,
    costs: _Costs,
    re_tables: dict[frozenset[int], dict[int, dict[State, Entry]]],
    best: _Best | None,
) -> _Best | None:
    """`best`, or the cheaper sequence of `tree` followed by its best reassembly.

    The reassembly tables depend only on the kept tips, so they are memoised in `re_tables`.
    """
    kept = problem.kept_tips(tree)
    if kept not in re_tables:
        re_tables[kept] = _graph_table(problem, problem.reassembly_mode(kept), REASSEMBLY, costs)
    root = re_tables[kept][0]
    if not root:
        return best
    fixed = _fixed_table(tree, DISASSEMBLY, costs)
    for d_state, (d_cost, _) in fixed.table.items():
        for r_state, (r_cost, _) in root.items():
            total = d_cost + r_cost + model.direction_change * _seam(d_state[2], r_state[1])
            if best is None or total < best[0]:
                best = (total, tree, kept, fixed, d_state, r_state)
    return best


def _sequence_of(
    problem: RepairProblem,
    re_tables: dict[frozenset[int], dict[int, dict[State, Entry]]],
    best: _Best,
) -> RepairSequence:
    """The repair sequence `best` stands for: its disassembly tree with the directions chosen
    in its fixed table, then the reassembly rebuilt from the kept tips' table."""
    _, tree, kept, fixed, d_state, r_state = best
    graph = problem.graph
    chosen: list[tuple[tuple[str, int], str]] = []
    _fixed_choices(graph, fixed, d_state, DISASSEMBLY, chosen)
    reassembly = _rebuild(graph, re_tables[kept], 0, r_state, REASSEMBLY, chosen)
    terminals = problem.reassembly_terminals(kept)
    return RepairSequence(tree, reassembly, kept, terminals, tuple(chosen))


def best_sequence_among(
    problem: RepairProblem,
    model: CostModel = FEWEST_OPERATIONS,
    disassemblies: int = 1000,
    disassembly: SolutionTree | None = None,
) -> tuple[RepairSequence, float, bool] | None:
    """The cheapest sequence over the first `disassemblies` disassembly trees (seed order).

    For each tree the best reassembly after it comes from the dynamic programme (memoised per
    kept-tip set), so only the disassembly side is sampled. Returns the sequence, its cost and
    whether the trees were exhausted (then the answer is the true optimum). Meant for products
    whose exact search in `best_sequence` outgrows its memory guard, and for the best
    reassembly after one given `disassembly` tree.

    Parameters
    ----------
    problem : RepairProblem
        The graph and the parts to replace (`repair_problem`).
    model : CostModel, optional
        Cost of operations and direction changes (default: count operations).
    disassemblies : int, optional
        How many disassembly trees to try.
    disassembly : SolutionTree, optional
        Try only this disassembly tree.

    Returns
    -------
    tuple of (RepairSequence or None, float, bool)
        The best sequence found, its cost and whether every tree was tried.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> best_sequence_among(problem)[1:]
    (6.0, True)
    """
    graph = problem.graph
    costs = _Costs(graph, model)
    re_tables: dict[frozenset[int], dict[int, dict[State, Entry]]] = {}
    best: _Best | None = None
    seen = 0
    trees = (
        [disassembly]
        if disassembly is not None
        else solve_assembly(problem, 0, problem.disassembly_mode, disassemblies + 1)
    )
    for tree in trees:
        seen += 1
        if seen > disassemblies:
            break
        best = _improve_with_tree(problem, tree, model, costs, re_tables, best)
    if best is None:
        return None
    return _sequence_of(problem, re_tables, best), best[0], seen <= disassemblies


# ------------------------------------------------------ best-first (big products)


def disassemblies_by_cost(
    problem: RepairProblem, model: CostModel = FEWEST_OPERATIONS
) -> Iterator[tuple[SolutionTree, float]]:
    """Disassembly trees in order of increasing per-operation cost, lazily (best-first).

    A* over partial trees that always expand their first open node, with the exact cost to
    finish each node (a dynamic programme) as heuristic: each tree is reached once, and the
    trees come off the queue in cost order. Direction changes are not counted here.

    Parameters
    ----------
    problem : RepairProblem
        The graph and the parts to replace (`repair_problem`).
    model : CostModel, optional
        Cost of operations and direction changes (default: count operations).

    Returns
    -------
    Iterator[tuple of (SolutionTree, float)]
        Disassembly trees with their costs, cheapest first.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> [cost for _, cost in disassemblies_by_cost(problem)]
    [3.0, 3.0, 4.0, 4.0]
    """
    graph, mode = problem.graph, problem.disassembly_mode
    masks = _masks(graph)
    costs = _Costs(graph, model)
    nodes = reachable_nodes(graph, mode)
    finish: dict[int, float] = {}
    for node in reversed(nodes):
        if mode.is_terminal(masks[node]):
            finish[node] = 0.0
            continue
        finish[node] = min(
            (
                costs.cost(a, DISASSEMBLY) + finish[b] + finish[m]
                for a, b, m in _arcs_of(graph, node, mode)
            ),
            default=math.inf,
        )
    if math.isinf(finish[0]):
        return
    # Among equal bounds, the partial tree with more choices made comes first (depth first),
    # so that zero-cost operations do not turn the search breadth first.
    tie = itertools.count()
    Item = tuple[float, int, int, float, tuple[int, ...], tuple[tuple[int, int], ...]]
    start = () if mode.is_terminal(masks[0]) else (0,)
    queue: list[Item] = [(finish[0], 0, next(tie), 0.0, start, ())]
    while queue:
        _, _, _, spent, open_nodes, chosen = heapq.heappop(queue)
        if not open_nodes:
            yield _tree_from(graph, dict(chosen), 0), spent
            continue
        node, rest = open_nodes[0], open_nodes[1:]
        rest_bound = sum(finish[n] for n in rest)
        for arc, b, m in _arcs_of(graph, node, mode):
            if math.isinf(finish[b]) or math.isinf(finish[m]):
                continue
            paid = spent + costs.cost(arc, DISASSEMBLY)
            grow = tuple(c for c in (b, m) if not mode.is_terminal(masks[c]))
            bound = paid + finish[b] + finish[m] + rest_bound
            choices = (*chosen, (node, arc))
            heapq.heappush(queue, (bound, -len(choices), next(tie), paid, grow + rest, choices))


def _tree_from(graph: AndOrGraph, chosen: dict[int, int], node: int) -> SolutionTree:
    mask = graph.node_mask(node)
    if node not in chosen:
        return SolutionTree(mask)
    arc = chosen[node]
    left = _tree_from(graph, chosen, int(graph.arc_base[arc]))
    right = _tree_from(graph, chosen, int(graph.arc_moving[arc]))
    return SolutionTree(mask, arc, (left, right))


def best_sequence_best_first(
    problem: RepairProblem,
    model: CostModel = FEWEST_OPERATIONS,
    disassemblies: int = 2000,
    *,
    progress: StepProgress | None = None,
) -> tuple[RepairSequence, float, bool] | None:
    """The cheapest sequence, trying disassembly trees cheapest first, each with its best
    reassembly (dynamic programme, memoised per kept-tip set). `progress` hears
    ``(trees tried, disassemblies)`` after each disassembly tree.

    With a monotone per-operation cost (`CostModel.monotone`: operations and attachments,
    because the reassembly's tips refine the disassembly's — kept tips stay whole or break
    into new single parts, discarded tips into new single parts — so it has at least as many
    operations and cuts every fastener at least as often), a reassembly's operations cost at
    least its disassembly's, and direction changes only add, so the search stops, proven
    optimal, at the first disassembly whose operations cost at least half the best total
    found; otherwise, or after
    `disassemblies` trees, the answer is the best seen (flag False). Returns the sequence, its
    cost and whether it is proven optimal.

    Parameters
    ----------
    problem : RepairProblem
        The graph and the parts to replace (`repair_problem`).
    model : CostModel, optional
        Cost of operations and direction changes (default: count operations).
    disassemblies : int, optional
        How many disassembly trees to try at most.
    progress : callable, optional
        ``progress(trees tried, disassemblies)``.

    Returns
    -------
    tuple of (RepairSequence or None, float, bool)
        The best sequence found, its cost and whether it is exact.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> best_sequence_best_first(problem)[1:]
    (6.0, True)
    """
    graph = problem.graph
    costs = _Costs(graph, model)
    # Direction changes only add (weight >= 0), so the bound holds with them too.
    monotone = model.monotone
    re_tables: dict[frozenset[int], dict[int, dict[State, Entry]]] = {}
    best: _Best | None = None
    proven = False
    for seen, (tree, d_cost) in enumerate(disassemblies_by_cost(problem, model), start=1):
        if monotone and best is not None and 2 * d_cost >= best[0]:
            proven = True
            break
        if seen > disassemblies:
            break
        best = _improve_with_tree(problem, tree, model, costs, re_tables, best)
        report(progress, seen, disassemblies)
    else:
        proven = True  # every disassembly tree was tried, each with its exact best reassembly
    if best is None:
        return None
    return _sequence_of(problem, re_tables, best), best[0], proven


__all__ = [
    "Entry",
    "State",
    "best_sequence",
    "best_sequence_among",
    "best_sequence_best_first",
    "disassemblies_by_cost",
    "sequence_cost",
]
