"""Replace-Part over the AND/OR graph: seed section III, Fig. 2 and Appendices I-II.

A repair "replace <part> in <product>" is a disassembly until the defective part is free, the
swap of old parts for new ones, and a reassembly of the product. Both phases are solution
trees of the product's AND/OR graph; they differ only in which nodes are terminal (the
``mode`` of the seed's Solve-Assembly):

* disassembly terminals: the nodes holding no target part, and the nodes made only of parts
  that can be replaced by new ones. The targets themselves are replaced by new parts, so they
  count as spared: "holding only the target" is the special case of "made only of spared
  parts", and scenario A of the seed ("spare M only") is ``targets={M}, spares={}``.
* reassembly terminals: the tips of the chosen disassembly tree except those holding a target
  (they are discarded), plus the single-part nodes of the spared parts (the new parts).

A complete repair sequence is a pair (disassembly tree, reassembly tree that follows it).

Permanent joints. The graph keeps the operations that make a permanent joint (weld, glue):
they are assembly operations. A disassembly never uses one, so every disassembly tip is a
union of groups of permanently joined parts, and a target is freed only together with its
whole group (`Assembly.permanently_joined`): the group must be replaced as one, with new
parts for all of it (`ReplacedTogether`). The reassembly may make such joints again (glue
the new part in).

Counting without enumerating. The reassembly terminals depend on the disassembly tree only
through its *kept tips* (the tips holding no target). A dynamic programme over the nodes in
topological order maps, at every node, each possible set of kept tips to the number of
disassembly subtrees producing it (terminal: one entry; otherwise the sum over hyperarcs of
the pairwise unions of the two children's maps, multiplicities multiplied — the kept tips of
the two children are disjoint). The number of reassembly trees is then counted once per
distinct kept set by the ordinary tree-counting recurrence with that terminal set, memoised.
Cost: O(sum over hyperarcs of |map(base)| * |map(moving)|) for the first pass and
O(k * (nodes + hyperarcs)) for the second, where k is the number of distinct kept sets at the
product. k is at most the number of disassembly trees, often far smaller (2 for the
satellite in scenario A, against 12 complete sequences; 20 for Bourjault's pen, against 5289),
but it can grow exponentially with the number of parts: a 22-part pump of the APLAN benchmark
has more than 200 000. `DEFAULT_MAX_STATES` bounds the tables and raises `LimitExceeded` past
it; the lazy enumeration never builds them and is not bounded.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from functools import cached_property, lru_cache, partial
from itertools import islice
from typing import Literal

import numpy as np

from hyperarc.andor.graph import AndOrGraph
from hyperarc.errors import (
    InputError,
    LimitExceeded,
    ParameterTypeError,
    check_callable,
    check_integer,
    check_type,
)
from hyperarc.model.assembly import Assembly, Attachment, bits
from hyperarc.model.masks import WORD_BITS, as_words, mask_ints
from hyperarc.plans.trees import SolutionTree, check_tree, solution_trees
from hyperarc.progress import StepProgress, report
from hyperarc.repair.limits import DEFAULT_MAX_STATES

PROGRESS_EVERY = 64
"""Nodes between two progress reports of a table programme (count, best): the nodes near
the product hold the most states, so a report every few nodes keeps the count moving where
the time goes (a report costs microseconds)."""

Phase = Literal["disassembly", "reassembly"]
"""The two halves of a repair: taking the product apart, and putting it back together."""
DISASSEMBLY: Phase = "disassembly"
REASSEMBLY: Phase = "reassembly"


def check_states(states: int, max_states: int | None) -> None:
    """Stop a dynamic programme whose state table outgrows `max_states`.

    Parameters
    ----------
    states : int
        The states the table holds now.
    max_states : int or None
        The limit (None: none).

    Raises
    ------
    LimitExceeded
        Past the limit, naming the ``max_states`` and ``limit`` parameters.

    Examples
    --------
    >>> check_states(5, 10)
    >>> check_states(12, 10)
    Traceback (most recent call last):
    ...
    hyperarc.errors.LimitExceeded: stopped after 10 partial states: ...
    """
    if max_states is not None and states > max_states:
        raise LimitExceeded(
            f"stopped after {max_states} partial states: the disassembly trees of this product "
            "keep too many different sets of subassemblies to count or optimise exactly "
            "(raise {max_states}, or list sequences with {limit})",
            parameters=("max_states", "limit"),
        )


# --------------------------------------------------------------------------- modes
@dataclass(frozen=True)
class Mode:
    """A type of search (the seed's ``mode``): the rule that makes a node terminal.

    In disassembly mode a node (mask) is terminal when it holds no target, or only spared
    parts. In reassembly mode the terminals are an explicit set of node masks.
    `makes_joints` false (disassembly) bars the hyperarcs that make a permanent joint: they
    cannot be undone.

    Parameters
    ----------
    name : {"disassembly", "reassembly"}
        The phase.
    targets : int, optional
        Mask of the parts to free (disassembly).
    spared : int, optional
        Mask of parts that may stay in a terminal with targets (new parts at hand).
    terminals : frozenset of int, optional
        The terminal node masks (reassembly).
    makes_joints : bool, optional
        Whether hyperarcs that make a permanent joint may be used.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> from hyperarc.repair import solve_assembly
    >>> disassembly = Mode("disassembly", problem.targets, problem.spared)
    >>> len(list(solve_assembly(problem, 0, disassembly)))
    4
    """

    name: Phase
    targets: int = 0
    spared: int = 0
    terminals: frozenset[int] | None = None
    makes_joints: bool = True

    def is_terminal(self, mask: int) -> bool:
        if self.terminals is not None:
            return mask in self.terminals
        return (mask & self.targets) == 0 or (mask & ~self.spared) == 0


def _arcs_of(graph: AndOrGraph, node: int, mode: Mode) -> Iterator[tuple[int, int, int]]:
    """The hyperarcs of `node` that `mode` may use, as ``(arc, base node, moving node)``
    Python integers (a disassembly skips those making a permanent joint).

    Made per node on demand rather than cached: graphs of millions of hyperarcs stay arrays.
    """
    lo, hi = int(graph.arc_offsets[node]), int(graph.arc_offsets[node + 1])
    arcs = zip(
        range(lo, hi),
        graph.arc_base[lo:hi].tolist(),
        graph.arc_moving[lo:hi].tolist(),
        strict=True,
    )
    if mode.makes_joints:
        return arcs
    permanent = graph.arc_permanent
    return (item for item in arcs if not permanent[item[0]])


def usable_arcs(graph: AndOrGraph, mode: Mode) -> Callable[[int], bool] | None:
    """The hyperarc test of `mode` for `solution_trees` (None: every hyperarc).

    Parameters
    ----------
    graph : AndOrGraph
        The product's graph.
    mode : Mode
        The search's mode.

    Returns
    -------
    callable or None
        ``arc -> bool``, false for a hyperarc making a permanent joint when the mode makes
        none; None when every hyperarc may be used.

    Examples
    --------
    The satellite has no permanent joint, and reassembly may make joints anyway:

    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> disassembly = Mode("disassembly", problem.targets, problem.spared)
    >>> usable_arcs(graph, disassembly) is None
    True
    """
    if mode.makes_joints:
        return None
    permanent = graph.arc_permanent
    return lambda arc: not permanent[arc]


@lru_cache(maxsize=16)
def _masks(graph: AndOrGraph) -> tuple[int, ...]:
    return tuple(mask_ints(graph.node_masks))


def _terminal_flags(graph: AndOrGraph, mode: Mode) -> np.ndarray:
    """Per node of the graph, whether `mode` stops there (bool array)."""
    masks = _masks(graph)
    return np.fromiter((mode.is_terminal(m) for m in masks), dtype=bool, count=len(masks))


def _arcs_of_nodes(graph: AndOrGraph, mode: Mode, nodes: np.ndarray) -> np.ndarray:
    """The hyperarcs of `nodes` that `mode` may use (indices, grouped by node in the order of
    `nodes`): the CSR ranges concatenated, without a loop over nodes."""
    offsets = graph.arc_offsets
    lo = offsets[nodes]
    lengths = offsets[nodes + 1] - lo
    total = int(lengths.sum())
    # Each range's first index, repeated over its length, plus the position inside it.
    starts = np.repeat(lo - (np.cumsum(lengths) - lengths), lengths)
    arcs = starts + np.arange(total, dtype=np.int64)
    if not mode.makes_joints:
        arcs = arcs[~graph.arc_permanent[arcs]]
    return arcs


def _reached(graph: AndOrGraph, mode: Mode, root: int, terminal: np.ndarray) -> np.ndarray:
    """Bool per node: visited by a search from `root` that never expands a terminal. Breadth
    first, one numpy step per level (each child has fewer parts than its parent, so there
    are at most as many levels as parts)."""
    seen = np.zeros(graph.n_nodes, dtype=bool)
    seen[root] = True
    frontier = np.array([root], dtype=np.int64)
    while frontier.size:
        arcs = _arcs_of_nodes(graph, mode, frontier[~terminal[frontier]])
        # Flags, not np.unique: the children repeat, and a pass over the nodes costs less.
        children = np.zeros(graph.n_nodes, dtype=bool)
        children[graph.arc_base[arcs]] = True
        children[graph.arc_moving[arcs]] = True
        children &= ~seen
        frontier = np.flatnonzero(children)
        seen |= children
    return seen


def reachable_nodes(graph: AndOrGraph, mode: Mode, root: int = 0) -> list[int]:
    """Nodes a search from `root` can visit: it never expands a terminal. Sorted by index.

    Parameters
    ----------
    graph : AndOrGraph
        The product's graph.
    mode : Mode
        The search's mode (its terminals).
    root : int, optional
        The node the search starts from (0: the product).

    Returns
    -------
    list of int
        Node indices.

    Examples
    --------
    Replacing the box M: from the product every node can be reached; FP holds no M, so a
    search from it stops at once:

    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> disassembly = Mode("disassembly", problem.targets, problem.spared)
    >>> len(reachable_nodes(graph, disassembly))
    11
    >>> fp = graph.node_index(0b00011)
    >>> [graph.node_name(n) for n in reachable_nodes(graph, disassembly, root=fp)]
    ['FP']
    """
    return np.flatnonzero(_reached(graph, mode, root, _terminal_flags(graph, mode))).tolist()


# --------------------------------------------------------------------------- problem
@dataclass(frozen=True, eq=False)
class RepairProblem:
    """Replace the `targets` of the graph's product, new parts being available for `spares`.

    Masks over the assembly's parts. `spared` = targets | spares (the targets are replaced by
    new parts, so a new one of each is at hand).

    Parameters
    ----------
    graph : AndOrGraph
        The product's graph of assembly plans.
    targets : int
        Mask of the parts to replace.
    spares : int, optional
        Mask of further parts new ones exist for.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> problem.targets, problem.spared, problem.replaced_together()
    (4, 4, ())
    """

    graph: AndOrGraph
    targets: int
    spares: int = 0

    @property
    def assembly(self) -> Assembly:
        return self.graph.assembly

    @property
    def spared(self) -> int:
        return self.targets | self.spares

    @cached_property
    def disassembly_mode(self) -> Mode:
        return Mode(DISASSEMBLY, self.targets, self.spared, makes_joints=False)

    def disassembly_terminals(self) -> list[int]:
        """Masks of the graph's nodes that are terminal for disassembly, in graph order."""
        mode = self.disassembly_mode
        return [m for m in _masks(self.graph) if mode.is_terminal(m)]

    def holds_target(self, mask: int) -> bool:
        return (mask & self.targets) != 0

    def kept_tips(self, disassembly: SolutionTree) -> frozenset[int]:
        """Tips of a disassembly tree that are put back: those holding no target."""
        return frozenset(t for t in disassembly.tips() if not self.holds_target(t))

    def discarded_tips(self, disassembly: SolutionTree) -> tuple[int, ...]:
        """Tips holding a target: they go away and are rebuilt from new parts."""
        return tuple(t for t in disassembly.tips() if self.holds_target(t))

    @cached_property
    def spare_singles(self) -> frozenset[int]:
        """Single-part nodes of the graph for the spared parts (the new parts)."""
        return frozenset(1 << i for i in bits(self.spared) if self.graph.has_node(1 << i))

    def reassembly_terminals(self, kept: Iterable[int]) -> frozenset[int]:
        """Reassembly terminals after a disassembly whose kept tips are `kept` (masks)."""
        return frozenset(kept) | self.spare_singles

    def reassembly_mode(self, kept: Iterable[int]) -> Mode:
        return Mode(REASSEMBLY, terminals=self.reassembly_terminals(kept))

    @cached_property
    def _graph_position(self) -> dict[int, int]:
        """Each node mask's index in the graph: reports order thousands of small sets of
        masks, and walking (and converting) every mask of the graph for each one was most
        of ``hyperarc repair``'s text."""
        return {m: k for k, m in enumerate(_masks(self.graph))}

    def in_graph_order(self, masks: Iterable[int]) -> list[int]:
        """The graph's nodes among `masks`, each once, in the graph's node order."""
        position = self._graph_position
        return sorted({m for m in masks if m in position}, key=position.__getitem__)

    def replaced_together(self) -> tuple[ReplacedTogether, ...]:
        """The groups of parts that permanent joints force to be replaced with a target.

        A disassembly never breaks a permanent joint, so a target leaves the product only
        with every part permanently joined to it; all of them are discarded and need new
        parts. One entry per group holding a target and some other part, in part order.
        """
        assembly = self.assembly
        groups: list[ReplacedTogether] = []
        left = self.targets
        while left:
            group = assembly.permanently_joined(left & -left)
            left &= ~group
            if group & (group - 1) == 0:
                continue
            joints = tuple(a for a in assembly.attachments if not a.releasable and a.mask & group)
            groups.append(ReplacedTogether(group & self.targets, group, joints))
        return tuple(groups)


