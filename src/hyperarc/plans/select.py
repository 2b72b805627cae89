"""Choosing plans: one call for the best, the k best and the replanned plans (seed section II).

`select_plans` picks the search (`dp` over the complete graph, `aostar` over the implicit
one), checks a weights file's tasks against the product, and returns a `Selection` with the
plans and the search's effort. `replan` is the same from subassemblies on hand (error
recovery): every piece must be a feasible subassembly, i.e. a node of the AND/OR graph.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import PurePath
from typing import TYPE_CHECKING, Any

from hyperarc.andor import AndOrGraph, Expander, generate
from hyperarc.andor.generate import PastReach, ProgressCallback
from hyperarc.errors import (
    InputError,
    LimitExceeded,
    ParameterError,
    ParameterTypeError,
    check_callable,
    check_integer,
    check_number,
    check_type,
    excerpt,
)
from hyperarc.feasibility.checkers import SplitChecker
from hyperarc.feasibility.defaults import resolve_checkers
from hyperarc.limits import MAX_PLANS, check_count
from hyperarc.model.assembly import Assembly
from hyperarc.model.masks import as_masks, mask_ints
from hyperarc.plans.aostar import ao_star
from hyperarc.plans.best import Goal, Plan, best_plans
from hyperarc.plans.cost_names import cost_phrase
from hyperarc.plans.costs import PlanCost, check_against_splits, parse_side, resolve_cost
from hyperarc.plans.graphs import plan_checkers, plan_graph

if TYPE_CHECKING:
    from hyperarc.plans.labels import SubassemblyNames

__all__ = [
    "BEST_SCHEMA",
    "DP_REACH",
    "NO_ASSEMBLY_PLAN",
    "SEARCHES",
    "Selection",
    "node_problem",
    "parse_state",
    "plan_best",
    "plan_checkers",
    "plan_graph",
    "product_and_graph",
    "replan",
    "select_plans",
]

SEARCHES = ("dp", "aostar")

#: Why `best` finds nothing when the product itself cannot be taken apart into parts.
NO_ASSEMBLY_PLAN = "no assembly plan: every way of taking the product apart ends in a dead end"
#: How many stuck subassemblies a replanning failure names.
STUCK_NAMED = 3
#: Products of more than this many parts are first checked for two parts no operation
#: separates (`hyperarc.andor.explain.inseparable_pair`): then there is no plan, said at once,
#: where the search would have to exhaust a graph that can grow past any budget. Smaller ones
#: generate their complete graph (at most 2^16 - 1 nodes), whose dead ends explain more.
LOCK_PARTS = 16
#: dp's reach: unless `max_nodes` is given, dp's graph generation stops within its first
#: waves when the complete graph is estimated past this many nodes
#: (`hyperarc.andor.generate.estimate_nodes`), naming search aostar, instead of running for
#: many minutes into the memory budget (issue 21.1: a 58-part import ran 7 min of CPU). A
#: graph of 2^20 nodes holds some 10^7 hyperarcs, near that 1 GiB budget.
DP_REACH = 1 << 20


@dataclass(frozen=True)
class Selection:
    """Plans cheapest first, and what the search did: what `select_plans`, `replan` and
    `plan_best` return (`as_dict` is ``best --json``, `text` what ``best`` prints).

    Parameters
    ----------
    assembly : Assembly
        The product planned.
    cost : PlanCost
        The cost the plans minimise.
    search : {"dp", "aostar"}
        The search asked for.
    plans : tuple of Plan
        The plans, cheapest first (empty: none, see `reason`).
    expanded : int
        Nodes whose splits were generated (AO*: on demand; dp: every node of the complete
        graph, `graph_nodes`).
    graph_nodes : int or None
        The complete graph's nodes (None under AO*, which builds no complete graph).
    hyperarcs : int
        The hyperarcs generated.
    on_hand, loose : tuple of int, optional
        The pieces a replan started from (part masks), and the loose parts among them.
    reason : str or None, optional
        Why nothing was found (None when there are plans): one line a user can act on.
    stuck : tuple of str, optional
        Replanning without a plan: the subassemblies no split takes apart.
    no_plan_reasons : tuple of str, optional
        No plan: why each of the product's first dead ends is one.
    solved_by : {"dp", "aostar"}, optional
        What found the plan (AO* hands a small product with loose bounds to dp).
    searched : bool, optional
        False when no search ran: an inseparable pair of parts proved there is no plan.
    optimal : bool, optional
        Whether the cheapest plan is proved optimal (False only when AO*'s `time_limit`
        stopped the search: the plan is then the cheapest it knew).
    lower_bound : float or None, optional
        A proven lower bound on every plan's cost (AO* stopped by its time limit: the
        product's estimate then); None: the cheapest plan's cost.
    time_limit : float or None, optional
        The CPU seconds AO* was given (None: no limit).

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> chosen = select_plans(satellite, "operations", k=2)
    >>> chosen.found, len(chosen.plans), chosen.search, chosen.graph_nodes
    (True, 2, 'dp', 11)
    >>> select_plans(satellite, "operations", search="aostar").solved_by
    'dp'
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
    #: Why nothing was found (None when there are plans): one line a user can act on.
    reason: str | None = None
    #: Replanning without a plan: subassemblies reachable from the product that no split
    #: takes apart without cutting a piece on hand (or that have no split at all).
    stuck: tuple[str, ...] = ()
    #: No plan: why each of the product's first dead ends is one (`andor.explain`).
    no_plan_reasons: tuple[str, ...] = ()
    #: What found the plan: "dp" (the dynamic programme over the complete graph; under
    #: search aostar when the bounds proved loose and the complete graph was small,
    #: `hyperarc.plans.aostar.DP_LIMIT`) or "aostar" (the best-first search).
    solved_by: str = ""
    #: False when no search ran: two parts no operation can separate proved there is no
    #: plan before any node was expanded (`hyperarc.andor.explain.inseparable_pair`).
    searched: bool = True
    #: False when AO*'s time limit stopped the search before it proved its plan optimal.
    optimal: bool = True
    #: A proven lower bound on every plan's cost; None: the cheapest plan's own cost.
    lower_bound: float | None = None
    #: AO*'s time limit in CPU seconds (None: none).
    time_limit: float | None = None

    def __post_init__(self) -> None:
        if not self.solved_by:
            object.__setattr__(self, "solved_by", self.search)

    @property
    def found(self) -> bool:
        return bool(self.plans)

    @property
    def bound(self) -> float | None:
        """The proven lower bound on every plan's cost (the cheapest plan's cost when it is
        proved optimal; None without a plan and without a bound)."""
        if self.lower_bound is not None:
            return self.lower_bound
        return self.plans[0].cost if self.plans else None

    @property
    def gap(self) -> float | None:
        """(cost - lower bound) / cost of the cheapest plan, as MIP solvers give it: 0 when
        it is proved optimal or costs 0, None without a plan."""
        if not self.plans:
            return None
        cost, bound = self.plans[0].cost, self.bound
        if self.optimal or bound is None or cost <= 0:
            return 0.0
        return max(0.0, (cost - bound) / cost)

    def plan_record(self, rank: int) -> dict[str, Any]:
        """The JSON object of plan `rank` (0 = cheapest): rank (from 1), cost, plan (the
        seed's list syntax), operations, sequences, the cost's named terms summed over the
        plan (`plan_terms`: they add up to the cost, ``direction_change`` one of them) and one
        `split` row per operation (each with its own ``terms``)."""
        from hyperarc.plans.best import format_plan, operation_rows, plan_terms

        plan = self.plans[rank]
        return {
            "rank": rank + 1,
            "cost": plan.cost,
            "plan": format_plan(self.assembly, plan.root),
            "operations": plan.n_operations,
            "sequences": plan.sequences(),
            "terms": plan_terms(self.assembly, self.cost, plan),
            "split": operation_rows(self.assembly, plan, self.cost),
        }

    def as_dict(self) -> dict[str, Any]:
        """The one JSON document of `best` and `replan` (`BEST_SCHEMA`): the product, the
        cost, the search and its effort, the pieces on hand (replan), ``plans`` cheapest
        first (a list, also for one plan) and, when there is none, ``no_plan_reasons``.

        >>> from hyperarc.model.assembly import Assembly, Contact
        >>> from hyperarc.plans.costs import Operations
        >>> pair = Assembly(("A", "B"), (Contact(0, 1),), name="pair")
        >>> document = select_plans(pair, Operations()).as_dict()
        >>> document["plans"][0]["plan"], document["search"], document["graph_nodes"]
        ('(AB A|B (A) (B))', 'dp', 3)
        """
        from hyperarc.plans.costs import describe

        document: dict[str, Any] = {
            "product": self.assembly.name,
            "cost_model": describe(self.cost),
            "search": self.search,
            "solved_by": self.solved_by,
            "expanded": self.expanded,
            "graph_nodes": self.graph_nodes,
            "hyperarcs": self.hyperarcs,
            "optimal": self.optimal,
            "lower_bound": self.bound,
            "gap": self.gap,
            "time_limit": self.time_limit,
        }
        if self.on_hand:
            document["state"] = [self.assembly.node_name(p) for p in self.on_hand]
            document["loose"] = [self.assembly.node_name(p) for p in self.loose]
        document["plans"] = [self.plan_record(r) for r in range(len(self.plans))]
        document["reason"] = self.reason
        document["stuck"] = list(self.stuck)
        document["no_plan_reasons"] = list(self.no_plan_reasons)
        return document

    def text(self, *, source: str = "", full_names: bool = False) -> str:
        """The report as ``best`` and ``replan`` print it: a title naming the product (or
        `source`, the file it came from, when it has no name), the cost with the settings
        its figures depend on (`cost_phrase`) and the search's effort; then a rank table
        when there are several plans, and each plan with one row per operation. No plan:
        the reason and the product's first dead ends. Subassemblies are named as
        `plans.labels.subassembly_names` does (`full_names`); no line is longer than
        `plans.labels.MAX_LINE`.

        >>> from hyperarc.model.assembly import Assembly, Contact
        >>> from hyperarc.plans.costs import Operations
        >>> pair = Assembly(("A", "B"), (Contact(0, 1),), name="pair")
        >>> text = select_plans(pair, Operations()).text()
        >>> text.splitlines()[0][:46]
        "Cheapest plans of pair under cost 'operations'"
        >>> print(text[text.index("plan 1"):])
        plan 1: cost 1, 1 operation, 1 linear sequence
          (AB A|B (A) (B))
          task                            dir   weight dir.change
          A|B                              +x        1          0
        """
        from hyperarc.plans.labels import subassembly_names, wrap_line

        names = subassembly_names(self.assembly, full_names=full_names)
        document = self.as_dict()
        lines = [f"{self._title(source)} under cost {cost_phrase(document['cost_model'])} "]
        lines[0] += f"({self._effort()})"
        groups = self.assembly.group_note(self.assembly.product)
        if groups:
            lines.append(f"groups (each plans as one part): {groups}")
        if self.on_hand:
            loose = ", ".join(document["loose"]) or "none"
            lines.append(f"on hand: {', '.join(document['state'])}; loose parts: {loose}")
        records = document["plans"]
        if not records:
            lines.append(self.reason or "no plan")
            lines += [f"  dead end       {line}" for line in document["no_plan_reasons"]]
            return "\n".join(wrapped for line in lines for wrapped in wrap_line(line))
        if len(records) > 1:
            lines += ["", f"{'rank':>4}  {'cost':>10}  {'ops':>3}  {'sequences':>9}  plan"]
            lines += [
                f"{r['rank']:>4}  {r['cost']:>10.4g}  {r['operations']:>3}  "
                f"{r['sequences']:>9}  {names.text(r['plan'])}"
                for r in records
            ]
        if not self.optimal:
            lines.append(self._unproved(records[0]["cost"]))
        for record in records:
            lines += _plan_lines(record, names)
        lines += names.legend()
        return "\n".join(wrapped for line in lines for wrapped in wrap_line(line))

    def _unproved(self, cost: float) -> str:
        """The line saying the plan is not proved optimal, how far it may be from the
        optimum, and what stopped the search (the parameter, as the library names it)."""
        gap = 100.0 * (self.gap or 0.0)
        return (
            f"plan cost {cost:.6g}, not proved optimal: the optimum is at least "
            f"{self.bound:.6g} (gap {gap:.3g} %); AO* stopped at time_limit "
            f"{self.time_limit:g} s of CPU"
        )

    def _title(self, source: str) -> str:
        if not self.on_hand:
            return f"Cheapest plans of {self.assembly.name or source}"
        return f"Plans finishing {self.assembly.name or PurePath(source).name}"

    def _effort(self) -> str:
        """What the search did: AO*'s expansions, or the size of dp's complete graph."""
        if not self.searched:
            return "no search: two parts below cannot be separated"
        arcs = _plural(self.hyperarcs, "hyperarc")
        if self.search == "aostar":
            effort = f"AO*: {_plural(self.expanded, 'node')} expanded, {arcs}"
            if self.solved_by == "dp":  # AO*'s bounds were loose: it solved the whole graph
                effort += "; bounds loose, the complete graph solved by dynamic programming"
            return effort
        nodes = _plural(self.graph_nodes or 0, "node")
        return f"dynamic programming over the complete graph: {nodes}, {arcs}"


