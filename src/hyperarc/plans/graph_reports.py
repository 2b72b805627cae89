"""The reports of the AND/OR graph itself (seed section II): its size and plan counts
(`graph_report`), its solution trees (`plans_report`) and why a node has the splits it has
(`explain_report`).

Each is one library call returning a report that owns its JSON document (``as_dict()``), its
JSON Schema (``GRAPH_SCHEMA`` ... named in `hyperarc.schemas`) and its text (``text()``); the
commands ``graph``, ``plans`` and ``explain`` only parse, call and print.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Any

from hyperarc.docschema import (
    COUNT,
    GROUPS,
    NUMBER,
    STRING,
    STRINGS,
    array,
    document,
    obj,
)
from hyperarc.errors import InputError, check_integer, check_type, excerpt

if TYPE_CHECKING:
    from hyperarc.andor.explain import NodeExplanation
    from hyperarc.andor.graph import AndOrGraph
    from hyperarc.model.assembly import Assembly
    from hyperarc.plans.labels import SubassemblyNames


#: Dead ends a graph report explains (the product first), the rest only counted.
DEAD_ENDS_EXPLAINED = 3
#: Candidate splits `explain_report` lists by default.
DEFAULT_EXPLAIN_LIMIT = 50

Progress = Callable[[int, int, int], None]


def named_text(lines: list[str], names: SubassemblyNames, *, rewrite: bool = True) -> str:
    """`lines` (built with full names, or already in `names` when not `rewrite`) in `names`,
    the legend once after them, no line past `plans.labels.MAX_LINE` characters (issue 22:
    long names become the drawings' symbols; a legend only when a symbol was printed)."""
    from hyperarc.plans.listing import named_lines

    return "\n".join(named_lines(lines, names, rewrite=rewrite))


def _groups(assembly: Assembly) -> dict[str, list[str]]:
    """Each group planned as one part: what it stands for (issue 19)."""
    return {g.name: list(g.members) for g in assembly.groups}


def dead_end_reasons(graph: AndOrGraph, reversible_only: bool = False) -> tuple[str, ...]:
    """Why nodes have no feasible split (the product first): a few actionable lines, under
    the checkers the graph was built with (`plan_checkers`)."""
    if not len(graph.dead_ends):
        return ()
    from hyperarc.andor.explain import explain_dead_ends
    from hyperarc.plans.graphs import plan_checkers

    checkers = plan_checkers(reversible_only=reversible_only)
    found = explain_dead_ends(graph, checkers, limit=DEAD_ENDS_EXPLAINED)
    return tuple(e.summary() for e in found)


def _dead_end_lines(why: tuple[str, ...], n_dead: int, source: str) -> list[str]:
    lines = [f"  dead end       {line}" for line in why]
    if n_dead > len(why):
        more = n_dead - len(why)
        lines.append(f"  ... {more} more dead ends: hyperarc explain {source} --node NAME")
    return lines


@dataclass(frozen=True)
class GraphReport:
    """The complete AND/OR graph of a product: its size, its plan counts and why its first
    dead ends are dead (`dead_end_reasons`). `seconds`: generation plus counting.

    Attributes
    ----------
    graph : AndOrGraph
        The product's complete AND/OR graph.
    source : str
        Where the product was read from (named in the text when the product has no name).
    solution_trees : int
        The number of solution trees (assembly plans).
    sequences : int
        The number of linear assembly sequences.
    seconds : float
        Time taken by the generation and the counting.
    dead_end_reasons : tuple of str
        Why the first dead ends are dead, one line each.
    written : str or None
        The file the graph was exported to (``hyperarc.assembling.product_graph`` with
        ``out=``), named by the text and by the document (``written``); None: not exported.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> report = graph_report(satellite, source="satellite.yaml")
    >>> report.graph.n_nodes, report.solution_trees, report.sequences
    (11, 4, 4)
    >>> report.counts
    {'solution_trees': 4, 'sequences': 4}
    """

    graph: AndOrGraph
    source: str
    solution_trees: int
    sequences: int
    seconds: float
    dead_end_reasons: tuple[str, ...] = ()
    written: str | None = None

    @property
    def counts(self) -> dict[str, int]:
        """The plan counts as the graph export records them."""
        return {"solution_trees": self.solution_trees, "sequences": self.sequences}

    def as_dict(self) -> dict[str, Any]:
        """The JSON document of ``graph --json`` (`GRAPH_SCHEMA`); ``written`` only when the
        graph was exported, as ``repair --json`` has ``drawings``."""
        graph, assembly = self.graph, self.graph.assembly
        doc: dict[str, Any] = {
            "name": assembly.name,
            "parts": assembly.n_parts,
            "nodes": graph.n_nodes,
            "hyperarcs": graph.n_hyperarcs,
            "permanent_hyperarcs": int(graph.arc_permanent.sum()),
            "dead_ends": len(graph.dead_ends),
            "solution_trees": self.solution_trees,
            "sequences": self.sequences,
            "seconds": round(self.seconds, 3),
        }
        if self.dead_end_reasons:
            doc["dead_end_reasons"] = list(self.dead_end_reasons)
        if assembly.groups:
            doc["groups"] = _groups(assembly)
        if self.written is not None:
            doc["written"] = self.written
        return doc

    def text(self, *, full_names: bool = False) -> str:
        """The report as text; its last line says where the graph was exported (`written`),
        if it was."""
        from hyperarc.plans.labels import subassembly_names

        graph, assembly = self.graph, self.graph.assembly
        lines = [f"{assembly.name or self.source}: {assembly.n_parts} parts"]
        if assembly.groups:
            lines.append(f"  groups         {assembly.group_note(assembly.product)}")
        lines.append(f"  nodes          {graph.n_nodes}  (dead ends: {len(graph.dead_ends)})")
        permanent = int(graph.arc_permanent.sum())
        joints = f"  ({permanent} make a permanent joint: assembly only)" if permanent else ""
        lines += [
            f"  hyperarcs      {graph.n_hyperarcs}{joints}",
            f"  solution trees {self.solution_trees}",
            f"  sequences      {self.sequences}",
            f"  time           {self.seconds:.3f} s",
            *_dead_end_lines(self.dead_end_reasons, len(graph.dead_ends), self.source),
        ]
        if self.written is not None:
            lines.append(f"  written        {self.written}")
        return named_text(lines, subassembly_names(assembly, full_names=full_names))


def graph_report(
    assembly: Assembly,
    *,
    source: str = "",
    max_nodes: int | None = None,
    reversible_only: bool = False,
    progress: Progress | None = None,
) -> GraphReport:
    """Generate the complete AND/OR graph of `assembly` and count its plans.

    `source` names the product where it has no name (the file it came from);
    `reversible_only`: the seed's graph of reversible operations (`plans.graphs.plan_graph`).

    Parameters
    ----------
    assembly : Assembly
        The product.
    source : str, optional
        Names the product where it has no name (the file it came from).
    max_nodes : int, optional
        Stop generating the graph beyond this many nodes (`LimitExceeded`).
    reversible_only : bool, optional
        The seed's graph of reversible operations only.
    progress : callable, optional
        Hears the graph's generation.

    Returns
    -------
    GraphReport
        The graph, its counts and why dead ends are dead (``as_dict``, ``text``).

    Raises
    ------
    TypeError
        `assembly` is not an `Assembly`.
    LimitExceeded
        `max_nodes` or the memory budget stopped the generation.

    Examples
    --------
    >>> from hyperarc.model.assembly import Assembly, Contact
    >>> pair = Assembly(("A", "B"), (Contact(0, 1),), name="pair")
    >>> report = graph_report(pair)
    >>> report.as_dict()["nodes"], report.solution_trees
    (3, 1)
    """
    from hyperarc.model.assembly import Assembly  # only for the check: a light module

    check_type(assembly, Assembly, "assembly")
    check_type(source, str, "source")
    from hyperarc.plans.counting import count_sequences, count_solution_trees
    from hyperarc.plans.graphs import plan_graph

    start = time.perf_counter()
    graph = plan_graph(
        assembly, reversible_only=reversible_only, max_nodes=max_nodes, progress=progress
    )
    trees, sequences = count_solution_trees(graph), count_sequences(graph)
    seconds = time.perf_counter() - start
    why = dead_end_reasons(graph, reversible_only)
    return GraphReport(graph, source, trees, sequences, seconds, why)


@dataclass(frozen=True)
class PlanEntry:
    """One solution tree as listed: the seed's list syntax, the permanent joints its
    operations make (assembly only) and up to the asked number of its linear sequences."""

    tree: str
    permanent_joints: tuple[str, ...] = ()
    sequences: tuple[tuple[str, ...], ...] | None = None

    def as_dict(self) -> dict[str, Any]:
        doc: dict[str, Any] = {"tree": self.tree}
        if self.permanent_joints:
            doc["permanent_joints"] = list(self.permanent_joints)
        if self.sequences is not None:
            doc["sequences"] = [list(s) for s in self.sequences]
        return doc


@dataclass(frozen=True)
class PlansReport:
    """The first solution trees of a product's AND/OR graph, and how many there are.

    The trees are listed lazily: `entries` enumerates them again on each call, and
    `text_lines` / `json_chunks` write the listing as it is made (the first plan at once,
    memory bounded however long the listing: `plans.listing`); `plans`, `text` and
    `as_dict` collect it.

    Attributes
    ----------
    graph : AndOrGraph
        The product's complete AND/OR graph.
    source : str
        Where the product was read from.
    total : int
        How many solution trees the graph has.
    limit : int
        How many of them are listed.
    sequences : int
        Linear sequences listed per tree (0: none).
    no_plan_reasons : tuple of str
        Why there is no plan, when there is none.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> report = plans_report(satellite, limit=2)
    >>> report.total, report.found, len(report.as_dict()["plans"])
    (4, True, 2)
    >>> report.as_dict()["plans"][0]["tree"]
    '(FPMAB FPMB|A (FPMB FPM|B (FPM FP|M (FP F|P (F) (P)) (M)) (B)) (A))'
    """

    graph: AndOrGraph
    source: str
    total: int
    limit: int
    sequences: int = 0
    no_plan_reasons: tuple[str, ...] = field(default=())

    @property
    def found(self) -> bool:
        return self.total > 0

    @property
    def shown(self) -> int:
        """How many trees the listing holds: `limit` of them, or all when there are fewer."""
        return min(self.limit, self.total)

    def entries(self) -> Iterator[PlanEntry]:
        """The listed trees, one at a time, in the graph's order of hyperarcs."""
        from hyperarc.plans.trees import format_tree, linear_sequences, solution_trees, task_name

        graph = self.graph
        for tree in solution_trees(graph, limit=self.limit):
            # Operations that make a permanent joint (weld, glue): assembly only, never undone.
            joints = tuple(p for arc in tree.arcs() for p in graph.joint_phrases(arc))
            orders = None
            if self.sequences:
                orders = tuple(
                    tuple(task_name(graph, arc) for arc in seq)
                    for seq in linear_sequences(tree, limit=self.sequences)
                )
            yield PlanEntry(format_tree(graph, tree), joints, orders)

    @cached_property
    def plans(self) -> tuple[PlanEntry, ...]:
        """The listed trees, collected (the whole listing in memory)."""
        return tuple(self.entries())

    def _head(self) -> dict[str, Any]:
        from hyperarc.plans.select import NO_ASSEMBLY_PLAN

        assembly = self.graph.assembly
        doc: dict[str, Any] = {"solution_trees": self.total, "shown": self.shown, "plans": None}
        if assembly.groups:
            doc["groups"] = _groups(assembly)
        if not self.found:
            doc["no_plan_reason"] = NO_ASSEMBLY_PLAN
        if self.no_plan_reasons:
            doc["no_plan_reasons"] = list(self.no_plan_reasons)
        return doc

    def as_dict(self) -> dict[str, Any]:
        """The JSON document of ``plans --json`` (`PLANS_SCHEMA`)."""
        return {**self._head(), "plans": [p.as_dict() for p in self.plans]}

    def json_chunks(self) -> Iterator[str]:
        """The JSON text of `as_dict` (indent 2), the trees written as they are listed."""
        from hyperarc.plans.listing import json_chunks

        return json_chunks(self._head(), "plans", (p.as_dict() for p in self.entries()))

    def text_lines(self, *, full_names: bool = False) -> Iterator[str]:
        """The lines of `text`, each tree's as it is listed (the legend last)."""
        from hyperarc.plans.labels import subassembly_names
        from hyperarc.plans.listing import named_lines

        names = subassembly_names(self.graph.assembly, full_names=full_names)
        return named_lines(self._lines(), names)

    def text(self, *, full_names: bool = False) -> str:
        return "\n".join(self.text_lines(full_names=full_names))

    def _lines(self) -> Iterator[str]:
        from hyperarc.plans.select import NO_ASSEMBLY_PLAN

        assembly = self.graph.assembly
        yield f"{self.total} solution trees; showing {self.shown}"
        if assembly.groups:
            note = assembly.group_note(assembly.product)
            yield f"groups (each plans as one part): {note}"
        if not self.found:
            dead = len(self.graph.dead_ends)
            yield NO_ASSEMBLY_PLAN
            yield from _dead_end_lines(self.no_plan_reasons, dead, self.source)
        for k, entry in enumerate(self.entries(), 1):
            yield f"{k}. {entry.tree}"
            if entry.permanent_joints:
                joints = "; ".join(entry.permanent_joints)
                yield f"     permanent joints made: {joints}"
            for seq in entry.sequences or ():
                yield "     assembly order: " + " ; ".join(seq)


def plans_report(
    assembly: Assembly,
    *,
    limit: int = 10,
    sequences: int = 0,
    source: str = "",
    max_nodes: int | None = None,
    reversible_only: bool = False,
    progress: Progress | None = None,
) -> PlansReport:
    """The first `limit` solution trees of `assembly`'s AND/OR graph in the seed's list
    syntax, each with up to `sequences` linear sequences (0: none), and their number.

    Parameters
    ----------
    assembly : Assembly
        The product.
    limit : int, optional
        How many solution trees to list.
    sequences : int, optional
        Linear sequences listed per tree.
    source : str, optional
        Names the product where it has no name (the file it came from).
    max_nodes : int, optional
        Stop generating the graph beyond this many nodes (`LimitExceeded`).
    reversible_only : bool, optional
        The seed's graph of reversible operations only.
    progress : callable, optional
        Hears the graph's generation.

    Returns
    -------
    PlansReport
        The trees and their number (``as_dict``, ``text``).

    Raises
    ------
    TypeError
        `assembly` is not an `Assembly`.
    ParameterError
        A negative `limit` or `sequences`.

    Examples
    --------
    >>> from hyperarc.model.assembly import Assembly, Contact
    >>> pair = Assembly(("A", "B"), (Contact(0, 1),), name="pair")
    >>> plans_report(pair).as_dict()["plans"]
    [{'tree': '(AB A|B (A) (B))'}]
    """
    from hyperarc.model.assembly import Assembly  # only for the check: a light module

    check_type(assembly, Assembly, "assembly")
    check_type(source, str, "source")
    from hyperarc.plans.counting import count_solution_trees
    from hyperarc.plans.graphs import plan_graph

    check_integer(limit, "limit", low=0)
    check_integer(sequences, "sequences", low=0)
    # Python's islice takes at most sys.maxsize; anything larger already means "all".
    limit, sequences = min(limit, sys.maxsize), min(sequences, sys.maxsize)
    graph = plan_graph(
        assembly, reversible_only=reversible_only, max_nodes=max_nodes, progress=progress
    )
    total = count_solution_trees(graph)
    why = dead_end_reasons(graph, reversible_only) if total == 0 else ()
    return PlansReport(graph, source, total, limit, sequences, why)


@dataclass(frozen=True)
class ExplainReport:
    """The candidate splits of one node with the first precondition rejecting each
    (`andor.explain.explain_node`), the first `limit` of them shown.

    Attributes
    ----------
    explanation : NodeExplanation
        Every candidate split of the node and the precondition that rejects it.
    limit : int
        How many of the candidates are shown (`shown`).

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> report = explain_report(satellite, limit=3)
    >>> report.as_dict()["summary"], len(report.shown)
    ('FPMAB: 2 feasible split(s) of 15 candidates', 3)
    """

    explanation: NodeExplanation
    limit: int

    @property
    def shown(self) -> tuple[Any, ...]:
        return self.explanation.verdicts[: self.limit]

    def as_dict(self) -> dict[str, Any]:
        """The JSON document of ``explain --json`` (`EXPLAIN_SCHEMA`)."""
        e = self.explanation
        assembly = e.assembly
        return {
            "node": e.name,
            "parts": sorted(assembly.names(e.node), key=assembly.parts.index),
            "candidates": e.candidates,
            "examined": e.examined,
            "counts": dict(e.counts),
            "summary": e.summary(),
            "shown": len(self.shown),
            "splits": [
                {
                    "task": v.task(assembly),
                    "base": assembly.node_name(v.base),
                    "moving": assembly.node_name(v.moving),
                    "verdict": v.rejected_by or "feasible",
                    "reason": v.reason,
                    "directions": list(v.directions),
                }
                for v in self.shown
            ],
        }

    def text(self, *, full_names: bool = False) -> str:
        """One line per candidate shown: verdict, task, reason, in columns."""
        from hyperarc.andor.explain import bounded_name
        from hyperarc.plans.labels import subassembly_names

        e = self.explanation
        assembly = e.assembly
        names = subassembly_names(assembly, full_names=full_names)

        def named(text: str, *masks: int) -> str:
            # The library cuts long names ('a+b+...+l+... (29 parts)'); with symbols the
            # whole subassembly fits, so each cut name of this line's subassemblies (the
            # node, the split's base and moving: distinct cut names) becomes its symbol.
            if names.short:
                for mask in (e.node, *masks):
                    cut = bounded_name(assembly, mask)
                    if cut != assembly.node_name(mask):  # whole names: names.text's words
                        text = text.replace(cut, names.name(mask))
            return names.text(text)

        shown = self.shown
        lines = [named(e.summary())]
        if assembly.group_note(e.node):
            lines.append(names.text(f"  groups: {assembly.group_note(e.node)}"))
        if e.only_single_parts:
            lines.append(
                f"  (too many candidates to test them all: the {e.examined} "
                "one-part removals are shown)"
            )
        # Widths measured on the names printed, so the columns line up in either form.
        tasks = [names.text(v.task(assembly)) for v in shown]
        width = max((len(v.rejected_by or "feasible") for v in shown), default=8)
        task_width = max((len(t) for t in tasks), default=4)
        for v, task in zip(shown, tasks, strict=True):
            label = v.rejected_by or "feasible"
            reason = named(v.reason, v.base, v.moving)
            lines.append(f"  {label:<{width}}  {task:<{task_width}}  {reason}")
        if len(shown) < len(e.verdicts):
            lines.append(f"  ... {len(e.verdicts) - len(shown)} more (--limit N)")
        return named_text(lines, names, rewrite=False)  # field by field: columns line up


def explain_report(
    assembly: Assembly,
    node: str | None = None,
    *,
    limit: int = DEFAULT_EXPLAIN_LIMIT,
    source: str = "",
) -> ExplainReport:
    """Every candidate split of `node` (named like ``FPM`` or ``a+b``; None: the product)
    with the first precondition that rejects it (seed section II's four preconditions),
    `limit` of them shown.

    Parameters
    ----------
    assembly : Assembly
        The product.
    node : str, optional
        The subassembly (part names); None: the whole product.
    limit : int, optional
        Candidate splits shown.
    source : str, optional
        Names the product where it has no name.

    Returns
    -------
    ExplainReport
        Each candidate split and the precondition that rejects it (``as_dict``, ``text``).

    Raises
    ------
    TypeError
        `assembly` is not an `Assembly`.
    InputError
        `node` names no subassembly of the product.

    Examples
    --------
    >>> from hyperarc.model.assembly import Assembly, Contact
    >>> pair = Assembly(("A", "B"), (Contact(0, 1),), name="pair")
    >>> explain_report(pair).as_dict()["summary"]
    'AB: 1 feasible split(s) of 1 candidates'
    """
    from hyperarc.model.assembly import Assembly  # only for the check: a light module

    check_type(assembly, Assembly, "assembly")
    check_type(source, str, "source")
    from hyperarc.andor.explain import DEFAULT_MAX_CANDIDATES, explain_node

    check_integer(limit, "limit", low=0)
    check_type(node, (str, type(None)), "node")
    mask = assembly.product
    if node is not None:
        try:
            mask = assembly.parse_node(node)
        except KeyError:
            why = assembly.name_problem(node)
            raise InputError(
                None,
                None,
                f"{excerpt(node)} names no subassembly ({why + '; ' if why else ''}expected "
                f"part names of {assembly.name or source} joined as in FPM, or with + when "
                "names are longer)",
                parameter="node",
            ) from None
    explanation = explain_node(assembly, mask, max_candidates=DEFAULT_MAX_CANDIDATES)
    return ExplainReport(explanation, min(limit, sys.maxsize))


_GROUPS_OPTIONAL = {"groups": GROUPS}

#: The JSON Schema of `GraphReport.as_dict` (``hyperarc graph --json``).
GRAPH_SCHEMA = document(
    "hyperarc graph",
    obj(
        {
            "name": STRING,
            "parts": COUNT,
            "nodes": COUNT,
            "hyperarcs": COUNT,
            "permanent_hyperarcs": COUNT,
            "dead_ends": COUNT,
            "solution_trees": COUNT,
            "sequences": COUNT,
            "seconds": NUMBER,
        },
        {"dead_end_reasons": STRINGS, **_GROUPS_OPTIONAL, "written": STRING},
    ),
)

#: The JSON Schema of `PlansReport.as_dict` (``hyperarc plans --json``).
PLANS_SCHEMA = document(
    "hyperarc plans",
    obj(
        {
            "solution_trees": COUNT,
            "shown": COUNT,
            "plans": array(
                obj(
                    {"tree": STRING},
                    {"permanent_joints": STRINGS, "sequences": array(STRINGS)},
                )
            ),
        },
        {"no_plan_reason": STRING, "no_plan_reasons": STRINGS, **_GROUPS_OPTIONAL},
    ),
)

#: The JSON Schema of `ExplainReport.as_dict` (``hyperarc explain --json``).
EXPLAIN_SCHEMA = document(
    "hyperarc explain",
    obj(
        {
            "node": STRING,
            "parts": STRINGS,
            "candidates": COUNT,
            "examined": COUNT,
            "counts": {"type": "object", "additionalProperties": COUNT},
            "summary": STRING,
            "shown": COUNT,
            "splits": array(
                obj(
                    {
                        "task": STRING,
                        "base": STRING,
                        "moving": STRING,
                        "verdict": STRING,
                        "reason": STRING,
                        "directions": STRINGS,
                    }
                )
            ),
        }
    ),
)

__all__ = [
    "EXPLAIN_SCHEMA",
    "GRAPH_SCHEMA",
    "PLANS_SCHEMA",
    "ExplainReport",
    "GraphReport",
    "PlansReport",
    "explain_report",
    "graph_report",
    "plans_report",
]