@dataclass(frozen=True)
class ReplacedTogether:
    """Target parts (`targets`, a mask) that permanent `joints` bind to other parts: the whole
    group `parts` must be taken out and replaced as one.

    Parameters
    ----------
    targets : int
        Mask of the target parts in the group.
    parts : int
        Mask of the whole group.
    joints : tuple of Attachment
        The permanent joints that bind it.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.readwrite import assembly_from_document
    >>> from hyperarc.repair import repair_problem
    >>> glued = assembly_from_document({"parts": ["B", "T", "C"], "contacts": [
    ...     {"parts": ["T", "B"], "free": ["+z"]}, {"parts": ["C", "B"], "free": ["+x"]}],
    ...     "attachments": [{"parts": ["T", "B"], "kind": "glue", "name": "tile glue"}]})
    >>> tile = repair_problem(hyperarc.generate(glued), "T")
    >>> [(group.parts, [j.name for j in group.joints]) for group in tile.replaced_together()]
    [(3, ['tile glue'])]
    """

    targets: int
    parts: int
    joints: tuple[Attachment, ...]

    def missing(self, spared: int) -> int:
        """Parts of the group without a new part at hand."""
        return self.parts & ~spared

    def describe(self, assembly: Assembly) -> str:
        """``M is welded permanently to P (box weld (M–P)): M, P are replaced together``."""
        targets = assembly.part_list(self.targets)
        others = assembly.part_list(self.parts & ~self.targets)
        joints = "; ".join(assembly.attachment_label(a) for a in self.joints)
        group = assembly.part_list(self.parts)
        return (
            f"{targets} is joined permanently to {others} ({joints}): a disassembly never "
            f"breaks a permanent joint, so {group} are replaced together"
        )