def _dp_graph(
    assembly: Assembly,
    extra: Sequence[SplitChecker] | None,
    max_nodes: int | None,
    progress: ProgressCallback | None,
) -> AndOrGraph:
    """dp's complete graph, generated within `DP_REACH` unless `max_nodes` is given."""
    return _within_reach(
        lambda reach: generate(
            assembly, extra, max_nodes=max_nodes, progress=progress, reach=reach
        ),
        max_nodes,
    )


def _within_reach(build: Callable[[int | None], AndOrGraph], max_nodes: int | None) -> AndOrGraph:
    """``build(reach)`` with reach `DP_REACH` (None when `max_nodes` is given: the user set
    the limit), its `PastReach` told as dp's: what the estimate says and what to do. The
    memory budget's refusal names search aostar too (AO* needs no complete graph); the
    user's own `max_nodes` is left as it is."""
    try:
        return build(None if max_nodes is not None else DP_REACH)
    except PastReach as past:
        raise LimitExceeded(
            f"dp stopped: the complete graph would have about {past.estimate:.3g} nodes, past "
            f"dp's reach of {past.reach} ({past.basis}); search it with {{search}} aostar, or "
            "give {max_nodes} to let dp build it",
            parameters=("search", "max_nodes"),
        ) from None
    except LimitExceeded as stopped:
        if stopped.parameters:  # max_nodes: the user's limit, said as generate says it
            raise
        raise LimitExceeded(
            f"{stopped.template}; dp needs the complete graph: search it with {{search}} aostar",
            parameters=("search",),
        ) from None


