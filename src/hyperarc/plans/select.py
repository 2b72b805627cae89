"""Choosing plans: one call for the best, the k best and the replanned plans (seed section II).

`select_plans` picks the search (`dp` over the complete graph, `aostar` over the implicit
one), checks a weights file's tasks against the product, and returns a `Selection` with the
plans and the search's effort. `replan` is the same from subassemblies on hand (error
recovery): every piece must be a feasible subassembly, i.e. a node of the AND/OR graph.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from hyperarc.andor import AndOrGraph, Expander, generate
from hyperarc.errors import InputError, excerpt
from hyperarc.model.assembly import Assembly
from hyperarc.model.masks import mask_ints
from hyperarc.plans.aostar import ao_star
from hyperarc.plans.best import Goal, Plan, best_plans
from hyperarc.plans.costs import PlanCost, TaskWeights, parse_side

SEARCHES = ("dp", "aostar")


@dataclass(frozen=True)
class Selection:
    """Plans cheapest first, and what the search did.

    `expanded`: nodes whose splits were generated (AO*: on demand; DP: every node of the
    complete graph, `graph_nodes`). `on_hand`/`loose`: the pieces a replan started from.
    """

    assembly: Assembly
    cost: PlanCost
    search: str
    plans: tuple[Plan, ...]
    expanded: int
    graph_nodes: int | None
    hyperarcs: int
    on_hand: tuple[int, ...] = ()
    loose: tuple[int, ...] = ()


def _check_tasks_implicit(assembly: Assembly, cost: TaskWeights, expander: Expander) -> None:
    """A weights file's tasks must be feasible splits of reachable nodes (no complete graph:
    each task's parent is expanded and the split looked up, and the parent checked to be a
    node by `node_problem`)."""
    for parent, side in cost.tasks:
        splits = expander([parent])
        sides = {*mask_ints(splits.moving), *mask_ints(splits.base)}
        if side not in sides or node_problem(assembly, parent, expander) is not None:
            raise InputError(
                cost.source or None,
                cost.names.get((parent, side)),
                "task is no hyperarc of the AND/OR graph (not a feasible split)",
            )


def node_problem(assembly: Assembly, piece: int, expander: Expander) -> str | None:
    """Why `piece` is no node of the AND/OR graph (None if it is one), without the graph:
    a depth-first search from the product through the children that contain the piece."""
    if piece == assembly.product:
        return None
    stack, seen = [assembly.product], {assembly.product}
    while stack:
        node = stack.pop()
        splits = expander([node])
        for base, moving in zip(mask_ints(splits.base), mask_ints(splits.moving), strict=True):
            for child in (base, moving):
                if child == piece:
                    return None
                if child & piece == piece and child not in seen:
                    seen.add(child)
                    stack.append(child)
    return "no sequence of feasible splits of the product yields it"


def select_plans(
    assembly: Assembly,
    cost: PlanCost,
    *,
    k: int = 1,
    search: str = "dp",
    graph: AndOrGraph | None = None,
    goal: Goal | None = None,
    max_nodes: int | None = None,
) -> Selection:
    """The `k` cheapest plans under `cost` (`search` dp: k-best over the complete graph,
    given as `graph` or generated; aostar: AO*, k = 1 only)."""
    if search not in SEARCHES:
        raise InputError(
            None, None, f"unknown search '{search}' (expected dp or aostar)", parameter="search"
        )
    if k < 1:
        raise InputError(None, None, f"expected a number of plans >= 1, got {k}", parameter="k")
    if search == "aostar":
        if k != 1:
            raise InputError(
                None,
                None,
                "AO* finds the one cheapest plan; use search dp for k > 1",
                parameter="k",
            )
        expander = Expander(assembly)
        if isinstance(cost, TaskWeights):
            _check_tasks_implicit(assembly, cost, expander)
        result = ao_star(assembly, cost, goal, expander=expander)
        plans = () if result.plan is None else (result.plan,)
        return Selection(assembly, cost, search, plans, result.expanded, None, result.hyperarcs)
    if graph is None:
        graph = generate(assembly, max_nodes=max_nodes)
    if isinstance(cost, TaskWeights):
        cost.check_against(graph)
    found = best_plans(graph, cost, k, goal)
    return Selection(
        assembly, cost, search, tuple(found), graph.n_nodes, graph.n_nodes, graph.n_hyperarcs
    )


def parse_state(assembly: Assembly, state: str | Sequence[str]) -> tuple[int, ...]:
    """Pieces on hand from ``"FP,M,A,B"`` (or a list of names): node names or parts joined
    by '+', disjoint."""
    texts = state.split(",") if isinstance(state, str) else list(state)
    pieces: list[int] = []
    covered = 0
    for place, text in enumerate(texts):
        name = text.strip()
        try:
            mask = parse_side(assembly, name)
        except KeyError:
            raise InputError(
                None,
                f"item {place + 1}",
                f"{excerpt(name)} names no subassembly",
                parameter="state",
            ) from None
        if mask & covered:
            raise InputError(
                None,
                f"item {place + 1}",
                f"'{name}' shares parts with an earlier piece",
                parameter="state",
            )
        covered |= mask
        pieces.append(mask)
    if not pieces:
        raise InputError(None, None, "expected at least one subassembly", parameter="state")
    return tuple(pieces)


def replan(
    assembly: Assembly,
    cost: PlanCost,
    state: str | Sequence[str],
    *,
    k: int = 1,
    search: str = "dp",
    graph: AndOrGraph | None = None,
    max_nodes: int | None = None,
) -> Selection:
    """The cheapest plans finishing the product from the subassemblies on hand.

    Parts in no piece are loose single parts. Each piece of two or more parts must be a node
    of the AND/OR graph (a feasible subassembly); the error names the first that is not.
    """
    pieces = parse_state(assembly, state)
    expander = Expander(assembly) if search == "aostar" else None
    if search != "aostar" and graph is None and search in SEARCHES:
        graph = generate(assembly, max_nodes=max_nodes)
    for place, piece in enumerate(pieces):
        if piece.bit_count() < 2:
            continue
        if graph is not None:
            problem = None if graph.has_node(piece) else "it is no node of the AND/OR graph"
        else:
            assert expander is not None
            problem = node_problem(assembly, piece, expander)
        if problem is not None:
            raise InputError(
                None,
                f"item {place + 1}",
                f"'{assembly.node_name(piece)}' is not a feasible subassembly ({problem})",
                parameter="state",
            )
    covered = 0
    for piece in pieces:
        covered |= piece
    loose = tuple(1 << p for p in range(assembly.n_parts) if not covered >> p & 1)
    goal = Goal(frozenset(p for p in pieces if p.bit_count() >= 2))
    chosen = select_plans(assembly, cost, k=k, search=search, graph=graph, goal=goal)
    return Selection(
        chosen.assembly,
        chosen.cost,
        chosen.search,
        chosen.plans,
        chosen.expanded,
        chosen.graph_nodes,
        chosen.hyperarcs,
        pieces,
        loose,
    )