def _part_list(
    assembly: Assembly,
    text: str | Iterable[str],
    parameter: str,
    *,
    allow_empty: bool = False,
) -> int:
    if not isinstance(text, str | Iterable):
        raise ParameterTypeError(
            parameter, f"expected part names (str or a list of str), got {type(text).__name__}"
        )
    names = [n.strip() for n in text.split(",")] if isinstance(text, str) else list(text)
    if not names or names == [""]:
        if allow_empty:
            return 0
        raise InputError(
            None,
            None,
            "expected a comma-separated list of part names, got nothing",
            parameter=parameter,
        )
    known = ", ".join(assembly.parts[:8]) + (", ..." if assembly.n_parts > 8 else "")
    mask = 0
    for k, name in enumerate(names):
        if not name:
            raise InputError(
                None, f"item {k + 1}", "empty part name in the list", parameter=parameter
            )
        if name not in assembly.part_index:
            raise InputError(
                None,
                None,
                f"'{name}' is not a part of the product (expected one of {known})",
                parameter=parameter,
            )
        bit = 1 << assembly.part_index[name]
        if mask & bit:
            raise InputError(None, None, f"part '{name}' given twice", parameter=parameter)
        mask |= bit
    return mask


def repair_problem(
    graph: AndOrGraph,
    replace: str | Iterable[str],
    spares: str | Iterable[str] | None = None,
) -> RepairProblem:
    """Validate target and spare part names (a comma-separated string or a list of names).

    Raises `InputError` naming the parameter `replace` or `spares` for an empty list, an
    empty, unknown or repeated name (twice in one list), or targets that make up the whole
    product.

    Parameters
    ----------
    graph : AndOrGraph
        The product's graph of assembly plans.
    replace : str or iterable of str
        The parts to replace: ``"M"``, ``"A,B"`` or ``["A", "B"]``.
    spares : str or iterable of str, optional
        Parts that may be replaced too if that makes the repair possible.

    Returns
    -------
    RepairProblem
        The graph with the targets and spares as part masks.

    Raises
    ------
    TypeError
        `graph` is not an `AndOrGraph`.
    InputError
        An empty, unknown or repeated part name, or targets that make up the whole product.

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> repair_problem(graph, "M").targets == 1 << graph.assembly.part_index["M"]
    True
    """
    check_type(graph, AndOrGraph, "graph")
    assembly = graph.assembly
    targets = _part_list(assembly, replace, "replace")
    if targets == assembly.product:
        raise InputError(
            None,
            None,
            "the targets make up the whole product; expected a proper subset of its parts",
            parameter="replace",
        )
    # A target may also be listed as a spare (scenario B of the seed reads either way).
    spare_mask = 0 if spares is None else _part_list(assembly, spares, "spares")
    return RepairProblem(graph, targets, spare_mask)


# ---------------------------------------------------------------- Solve-Assembly/Task
def solve_assembly(
    problem: RepairProblem, node: int, mode: Mode, limit: int | None = None
) -> Iterator[SolutionTree]:
    """The seed's Solve-Assembly (Appendix I): solution trees from `node` (an index) whose
    tips are the terminals of `mode`, lazily; a terminal node is its own only solution.

    Parameters
    ----------
    problem : RepairProblem
        The graph and the parts to replace (`repair_problem`).
    node : int
        The node index to start from.
    mode : Mode
        Which nodes are terminals.
    limit : int, optional
        Stop after this many trees.

    Returns
    -------
    Iterator[SolutionTree]
        The trees, in graph order.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> from hyperarc.repair import Mode
    >>> len(list(solve_assembly(problem, 0, Mode("disassembly", problem.targets, problem.spared))))
    4
    """
    check_type(problem, RepairProblem, "problem")
    check_type(mode, Mode, "mode")
    graph = problem.graph
    masks = _masks(graph)
    return solution_trees(
        graph,
        node,
        terminal=lambda n: mode.is_terminal(masks[n]),
        limit=limit,
        usable=usable_arcs(graph, mode),
    )


def solve_task(problem: RepairProblem, arc: int, mode: Mode) -> Iterator[SolutionTree]:
    """The seed's Solve-Task (Appendix II): the solutions through hyperarc `arc` — the product
    of the solutions of its two successor nodes (nothing if either has none).

    Parameters
    ----------
    problem : RepairProblem
        The graph and the parts to replace (`repair_problem`).
    arc : int
        The hyperarc index.
    mode : Mode
        Which nodes are terminals.

    Returns
    -------
    Iterator[SolutionTree]
        The trees through `arc`.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> from hyperarc.repair import Mode
    >>> len(list(solve_task(problem, 0, Mode("disassembly", problem.targets, problem.spared))))
    2
    """
    check_type(problem, RepairProblem, "problem")
    check_integer(arc, "arc")
    check_type(mode, Mode, "mode")
    return _solve_task(problem, arc, mode)