def _plural(count: int, word: str) -> str:
    return f"{count} {word}" + ("" if count == 1 else "s")


def _plan_lines(record: dict[str, Any], names: SubassemblyNames) -> list[str]:
    """One plan of `Selection.text`: its figures, its tree, one row per operation (the
    joints it makes, the fastener it unscrews)."""
    from hyperarc.plans.labels import wrap_line

    lines = [
        "",
        f"plan {record['rank']}: cost {record['cost']:.6g}, "
        f"{_plural(record['operations'], 'operation')}, "
        f"{_plural(record['sequences'], 'linear sequence')}",
        *wrap_line(f"  {names.text(record['plan'])}"),
        f"  {'task':<30} {'dir':>4} {'weight':>8} {'dir.change':>10}",
    ]
    for op in record["split"]:
        lines.append(
            f"  {names.text(op['task']):<30} {op['direction'] or '-':>4} {op['weight']:>8.4g} "
            f"{op['direction_change']:>10.4g}"
            + "".join(f"  makes: {joint['text']}" for joint in op["joins"])
            + (f"  {op['unscrew']}" if op.get("unscrew") else "")
        )
    return lines


@dataclass(frozen=True)
class _ExpandedSplits:
    """The splits AO* may use, looked up without the complete graph (`costs.SplitLookup`):
    the parent is expanded and the split looked up, and the parent checked to be a node by
    `node_problem`."""

    assembly: Assembly
    expander: Expander

    def has_split(self, parent: int, side: int) -> bool:
        splits = self.expander([parent])
        sides = {*mask_ints(splits.moving), *mask_ints(splits.base)}
        return side in sides and node_problem(self.assembly, parent, self.expander) is None


def node_problem(assembly: Assembly, piece: int, expander: Expander) -> str | None:
    """Why `piece` is no node of the AND/OR graph (None if it is one), without the graph:
    a depth-first search from the product through the children that contain the piece.

    Parameters
    ----------
    assembly : Assembly
        The product.
    piece : int
        A part mask.
    expander : Expander
        Splits nodes with the product's checkers.

    Returns
    -------
    str or None
        Why the piece is no node, None when it is one.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.andor import Expander
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))  # F P M A B
    >>> expander = Expander(satellite)
    >>> print(node_problem(satellite, 0b00111, expander))  # FPM
    None
    >>> node_problem(satellite, 0b01001, expander)  # F and A, which never touch
    'no sequence of feasible splits of the product yields it'
    """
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


def product_and_graph(
    product: AndOrGraph | Assembly, graph: AndOrGraph | None = None
) -> tuple[Assembly, AndOrGraph | None]:
    """The assembly and its complete graph (None: not given) of a call taking the product's
    graph first or, in the older form, its assembly first and the graph as ``graph=``.

    Parameters
    ----------
    product : AndOrGraph or Assembly
        The first argument: a graph knows its assembly (``graph.assembly``).
    graph : AndOrGraph, optional
        The ``graph=`` argument (only beside an assembly).

    Returns
    -------
    tuple of Assembly and AndOrGraph or None
        The assembly, and the graph if one was given.

    Raises
    ------
    TypeError
        `product` is neither an `AndOrGraph` nor an `Assembly`, or `graph` is no graph.
    ParameterError
        A graph given first and another as `graph`.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> graph = hyperarc.generate(satellite)
    >>> product_and_graph(graph) == (satellite, graph), product_and_graph(satellite)[1]
    (True, None)
    >>> product_and_graph("satellite.yaml")
    Traceback (most recent call last):
    ...
    hyperarc.errors.ParameterTypeError: product: expected AndOrGraph or Assembly, got str
    """
    check_type(product, (AndOrGraph, Assembly), "product")
    if graph is not None:
        check_type(graph, AndOrGraph, "graph")
    if isinstance(product, Assembly):
        return product, graph
    if graph is not None and graph is not product:
        raise ParameterError("graph", "a graph is given first already: drop graph=")
    return product.assembly, product