def _solve_task(problem: RepairProblem, arc: int, mode: Mode) -> Iterator[SolutionTree]:
    # the generator behind `solve_task`, apart so that its argument check runs at the call,
    # not at the first next()
    graph = problem.graph
    if not mode.makes_joints and graph.arc_permanent[arc]:
        return
    parent = int(graph.arc_parent[arc])
    base, moving = int(graph.arc_base[arc]), int(graph.arc_moving[arc])
    mask = graph.node_mask(parent)
    for left in solve_assembly(problem, base, mode):
        for right in solve_assembly(problem, moving, mode):
            yield SolutionTree(mask, arc, (left, right)).with_parts(graph.assembly.parts)


# ---------------------------------------------------------------- Replace-Part
@dataclass(frozen=True)
class RepairSequence:
    """One complete repair: a disassembly tree, then a reassembly tree that follows it.

    `kept` are the disassembly tips put back (masks), `reassembly_terminals` the terminal set
    the reassembly was searched with. `directions` optionally fixes the direction of each
    operation as ``((phase, arc), direction name)`` pairs (see `hyperarc.repair.costs`).

    Parameters
    ----------
    disassembly : SolutionTree
        The disassembly tree (tips: terminals).
    reassembly : SolutionTree
        The reassembly tree that follows it.
    kept : frozenset of int
        The disassembly tips put back.
    reassembly_terminals : frozenset of int
        The terminal set the reassembly was searched with.
    directions : tuple, optional
        Fixed directions per operation: ``((phase, arc), direction name)`` pairs.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> from hyperarc.repair import replace_part
    >>> first = next(replace_part(problem))
    >>> sorted(first.kept), graph.assembly.node_name(4)
    ([3, 8, 16], 'M')
    """

    disassembly: SolutionTree
    reassembly: SolutionTree
    kept: frozenset[int]
    reassembly_terminals: frozenset[int]
    directions: tuple[tuple[tuple[str, int], str], ...] = ()

    @property
    def n_operations(self) -> int:
        return self.disassembly.n_operations + self.reassembly.n_operations

    def new_parts(self) -> tuple[int, ...]:
        """Tips of the reassembly that are new parts (spared singles not kept from the old)."""
        return tuple(t for t in self.reassembly.tips() if t not in self.kept)


def replace_part(
    problem: RepairProblem,
    limit: int | None = None,
    disassembly: SolutionTree | None = None,
) -> Iterator[RepairSequence]:
    """The seed's Replace-Part (Fig. 2), lazily: for each disassembly tree (in the order of
    Solve-Assembly), every reassembly tree that follows it. `limit` caps the pairs yielded;
    `disassembly` fixes the disassembly tree (see `check_disassembly`).

    Parameters
    ----------
    problem : RepairProblem
        The graph and the parts to replace (`repair_problem`).
    limit : int, optional
        Stop after this many sequences.
    disassembly : SolutionTree, optional
        Only the reassemblies after this (checked) disassembly tree.

    Returns
    -------
    Iterator[RepairSequence]
        The complete repair sequences.

    Examples
    --------
    >>> from hyperarc.andor import generate
    >>> from hyperarc.plans.trees import format_tree
    >>> from hyperarc.synthetic import chain
    >>> graph = generate(chain(3))
    >>> first = next(replace_part(repair_problem(graph, "d2")))
    >>> format_tree(graph, first.disassembly)  # d2 comes off; d0+d1 stays whole
    '(d0+d1+d2 d0+d1|d2 (d0+d1) (d2))'
    """
    check_type(problem, RepairProblem, "problem")
    if limit is not None:
        check_integer(limit, "limit")
    if disassembly is not None:
        check_tree(problem.graph, disassembly, "disassembly")
    sequences = _replace_part(problem, disassembly)
    return islice(sequences, limit) if limit is not None else sequences


def _replace_part(problem: RepairProblem, fixed: SolutionTree | None) -> Iterator[RepairSequence]:
    trees = [fixed] if fixed is not None else solve_assembly(problem, 0, problem.disassembly_mode)
    for disassembly in trees:
        kept = problem.kept_tips(disassembly)
        mode = problem.reassembly_mode(kept)
        for reassembly in solve_assembly(problem, 0, mode):
            yield RepairSequence(disassembly, reassembly, kept, mode.terminals or frozenset())


def check_disassembly(
    problem: RepairProblem, tree: SolutionTree, source: str | None = None
) -> SolutionTree:
    """Check that `tree` (e.g. read with `parse_tree`) is a disassembly tree of the problem:
    from the product, never splitting a terminal, every tip a terminal. Raises `InputError`
    naming `source` (where the tree came from) or else the parameter `tree`.

    Parameters
    ----------
    problem : RepairProblem
        The graph and the parts to replace (`repair_problem`).
    tree : SolutionTree
        The tree to check.
    source : str, optional
        Where the tree came from, for the message.

    Returns
    -------
    SolutionTree
        `tree`, when it is a disassembly tree of `problem`.

    Raises
    ------
    InputError
        It is not (the message says why).

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> from hyperarc.repair import replace_part
    >>> tree = next(replace_part(problem)).disassembly
    >>> check_disassembly(problem, tree) == tree
    True
    """
    check_type(problem, RepairProblem, "problem")
    check_type(source, (str, type(None)), "source")
    assembly, mode = problem.assembly, problem.disassembly_mode
    parameter = None if source else "tree"
    check_tree(problem.graph, tree, source or "tree")
    if tree.node != assembly.product:
        raise InputError(
            source, None, "expected a tree from the whole product", parameter=parameter
        )

    graph = problem.graph

    def walk(t: SolutionTree) -> None:
        name = assembly.node_name(t.node)
        if t.arc is not None and graph.arc_permanent[t.arc]:
            joints = "; ".join(assembly.attachment_label(a) for a in graph.hyperarc(t.arc).joints)
            raise InputError(source, name, f"this split would break the permanent joint {joints}")
        if t.arc is None and not mode.is_terminal(t.node):
            raise InputError(
                source,
                name,
                "a tip still holds a target with parts that have no spares",
                parameter=parameter,
            )
        if t.arc is not None and mode.is_terminal(t.node):
            raise InputError(
                source, name, "a disassembly stops at this terminal node", parameter=parameter
            )
        for child in t.children:
            walk(child)

    walk(tree)
    return tree


# ---------------------------------------------------------------- counting
PAIR_BATCH = 1 << 18
"""Pairs of child entries `kept_tip_table` unites in one numpy step. It bounds the step's
memory (a pair is a row of one label per part) and how far the programme runs past
`max_states` before it stops."""