def select_plans(
    product: AndOrGraph | Assembly,
    cost: PlanCost | str,
    *,
    k: int = 1,
    search: str = "dp",
    graph: AndOrGraph | None = None,
    goal: Goal | None = None,
    max_nodes: int | None = None,
    checkers: Sequence[SplitChecker] | None = None,
    reversible_only: bool = False,
    progress: ProgressCallback | None = None,
    time_limit: float | None = None,
) -> Selection:
    """The `k` cheapest plans under `cost` (`search` dp: k-best over the complete graph,
    given first or generated from the assembly given first; aostar: AO*, k = 1 only).
    `progress` hears the graph's generation (dp, when no graph is given) or AO*'s rounds,
    in the shape of `hyperarc.andor.generate`'s.

    `cost` is a `PlanCost` or its text (``"complexity"``, ``"complexity:contact=2"``, a
    weights file: `resolve_cost`). `checkers` and `reversible_only` (`plan_checkers`) add
    preconditions to the product's own, for the graph generated here and for AO*'s
    expansions (a `graph` passed in was built with its own). No plan: `Selection.reason`.

    Parameters
    ----------
    product : AndOrGraph or Assembly
        The product's complete AND/OR graph (its assembly is ``graph.assembly``), or the
        assembly, whose graph is then generated (dp) or searched implicitly (aostar).
    cost : PlanCost or str
        The cost to minimise, or its text (`resolve_cost`).
    k : int, optional
        How many of the cheapest plans (at most `hyperarc.limits.MAX_PLANS`).
    search : {"dp", "aostar"}, optional
        k-best dynamic programming over the complete graph, or AO* (k = 1; from an
        assembly only: it expands the splits itself).
    graph : AndOrGraph, optional
        The complete graph of an assembly given first (the older form of passing the
        graph first).
    goal : Goal, optional
        Subassemblies already on hand (`replan`).
    max_nodes : int, optional
        Stop generating the graph beyond this many nodes (`LimitExceeded`).
    checkers : sequence of SplitChecker, optional
        Preconditions added to the product's own.
    reversible_only : bool, optional
        Refuse operations that cut a permanent attachment.
    progress : callable, optional
        Hears the graph's generation (dp, no graph given) or AO*'s rounds, called as
        `hyperarc.generate`'s is: ``progress(nodes_expanded, nodes_found, hyperarcs)``.
    time_limit : float, optional
        Search aostar only: CPU seconds after which AO* returns the cheapest plan it knows
        with a proven lower bound (`Selection.optimal`, `lower_bound`, `gap`;
        `hyperarc.plans.aostar.ao_star`).

    Returns
    -------
    Selection
        The plans, cheapest first, with the search's figures; no plan: `Selection.reason`.

    Raises
    ------
    TypeError
        `product` is neither an `AndOrGraph` nor an `Assembly`.
    InputError
        An unknown cost, search or weights file; a graph given both first and as `graph`,
        or with search aostar.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.synthetic import chain
    >>> select_plans(chain(3), "complexity").plans[0].n_operations
    2
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> best = select_plans(graph, "operations", k=2)
    >>> [plan.n_operations for plan in best.plans], best.assembly is graph.assembly
    ([4, 4], True)
    """
    assembly, graph = product_and_graph(product, graph)
    # k-best keeps every candidate: bounded memory. A k that is no integer (a str, 2.5,
    # True) is a TypeError naming k, before any comparison with it.
    k = check_integer(k, "k")
    if max_nodes is not None:  # checked even when a graph given means no search runs
        check_integer(max_nodes, "max_nodes", low=1)
    if k > MAX_PLANS:
        check_count(k, "k", high=MAX_PLANS)
    if goal is not None:
        check_type(goal, Goal, "goal")
    cost = resolve_cost(cost, assembly)
    if not isinstance(cost, PlanCost):
        raise ParameterTypeError(
            "cost", f"expected a PlanCost or a cost name, got {type(cost).__name__}"
        )
    goal = goal or Goal()
    extra = plan_checkers(checkers, reversible_only=reversible_only) or None
    check_type(search, str, "search")
    check_callable(progress, "progress")
    if search not in SEARCHES:
        raise InputError(
            None, None, f"unknown search '{search}' (expected dp or aostar)", parameter="search"
        )
    _check_time_limit(time_limit, search)
    if k < 1:
        raise InputError(None, None, f"expected a number of plans >= 1, got {k}", parameter="k")
    if search == "aostar" and graph is not None:
        # AO* expands the assembly's splits itself: a graph built with other checkers
        # (reversible_only, say) would be silently ignored.
        raise ParameterError(
            "search",
            "AO* searches the product's splits from its assembly, not a complete graph given: "
            "give the assembly, or {search} dp over the graph",
        )
    if search == "aostar" and k != 1:
        raise InputError(
            None,
            None,
            "AO* finds the one cheapest plan; use {search} dp for {k} > 1",
            parameter="k",
            mentions=("search",),
        )
    if graph is None and assembly.n_parts > LOCK_PARTS:
        # A pair of parts no operation can separate proves there is no plan at once; without
        # this, both searches exhaust a graph that may be far too large (issue 21.1: a
        # 58-part import whose nut is blocked along its unscrew axis).
        from hyperarc.andor.explain import inseparable_pair

        lock = inseparable_pair(assembly, resolve_checkers(assembly, extra), goal.on_hand)
        if lock is not None:
            return Selection(assembly, cost, search, (), 0, None, 0, reason=lock, searched=False)
    if search == "aostar":
        expander = Expander(assembly, extra)
        check_against_splits(_ExpandedSplits(assembly, expander), cost)
        result = ao_star(
            assembly, cost, goal, expander=expander, progress=progress, time_limit=time_limit
        )
        plans = () if result.plan is None else (result.plan,)
        reason, stuck = (
            (None, ()) if plans else _why_none(assembly, goal, _expander_splits(expander))
        )
        return Selection(
            assembly,
            cost,
            search,
            plans,
            result.expanded,
            None,
            result.hyperarcs,
            reason=reason,
            stuck=stuck,
            solved_by=result.solved_by,
            optimal=result.optimal,
            lower_bound=None if result.optimal else result.lower_bound,
            time_limit=time_limit,
        )
    if graph is None:
        graph = _dp_graph(assembly, extra, max_nodes, progress)
    check_against_splits(graph, cost)
    found = tuple(best_plans(graph, cost, k, goal))
    reason, stuck = (None, ()) if found else _why_none(assembly, goal, _graph_splits(graph))
    return Selection(
        assembly,
        cost,
        search,
        found,
        graph.n_nodes,
        graph.n_nodes,
        graph.n_hyperarcs,
        reason=reason,
        stuck=stuck,
    )


SplitsOf = Callable[[int], list[tuple[int, int]]]


def _check_time_limit(time_limit: float | None, search: str) -> None:
    """A time limit is a number of seconds >= 0, for AO* only (dp's dynamic programme has
    no partial answer to give)."""
    if time_limit is None:
        return
    check_number(time_limit, "time_limit", low=0.0)
    if search != "aostar":
        raise InputError(
            None,
            None,
            "a time limit stops AO*'s best-first search; use it with {search} aostar",
            parameter="time_limit",
            mentions=("search",),
        )


def _graph_splits(graph: AndOrGraph) -> SplitsOf:
    def splits(node: int) -> list[tuple[int, int]]:
        if not graph.has_node(node):
            return []
        arcs = graph.arcs_of(graph.node_index(node))
        return [
            (graph.node_mask(int(graph.arc_base[a])), graph.node_mask(int(graph.arc_moving[a])))
            for a in arcs
        ]

    return splits


def _expander_splits(expander: Expander) -> SplitsOf:
    def splits(node: int) -> list[tuple[int, int]]:
        found = expander(as_masks([node], expander.assembly.n_parts))
        return list(zip(mask_ints(found.base), mask_ints(found.moving), strict=True))

    return splits


#: Nodes the walk of `_why_none` visits at most (its names are a hint, not a proof).
STUCK_WALK_LIMIT = 20_000


def _why_none(assembly: Assembly, goal: Goal, splits_of: SplitsOf) -> tuple[str, tuple[str, ...]]:
    """Why no plan reaches the goal's tips: the reason line and the stuck subassemblies.

    Without pieces on hand it is the product's dead ends (`hyperarc.andor.explain` says why
    each is one). With pieces, a walk from the product through the splits that keep every
    piece whole finds the subassemblies where it cannot go on: every split of theirs cuts a
    piece on hand, or they have none. Every plan is such a walk ending in tips, so when there
    is no plan each walk meets one of them (the walk names the first `STUCK_NAMED`).
    """
    if not goal.on_hand:
        return NO_ASSEMBLY_PLAN, ()
    pieces = sorted(goal.on_hand)

    def cuts(side: int) -> list[int]:
        return [p for p in pieces if side & p and side & p != p]

    def is_tip(side: int) -> bool:
        return side.bit_count() <= 1 or side in goal.on_hand

    stuck: list[str] = []
    seen = {assembly.product}
    stack = [assembly.product]
    while stack and len(seen) < STUCK_WALK_LIMIT and len(stuck) < STUCK_NAMED:
        node = stack.pop()
        splits = splits_of(node)
        cut: set[int] = set()
        whole: list[int] = []
        for base, moving in splits:
            broken = cuts(base) + cuts(moving)
            if broken:
                cut.update(broken)
            else:
                whole += [side for side in (base, moving) if not is_tip(side)]
        if not splits:
            stuck.append(f"{assembly.node_name(node)} has no feasible split")
        elif not whole and cut:
            names = ", ".join(assembly.node_name(p) for p in sorted(cut))
            stuck.append(
                f"every split of {assembly.node_name(node)} cuts a piece on hand ({names})"
            )
        for side in whole:
            if side not in seen:
                seen.add(side)
                stack.append(side)
    covered = 0
    for piece in pieces:
        covered |= piece
    loose = [name for p, name in enumerate(assembly.parts) if not covered >> p & 1]
    head = "no plan finishes the product from these subassemblies"
    if loose:
        head += f" and the loose parts {', '.join(loose)}"
    if stuck:
        head += ": " + "; ".join(stuck)
    return head, tuple(stuck)


def parse_state(assembly: Assembly, state: str | Sequence[str]) -> tuple[int, ...]:
    """Pieces on hand from ``"FP,M,A,B"`` (or a list of names): node names or parts joined
    by '+', disjoint.

    Parameters
    ----------
    assembly : Assembly
        The product.
    state : str or sequence of str
        The pieces, comma-separated or as a list.

    Returns
    -------
    tuple of int
        One part mask per piece, in the order given.

    Raises
    ------
    InputError
        A piece names no subassembly or shares parts with an earlier one.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> parse_state(satellite, "FP,M,A,B"), parse_state(satellite, ["F+P", "M", "A", "B"])
    ((3, 4, 8, 16), (3, 4, 8, 16))
    >>> parse_state(satellite, "FP,P")
    Traceback (most recent call last):
    ...
    hyperarc.errors.InputError: state: item 2: 'P' shares parts with an earlier piece
    """
    if not isinstance(state, str):
        # Each piece is a name: a number or a mask here is a wrong type, named as `state`.
        check_type(state, Sequence, "state")
        for text in state:
            check_type(text, str, "state")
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
                _no_subassembly(assembly, name),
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
    product: AndOrGraph | Assembly,
    cost: PlanCost | str,
    state: str | Sequence[str],
    *,
    k: int = 1,
    search: str = "dp",
    graph: AndOrGraph | None = None,
    max_nodes: int | None = None,
    checkers: Sequence[SplitChecker] | None = None,
    reversible_only: bool = False,
    progress: ProgressCallback | None = None,
    time_limit: float | None = None,
) -> Selection:
    """The cheapest plans finishing the product from the subassemblies on hand
    (`progress` as in `select_plans`).

    Parts in no piece are loose single parts. Each piece of two or more parts must be a node
    of the AND/OR graph (a feasible subassembly); the error names the first that is not.

    Parameters
    ----------
    product : AndOrGraph or Assembly
        The product's complete AND/OR graph, or its assembly (as in `select_plans`).
    cost : PlanCost or str
        The cost to minimise, or its text (`resolve_cost`).
    state : str or sequence of str
        The pieces on hand: ``"FPM,A,B"`` or ``["FPM", "A", "B"]``.
    k : int, optional
        How many of the cheapest plans.
    search : {"dp", "aostar"}, optional
        As in `select_plans`.
    graph : AndOrGraph, optional
        The complete graph of an assembly given first (as in `select_plans`).
    max_nodes : int, optional
        Stop generating the graph beyond this many nodes.
    checkers : sequence of SplitChecker, optional
        Preconditions added to the product's own.
    reversible_only : bool, optional
        Refuse operations that cut a permanent attachment.
    progress : callable, optional
        As in `select_plans`.
    time_limit : float, optional
        As in `select_plans` (search aostar).

    Returns
    -------
    Selection
        The plans finishing the product, with `Selection.on_hand` and `Selection.loose`.

    Raises
    ------
    TypeError
        `product` is neither an `AndOrGraph` nor an `Assembly`.
    InputError
        A piece names an unknown part, a part twice, or is not a feasible subassembly.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> chosen = replan(satellite, "operations", "FPM,A,B")
    >>> chosen.plans[0].n_operations  # two connectors left to plug in
    2
    >>> graph = hyperarc.generate(satellite)
    >>> replan(graph, "operations", "FPM,A,B").plans[0].n_operations
    2
    """
    if max_nodes is not None:  # checked here too: a graph given is not generated again
        check_integer(max_nodes, "max_nodes")
    assembly, graph = product_and_graph(product, graph)
    pieces = parse_state(assembly, state)
    extra = plan_checkers(checkers, reversible_only=reversible_only) or None
    expander = Expander(assembly, extra) if search == "aostar" else None
    if search != "aostar" and graph is None and search in SEARCHES:
        graph = _dp_graph(assembly, extra, max_nodes, progress)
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
    chosen = select_plans(
        assembly,
        cost,
        k=k,
        search=search,
        graph=graph,
        goal=goal,
        checkers=extra,
        progress=progress,
        time_limit=time_limit,
    )
    return replace(chosen, on_hand=pieces, loose=loose)