def _tip_hashes(n_nodes: int) -> np.ndarray:
    """A fixed random 64-bit value per node: a kept set's hash is the sum of its tips'
    (modulo 2**64), so the hash of a union of disjoint sets is the sum of their hashes."""
    return np.random.default_rng(0x6B657074).integers(
        0, np.iinfo(np.uint64).max, size=n_nodes, dtype=np.uint64, endpoint=True
    )


_INT64_TREES = 2.0**62
"""Past this many disassembly trees at a node (a float estimate, a factor 2 below int64's
limit), its counts are Python integers."""

_PARENT_MIX = np.uint64(0x9E3779B97F4A7C15)
"""Odd multiplier mixing the parent node into a kept set's hash (a (node, set) key)."""


class _KeptTables:
    """The kept-tip tables of the nodes done so far: one segment of the arrays per node.

    A kept set is a row with one label per part: for a part of a kept tip, one more than the
    lowest part of that tip; 0 for a part of none. The tips of a set are disjoint, so the row
    is the set's exact canonical form, and the union of two sets from disjoint children is the
    elementwise maximum of their rows. `hashes` (`_tip_hashes`) group equal sets fast; the
    rows decide. `counts` are int64 while every node's number of disassembly trees fits (an
    entry, and the product of two entries, is at most that number), and Python integers in
    object arrays from the first level where one might not.
    """

    def __init__(self, n_nodes: int, n_parts: int) -> None:
        self.label = np.uint8 if n_parts < (1 << 8) else np.uint32
        self.tip_hash = _tip_hashes(n_nodes)
        self.start = np.zeros(n_nodes, dtype=np.int64)
        self.size = np.zeros(n_nodes, dtype=np.int64)
        self.trees = np.zeros(n_nodes, dtype=np.float64)  # estimates, only to pick the dtype
        self.rows = np.zeros((0, n_parts), dtype=self.label)
        self.hashes = np.zeros(0, dtype=np.uint64)
        self.counts = np.zeros(0, dtype=np.int64)
        self._added: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
        self._filled = 0

    def add(
        self, parents: np.ndarray, rows: np.ndarray, hashes: np.ndarray, counts: np.ndarray
    ) -> None:
        """Append tables: `parents` names each entry's node, a node's entries contiguous."""
        if not parents.size:
            return
        heads = np.concatenate(([0], np.flatnonzero(np.diff(parents)) + 1))
        nodes = parents[heads]
        self.start[nodes] = self._filled + heads
        self.size[nodes] = np.diff(np.append(heads, parents.size))
        self._filled += parents.size
        self._added.append((rows, hashes, counts))

    def close_level(self) -> None:
        """Make the tables added so far readable through `rows`, `hashes` and `counts`."""
        if not self._added:
            return
        counts = [self.counts, *(c for _, _, c in self._added)]
        wide = any(c.dtype == object for c in counts)
        self.rows = np.concatenate([self.rows, *(r for r, _, _ in self._added)])
        self.hashes = np.concatenate([self.hashes, *(h for _, h, _ in self._added)])
        self.counts = np.concatenate([c.astype(object) if wide else c for c in counts])
        self._added = []


Entries = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]
"""Table entries as columns: parent node, kept-set row, kept-set hash, count."""


def _merge(entries: Entries) -> Entries:
    """Equal (parent, row) entries merged, their counts summed, each group where its first
    entry was: the insertion order of a dictionary filled entry by entry.

    Equal entries have equal (parent, hash) keys, so a sort of 64-bit keys groups them (a
    sort of the rows would compare byte strings). Each entry is then compared with the first
    of its group; if two different entries ever share a key, `_merge_exactly` sorts the rows.
    """
    parents, rows, hashes, counts = entries
    keys = hashes ^ (parents.astype(np.uint64) * _PARENT_MIX)
    order = np.argsort(keys)
    sorted_keys = keys[order]
    starts = np.empty(keys.size, dtype=bool)
    starts[:1] = True
    np.not_equal(sorted_keys[1:], sorted_keys[:-1], out=starts[1:])
    heads = np.flatnonzero(starts)
    first = np.minimum.reduceat(order, heads)  # a group's first entry in input order
    head_of = np.empty_like(order)
    head_of[order] = first[np.cumsum(starts) - 1]
    if not (np.array_equal(parents, parents[head_of]) and np.array_equal(rows, rows[head_of])):
        return _merge_exactly(entries)
    by_first = np.argsort(first)
    kept = first[by_first]
    return parents[kept], rows[kept], hashes[kept], np.add.reduceat(counts[order], heads)[by_first]


def _merge_exactly(entries: Entries) -> Entries:
    """`_merge` by a sort of the (parent, row) byte strings: slower, needs no hash."""
    parents, rows, hashes, counts = entries
    as_bytes = parents.astype(np.uint32).view(np.uint8).reshape(-1, 4)
    keys = np.ascontiguousarray(np.column_stack((as_bytes, rows.view(np.uint8))))
    strings = keys.view(np.dtype((np.void, keys.shape[1]))).ravel()
    _, first, inverse = np.unique(strings, return_index=True, return_inverse=True)
    by_first = np.argsort(first)
    rank = np.empty_like(by_first)
    rank[by_first] = np.arange(by_first.size)
    group = rank[inverse.ravel()]
    order = np.argsort(group, kind="stable")
    heads = np.concatenate(([0], np.flatnonzero(np.diff(group[order])) + 1))
    kept = first[by_first]
    return parents[kept], rows[kept], hashes[kept], np.add.reduceat(counts[order], heads)


def _unite_level(
    tables: _KeptTables,
    graph: AndOrGraph,
    arcs: np.ndarray,
    states: int,
    max_states: int | None,
    listen: Callable[[], None],
) -> int:
    """Fill the tables of the nodes whose usable hyperarcs are `arcs` (grouped by node):
    per node, over its hyperarcs in order, the union of every kept set of the base with
    every kept set of the moving part, counts multiplied and summed per union. Returns the
    states counted so far (`states` plus these tables); `check_states` stops it."""
    base, moving = graph.arc_base[arcs], graph.arc_moving[arcs]
    parent = graph.arc_parent[arcs]
    np.add.at(tables.trees, parent, tables.trees[base] * tables.trees[moving])
    wide = tables.counts.dtype == object or bool(np.any(tables.trees[parent] >= _INT64_TREES))
    counts = tables.counts.astype(object) if wide else tables.counts
    right_sizes = tables.size[moving]
    pairs = tables.size[base] * right_sizes
    ends = np.cumsum(pairs)
    total = int(ends[-1]) if ends.size else 0
    pending: Entries | None = None
    for lo in range(0, total, PAIR_BATCH):
        hi = min(lo + PAIR_BATCH, total)
        pair = np.arange(lo, hi, dtype=np.int64)
        arc = np.searchsorted(ends, pair, side="right")
        local = pair - (ends[arc] - pairs[arc])
        left = tables.start[base[arc]] + local // right_sizes[arc]
        right = tables.start[moving[arc]] + local % right_sizes[arc]
        batch: Entries = (
            parent[arc],
            np.maximum(tables.rows[left], tables.rows[right]),
            tables.hashes[left] + tables.hashes[right],
            counts[left] * counts[right],
        )
        if pending is not None:
            batch = tuple(np.concatenate(pair) for pair in zip(pending, batch, strict=True))  # type: ignore[assignment]
        merged = _merge(batch)
        # A parent's groups are contiguous; the last one may go on in the next batch.
        parents = merged[0]
        cut = parents.size if hi == total else int(np.argmax(parents == parents[-1]))
        tables.add(*(column[:cut] for column in merged))
        pending = tuple(column[cut:] for column in merged)  # type: ignore[assignment]
        states += cut
        check_states(states + parents.size - cut, max_states)
        listen()
    return states