def plan_best(
    assembly: Assembly,
    cost: str | PlanCost = "operations",
    *,
    k: int = 1,
    search: str = "dp",
    state: str | Sequence[str] | None = None,
    max_nodes: int | None = None,
    checkers: Sequence[SplitChecker] | None = None,
    reversible_only: bool = False,
    progress: ProgressCallback | None = None,
    accuracy: float | None = None,
    time_limit: float | None = None,
) -> Selection:
    """`hyperarc best` (and, with `state`, `hyperarc replan`) as one call: resolve `cost`
    (a name, ``name:key=value``, a weights file or a `PlanCost`; `accuracy` the positioning
    device's for the entropy cost, `resolve_cost`), build the complete graph
    for ``dp`` (`max_nodes`; `checkers` and `reversible_only` as in `plan_checkers`),
    select the `k` cheapest plans (from the pieces on hand when `state` is given) and, when
    there is none, say why from the graph's dead ends (`Selection.no_plan_reasons`).
    `progress` hears the generation of dp's graph, or AO*'s rounds.

    Parameters
    ----------
    assembly : Assembly
        The product.
    cost : str or PlanCost, optional
        The cost to minimise (default: the number of operations).
    k : int, optional
        How many of the cheapest plans.
    search : {"dp", "aostar"}, optional
        k-best over the complete graph, or AO*.
    state : str or sequence of str, optional
        Pieces on hand (`replan`); None plans from single parts.
    max_nodes : int, optional
        Stop generating the graph beyond this many nodes (`LimitExceeded`).
    checkers : sequence of SplitChecker, optional
        Preconditions added to the product's own.
    reversible_only : bool, optional
        Refuse operations that cut a permanent attachment.
    progress : callable, optional
        Hears the graph's generation (`hyperarc.generate`).
    accuracy : float, optional
        The positioning device's accuracy of the entropy cost (``entropy:accuracy=``).
    time_limit : float, optional
        Search aostar only: CPU seconds after which AO* returns the cheapest plan it knows
        and a proven lower bound (`select_plans`).

    Returns
    -------
    Selection
        The plans and the figures of the search; its `Selection.as_dict` is ``best --json``.

    Raises
    ------
    TypeError
        `assembly` is not an `Assembly`.
    InputError
        An unknown cost or search, or a bad `state`.
    LimitExceeded
        `max_nodes` stopped the graph's generation.

    Examples
    --------
    >>> from hyperarc.model.assembly import Assembly, Contact
    >>> chain = Assembly(("A", "B", "C"), (Contact(0, 1), Contact(1, 2)), name="chain")
    >>> best = plan_best(chain, "operations", k=2)
    >>> [r["cost"] for r in best.as_dict()["plans"]]
    [2.0, 2.0]
    >>> plan_best(chain, state="AB,C").as_dict()["plans"][0]["operations"]
    1
    """
    check_type(assembly, Assembly, "assembly")
    check_type(search, str, "search")
    check_callable(progress, "progress")
    if search not in SEARCHES:
        raise InputError(
            None, None, f"unknown search '{search}' (expected dp or aostar)", parameter="search"
        )
    _check_time_limit(time_limit, search)
    chosen = resolve_cost(cost, assembly, accuracy=accuracy)
    graph = None
    if max_nodes is not None:
        check_integer(max_nodes, "max_nodes", low=1)
    if search == "dp" and not (state is None and _inseparable(assembly, checkers, reversible_only)):
        graph = _within_reach(
            lambda reach: plan_graph(
                assembly,
                checkers=checkers,
                reversible_only=reversible_only,
                max_nodes=max_nodes,
                progress=progress,
                reach=reach,
            ),
            max_nodes,
        )
    options: dict[str, Any] = {
        "k": k,
        "search": search,
        "graph": graph,
        "checkers": checkers,
        "reversible_only": reversible_only,
        # AO*'s rounds (the graph of dp is generated above, with its own progress).
        "progress": progress if search == "aostar" else None,
        "time_limit": time_limit,
    }
    if state is None:
        selection = select_plans(assembly, chosen, **options)
    else:
        selection = replan(assembly, chosen, state, **options)
    if selection.plans or graph is None or not len(graph.dead_ends):
        return selection
    from hyperarc.andor.explain import explain_dead_ends

    # Why there is no plan, as `plans` and `graph` say it (the product's dead ends first),
    # judged by the checkers the graph was built with: under reversible_only a split that
    # cuts a permanent joint is not feasible (it was counted as one).
    built_with = plan_checkers(checkers, reversible_only=reversible_only) or None
    why = tuple(e.summary() for e in explain_dead_ends(graph, built_with, limit=3))
    return replace(selection, no_plan_reasons=why)


def _inseparable(
    assembly: Assembly, checkers: Sequence[SplitChecker] | None, reversible_only: bool
) -> bool:
    """Whether two parts no operation separates prove there is no plan (`select_plans` then
    says which, without the graph)."""
    from hyperarc.andor.explain import inseparable_pair

    if assembly.n_parts <= LOCK_PARTS:
        return False
    extra = plan_checkers(checkers, reversible_only=reversible_only) or None
    return inseparable_pair(assembly, resolve_checkers(assembly, extra)) is not None


def _nullable(kind: str) -> dict[str, Any]:
    return {"type": [kind, "null"]}


_ATTACHMENT = {
    "type": "object",
    "required": ["name", "kind", "parts"],
    "properties": {
        "name": {"type": "string"},
        "kind": {"type": "string"},
        "parts": {"type": "array", "items": {"type": "string"}},
        "text": {"type": "string"},
    },
}

#: A cost's named terms (`PlanCost.terms`, and ``direction_change`` for a whole plan).
_TERMS: dict[str, Any] = {"type": "object", "additionalProperties": {"type": "number"}}

#: The JSON Schema of `Selection.as_dict` (`hyperarc best --json`, `replan --json`).
BEST_SCHEMA: dict[str, Any] = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": "hyperarc best / replan",
    "type": "object",
    "required": [
        "product",
        "cost_model",
        "search",
        "solved_by",
        "expanded",
        "graph_nodes",
        "hyperarcs",
        "optimal",
        "lower_bound",
        "gap",
        "time_limit",
        "plans",
        "reason",
        "stuck",
        "no_plan_reasons",
    ],
    "additionalProperties": False,
    "properties": {
        "product": {"type": "string"},
        "cost_model": {
            "type": "object",
            "required": ["name", "direction_change"],
            "properties": {"name": {"type": "string"}, "direction_change": {"type": "number"}},
        },
        "search": {"enum": list(SEARCHES)},
        "solved_by": {"enum": list(SEARCHES)},
        "expanded": {"type": "integer", "minimum": 0},
        "graph_nodes": _nullable("integer"),
        "hyperarcs": {"type": "integer", "minimum": 0},
        "optimal": {"type": "boolean"},
        "lower_bound": _nullable("number"),
        "gap": _nullable("number"),
        "time_limit": _nullable("number"),
        "state": {"type": "array", "items": {"type": "string"}},
        "loose": {"type": "array", "items": {"type": "string"}},
        "reason": _nullable("string"),
        "stuck": {"type": "array", "items": {"type": "string"}},
        "no_plan_reasons": {"type": "array", "items": {"type": "string"}},
        "plans": {
            "type": "array",
            "items": {
                "type": "object",
                "required": ["rank", "cost", "plan", "operations", "sequences", "split"],
                "additionalProperties": False,
                "properties": {
                    "rank": {"type": "integer", "minimum": 1},
                    "cost": {"type": "number"},
                    "plan": {"type": "string"},
                    "operations": {"type": "integer", "minimum": 0},
                    "sequences": {"type": "integer", "minimum": 1},
                    "terms": _TERMS,
                    "split": {
                        "type": "array",
                        "items": {
                            "type": "object",
                            "required": [
                                "task",
                                "direction",
                                "weight",
                                "direction_change",
                                "releases",
                                "joins",
                            ],
                            "additionalProperties": False,
                            "properties": {
                                "task": {"type": "string"},
                                "direction": _nullable("string"),
                                "weight": {"type": "number"},
                                "direction_change": {"type": "number"},
                                "unscrew": _nullable("string"),
                                "terms": _TERMS,
                                "releases": {"type": "array", "items": _ATTACHMENT},
                                "joins": {"type": "array", "items": _ATTACHMENT},
                            },
                        },
                    },
                },
            },
        },
    },
}


def _no_subassembly(assembly: Assembly, name: str) -> str:
    """``'F+Q' names no subassembly (no part 'Q')``: the error's text, with the reason."""
    why = assembly.name_problem(name)
    return f"{excerpt(name)} names no subassembly" + (f" ({why})" if why else "")