def kept_tip_table(
    problem: RepairProblem,
    max_states: int | None = DEFAULT_MAX_STATES,
    progress: StepProgress | None = None,
) -> dict[frozenset[int], int]:
    """At the product: each possible set of kept tips (masks) -> number of disassembly trees.

    The dynamic programme of the module docstring; an empty dict when no disassembly exists.
    Raises `LimitExceeded` when more than `max_states` (node, kept set) entries pile up.
    It runs a level of nodes at a time (same part count: a hyperarc's children are smaller
    than its parent), each kept set a row of per-part labels in numpy arrays; the dictionary
    it returns is the one a node-by-node loop over dictionaries builds, in the same order.

    Parameters
    ----------
    problem : RepairProblem
        The graph and the parts to replace (`repair_problem`).
    max_states : int or None, optional
        Bound of the dynamic programme's tables (`LimitExceeded` beyond).
    progress : callable, optional
        ``progress(nodes done, nodes)`` over the nodes the programme visits.

    Returns
    -------
    dict of frozenset of int to int
        Kept-tip set -> number of disassembly trees.

    Raises
    ------
    LimitExceeded
        The table passed `max_states`.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> sorted(kept_tip_table(problem).values())
    [2, 2]
    """
    check_type(problem, RepairProblem, "problem")
    if max_states is not None:
        check_integer(max_states, "max_states")
    check_callable(progress, "progress")
    graph, mode = problem.graph, problem.disassembly_mode
    terminal = _terminal_flags(graph, mode)
    reached = np.flatnonzero(_reached(graph, mode, 0, terminal))
    tables = _KeptTables(graph.n_nodes, graph.assembly.n_parts)
    states = done = 0
    report(progress, 0, reached.size)
    for level in _size_levels(graph, reached):
        ends = level[terminal[level]]
        rows = _tip_rows(graph, ends, problem.targets, tables.label)
        hashes = np.where(rows.any(axis=1), tables.tip_hash[ends], np.uint64(0))
        tables.add(ends, rows, hashes, np.ones(ends.size, dtype=np.int64))
        tables.trees[ends] = 1.0
        tables.close_level()
        arcs = _arcs_of_nodes(graph, mode, level[~terminal[level]])
        states = _unite_level(
            tables, graph, arcs, states, max_states, partial(report, progress, done, reached.size)
        )
        tables.close_level()
        done += level.size
        report(progress, done, reached.size)
    lo, n = int(tables.start[0]), int(tables.size[0])
    return {
        _kept_set(row): int(count)
        for row, count in zip(
            tables.rows[lo : lo + n].tolist(), tables.counts[lo : lo + n].tolist(), strict=True
        )
    }


def _tip_rows(graph: AndOrGraph, ends: np.ndarray, targets: int, dtype: type) -> np.ndarray:
    """The `_KeptTables` rows of terminal nodes: the node itself as the one kept tip, or the
    empty set (a zero row) when it holds a target (it is discarded)."""
    n_parts = graph.assembly.n_parts
    words = as_words(graph.node_masks[ends], n_parts)
    part = np.arange(n_parts)
    member = (words[:, part // WORD_BITS] >> (part % WORD_BITS).astype(np.uint64)) & np.uint64(1)
    member = member.astype(bool)
    member[member[:, list(bits(targets))].any(axis=1)] = False
    return (member * (np.argmax(member, axis=1) + 1)[:, None]).astype(dtype)


def _kept_set(row: list[int]) -> frozenset[int]:
    """The tips (masks) of a `_KeptTables` row: the parts sharing a label make one tip."""
    tips: dict[int, int] = defaultdict(int)
    for part, label in enumerate(row):
        if label:
            tips[label] |= 1 << part
    return frozenset(tips.values())


_COUNT_CELLS = 1 << 22
"""Cells (nodes x terminal sets, or hyperarcs x terminal sets) of one block of the
terminal-set count: about 32 MiB of numbers, wide enough that numpy's per-call cost is paid
once for many sets, small enough for graphs of millions of nodes (a block is one set there)."""

_FLOAT_EXACT = float(1 << 53)
"""Below this every integer, sum and product in float64 is exact."""

_INT_EXACT = float(1 << 60)
"""Below this (with a margin for float64 rounding of the estimate) int64 cannot overflow."""


@lru_cache(maxsize=4)
def _count_levels(graph: AndOrGraph) -> list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
    """Per size level, smallest first: the level's nodes, those with hyperarcs, their
    hyperarcs grouped by node, and each group's start (for ``np.add.reduceat``)."""
    offsets = graph.arc_offsets
    plan = []
    every = Mode(REASSEMBLY, terminals=frozenset())  # joints allowed: every hyperarc
    for level in _size_levels(graph, np.arange(graph.n_nodes, dtype=np.int64)):
        lengths = offsets[level + 1] - offsets[level]
        split = level[lengths > 0]
        arcs = _arcs_of_nodes(graph, every, split)
        starts = (np.cumsum(lengths) - lengths)[lengths > 0]
        plan.append((level, split, arcs, starts))
    return plan


def _count_block(
    graph: AndOrGraph,
    plan: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]],
    terminal: np.ndarray,
    dtype: type,
) -> tuple[np.ndarray, float]:
    """Tree counts at the product for each column of `terminal` (nodes x sets, bool), and
    the largest sum met before terminals were set to one (it bounds every product)."""
    count: np.ndarray = np.zeros(terminal.shape, dtype=dtype)
    largest = 0.0
    for level, split, arcs, starts in plan:
        if arcs.size:
            products = count[graph.arc_base[arcs]] * count[graph.arc_moving[arcs]]
            sums = np.add.reduceat(products, starts, axis=0)
            if dtype is np.float64:
                largest = max(largest, float(sums.max()))
            count[split] = sums
        # A terminal is never split (Solve-Assembly stops there): one tree, itself.
        rows = count[level]
        rows[terminal[level]] = 1
        count[level] = rows
    return count[0], largest


def count_trees_for_terminal_sets(
    graph: AndOrGraph,
    terminal_sets: Sequence[frozenset[int]],
    progress: StepProgress | None = None,
) -> list[int]:
    """`count_trees_with_terminals` for many terminal sets at once, exactly.

    One dynamic programme over the graph's size levels serves a block of sets together (a
    column per set), so numpy multiplies a hyperarc's two child counts for every set of the
    block in one step. Counts are exact: the block runs in float64, which is exact while
    every value stays below 2**53; past that it runs again in int64 (below 2**60), and past
    that in Python integers.

    Parameters
    ----------
    graph : AndOrGraph
        The graph.
    terminal_sets : list or tuple of frozenset of int
        Node masks where a tree must end, one set per count.
    progress : callable, optional
        ``progress(sets done, sets)`` after each block.

    Returns
    -------
    list of int
        The number of trees for each set, in order.

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> singles = frozenset(1 << part for part in range(5))
    >>> count_trees_for_terminal_sets(graph, [singles, frozenset({graph.assembly.product})])
    [4, 1]
    """
    check_type(graph, AndOrGraph, "graph")
    check_type(terminal_sets, (list, tuple), "terminal_sets")
    sets = list(terminal_sets)
    for k, terminals in enumerate(sets):
        check_type(terminals, (frozenset, set), f"terminal_sets[{k}]")
    check_callable(progress, "progress")
    # Distinct sets only: the same set counts the same.
    distinct = list(dict.fromkeys(frozenset(t) for t in sets))
    index = {m: k for k, m in enumerate(_masks(graph))}
    plan = _count_levels(graph)
    width = max(1, _COUNT_CELLS // max(graph.n_nodes, graph.n_hyperarcs, 1))
    counts: dict[frozenset[int], int] = {}
    report(progress, 0, len(distinct))
    for lo in range(0, len(distinct), width):
        block = distinct[lo : lo + width]
        terminal = np.zeros((graph.n_nodes, len(block)), dtype=bool)
        for column, terminals in enumerate(block):
            # A mask that is no node of the graph cannot be reached: it changes nothing.
            terminal[[index[m] for m in terminals if m in index], column] = True
        found, largest = _count_block(graph, plan, terminal, np.float64)
        if largest >= _INT_EXACT:
            found = _count_block(graph, plan, terminal, object)[0]
        elif largest >= _FLOAT_EXACT:
            found = _count_block(graph, plan, terminal, np.int64)[0]
        counts.update(zip(block, (int(c) for c in found.tolist()), strict=True))
        report(progress, lo + len(block), len(distinct))
    return [counts[frozenset(t)] for t in sets]


def count_trees_with_terminals(graph: AndOrGraph, terminals: frozenset[int]) -> int:
    """Solution trees from the product whose tips all lie in `terminals` (masks); a terminal
    is never split further (Solve-Assembly stops at it).

    Parameters
    ----------
    graph : AndOrGraph
        The graph.
    terminals : frozenset of int
        Node masks where a tree must end.

    Returns
    -------
    int
        The number of such trees.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> count_trees_with_terminals(graph, frozenset(1 << part for part in range(5)))
    4
    """
    check_type(graph, AndOrGraph, "graph")
    check_type(terminals, (frozenset, set), "terminals")
    return count_trees_for_terminal_sets(graph, [frozenset(terminals)])[0]


@dataclass(frozen=True)
class ReassemblyCase:
    """A group of disassembly trees with the same kept tips, hence the same reassemblies.

    Parameters
    ----------
    kept : tuple of int
        Masks of the disassembly's tips that are put back.
    reassembly_terminals : tuple of int
        The terminal set of the reassembly search.
    disassembly_trees : int
        Disassembly trees with these kept tips.
    reassembly_trees : int
        Reassembly trees after each of them.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> from hyperarc.repair import reassembly_cases
    >>> cases = reassembly_cases(problem)
    >>> [(case.kept, case.disassembly_trees, case.reassembly_trees) for case in cases]
    [((3, 8, 16), 2, 2), ((1, 2, 8, 16), 2, 4)]
    """

    kept: tuple[int, ...]
    reassembly_terminals: tuple[int, ...]
    disassembly_trees: int
    reassembly_trees: int

    @property
    def sequences(self) -> int:
        return self.disassembly_trees * self.reassembly_trees


def reassembly_cases(
    problem: RepairProblem,
    max_states: int | None = DEFAULT_MAX_STATES,
    progress: StepProgress | None = None,
    case_progress: StepProgress | None = None,
) -> list[ReassemblyCase]:
    """The distinct kept-tip sets at the product with their tree counts (graph order).

    Parameters
    ----------
    problem : RepairProblem
        The graph and the parts to replace (`repair_problem`).
    max_states : int or None, optional
        Bound of the dynamic programme's tables (`LimitExceeded` beyond).
    progress : callable, optional
        Hears the kept-tip programme (`kept_tip_table`), node by node.
    case_progress : callable, optional
        Hears the reassembly counts that follow, ``(cases done, cases)``
        (`count_trees_for_terminal_sets`).

    Returns
    -------
    list of ReassemblyCase
        One per distinct kept-tip set.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> len(reassembly_cases(problem))
    2
    """
    check_type(problem, RepairProblem, "problem")
    if max_states is not None:
        check_integer(max_states, "max_states")
    check_callable(progress, "progress")
    check_callable(case_progress, "case_progress")
    table = kept_tip_table(problem, max_states, progress)
    terminal_sets = [problem.reassembly_terminals(kept) for kept in table]
    # All cases in one programme: it shares the graph's walk over the cases.
    after = count_trees_for_terminal_sets(problem.graph, terminal_sets, case_progress)
    cases = [
        ReassemblyCase(
            tuple(problem.in_graph_order(kept)),
            tuple(problem.in_graph_order(terminals)),
            n_disassembly,
            n_reassembly,
        )
        for (kept, n_disassembly), terminals, n_reassembly in zip(
            table.items(), terminal_sets, after, strict=True
        )
    ]
    order = {m: k for k, m in enumerate(_masks(problem.graph))}
    cases.sort(key=lambda c: [order[m] for m in c.kept])
    return cases


def count_repair_sequences(
    problem: RepairProblem, max_states: int | None = DEFAULT_MAX_STATES
) -> int:
    """Exact number of complete repair sequences (disassembly x reassembly tree pairs).

    Parameters
    ----------
    problem : RepairProblem
        The graph and the parts to replace (`repair_problem`).
    max_states : int or None, optional
        Bound of the dynamic programme's tables (`LimitExceeded` beyond).

    Returns
    -------
    int
        Disassembly-reassembly tree pairs.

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
    >>> count_repair_sequences(problem)
    12
    """
    check_type(problem, RepairProblem, "problem")
    if max_states is not None:
        check_integer(max_states, "max_states")
    return sum(case.sequences for case in reassembly_cases(problem, max_states))


def _size_levels(graph: AndOrGraph, nodes: np.ndarray) -> list[np.ndarray]:
    """`nodes` grouped by part count, smallest first: a hyperarc's children are smaller
    than its parent, so a level only depends on the levels before it."""
    sizes = graph.node_sizes[nodes]
    order = np.argsort(sizes, kind="stable")
    ordered, sorted_sizes = nodes[order], sizes[order]
    cuts = np.flatnonzero(np.diff(sorted_sizes)) + 1
    return [level for level in np.split(ordered, cuts) if level.size]


def _solvable_flags(
    graph: AndOrGraph, mode: Mode, nodes: np.ndarray, terminal: np.ndarray
) -> np.ndarray:
    """Bool per node of the graph: among `nodes` (reachable in `mode`), whether a tree of
    `mode` solves it — a terminal, or a hyperarc whose two children are solvable. One numpy
    step per size level, smallest first."""
    solvable = np.zeros(graph.n_nodes, dtype=bool)
    for level in _size_levels(graph, nodes):
        solvable[level[terminal[level]]] = True
        arcs = _arcs_of_nodes(graph, mode, level[~terminal[level]])
        both = solvable[graph.arc_base[arcs]] & solvable[graph.arc_moving[arcs]]
        solvable[graph.arc_parent[arcs[both]]] = True
    return solvable


def _solvable(graph: AndOrGraph, mode: Mode, nodes: list[int]) -> dict[int, bool]:
    """Per node of `nodes` (reachable in `mode`, sorted), whether a tree of `mode` solves it."""
    reached = np.asarray(nodes, dtype=np.int64)
    flags = _solvable_flags(graph, mode, reached, _terminal_flags(graph, mode))
    return dict(zip(nodes, flags[reached].tolist(), strict=True))


def all_reassembly_terminals(problem: RepairProblem) -> list[int]:
    """Union of the reassembly terminal sets over all disassembly trees (graph order).

    Without the counting programme: a node is a kept tip of some disassembly tree when it is
    a terminal holding no target and the child of a node on some complete disassembly tree
    through a hyperarc whose two sides can both be completed — one top-down pass, O(graph).

    Parameters
    ----------
    problem : RepairProblem
        The graph and the parts to replace (`repair_problem`).

    Returns
    -------
    list of int
        Node masks, in graph order.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> all_reassembly_terminals(problem)
    [3, 1, 2, 4, 8, 16]
    """
    check_type(problem, RepairProblem, "problem")
    graph, mode = problem.graph, problem.disassembly_mode
    masks = _masks(graph)
    terminal = _terminal_flags(graph, mode)
    nodes = np.flatnonzero(_reached(graph, mode, 0, terminal))
    solvable = _solvable_flags(graph, mode, nodes, terminal)
    if not solvable[0]:
        return []
    # Top-down, largest level first: a node is on some complete disassembly tree when a
    # node on one splits into it through a hyperarc whose two sides are both solvable.
    on_tree = np.zeros(graph.n_nodes, dtype=bool)
    on_tree[0] = True
    for level in reversed(_size_levels(graph, nodes)):
        arcs = _arcs_of_nodes(graph, mode, level[on_tree[level] & ~terminal[level]])
        base, moving = graph.arc_base[arcs], graph.arc_moving[arcs]
        both = solvable[base] & solvable[moving]
        on_tree[base[both]] = True
        on_tree[moving[both]] = True
    tips = (masks[node] for node in np.flatnonzero(on_tree & terminal).tolist())
    kept = {mask for mask in tips if not problem.holds_target(mask)}
    return problem.in_graph_order(problem.reassembly_terminals(kept))


def why_no_repair(problem: RepairProblem) -> str:
    """Why the problem has no complete repair sequence, as a sentence a person can act on.

    In order: a permanent joint binds a target to parts without new parts; no disassembly
    frees the targets (naming the subassemblies where every disassembly gets stuck); no
    reassembly rebuilds the product after any disassembly.

    Parameters
    ----------
    problem : RepairProblem
        The graph and the parts to replace (`repair_problem`).

    Returns
    -------
    str
        One sentence.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.readwrite import assembly_from_document
    >>> from hyperarc.repair import repair_problem
    >>> glued = assembly_from_document({"parts": ["B", "T", "C"], "contacts": [
    ...     {"parts": ["T", "B"], "free": ["+z"]}, {"parts": ["C", "B"], "free": ["+x"]}],
    ...     "attachments": [{"parts": ["T", "B"], "kind": "glue", "name": "tile glue"}]})
    >>> tile = repair_problem(hyperarc.generate(glued), "T")
    >>> why_no_repair(tile)[:42]
    'T is joined permanently to B (tile glue (T'
    """
    check_type(problem, RepairProblem, "problem")
    assembly = problem.assembly
    for group in problem.replaced_together():
        missing = group.missing(problem.spared)
        if missing:
            names = assembly.part_list(missing)
            return f"{group.describe(assembly)}; new parts are needed for {names} as well"
    graph, mode = problem.graph, problem.disassembly_mode
    masks = _masks(graph)
    nodes = reachable_nodes(graph, mode)
    if not _solvable(graph, mode, nodes)[0]:
        stuck = [
            assembly.node_name(masks[n])
            for n in nodes
            if not mode.is_terminal(masks[n]) and not any(True for _ in _arcs_of(graph, n, mode))
        ]
        targets = assembly.part_list(problem.targets)
        where = (
            f"; every disassembly gets stuck at {', '.join(stuck[:8])}"
            + (f" ... ({len(stuck)} in all)" if len(stuck) > 8 else "")
            + " (no feasible split there can be undone)"
            if stuck
            else ""
        )
        return (
            f"no disassembly frees {targets}: each leaves a target with parts that have "
            f"no new parts{where}"
        )
    return "no reassembly rebuilds the product from the parts kept and the new parts"


__all__ = [
    "DISASSEMBLY",
    "REASSEMBLY",
    "Mode",
    "Phase",
    "ReassemblyCase",
    "RepairProblem",
    "RepairSequence",
    "ReplacedTogether",
    "all_reassembly_terminals",
    "check_disassembly",
    "check_states",
    "count_repair_sequences",
    "count_trees_for_terminal_sets",
    "count_trees_with_terminals",
    "kept_tip_table",
    "reachable_nodes",
    "reassembly_cases",
    "repair_problem",
    "replace_part",
    "solve_assembly",
    "solve_task",
    "usable_arcs",
    "why_no_repair",
]
