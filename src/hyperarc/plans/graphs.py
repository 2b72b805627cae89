"""The AND/OR graph a plan search uses: the product's checkers plus the caller's and, with
`reversible_only`, the seed's reversible operations only.

Light to import (no search code), so `graph` and `plans` build their graph without loading
the best-plan searches (start-up, tests/test_startup.py).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence

from hyperarc.andor import AndOrGraph, generate
from hyperarc.errors import check_type
from hyperarc.feasibility.checkers import AttachmentCheck, SplitChecker
from hyperarc.model.assembly import Assembly

__all__ = ["plan_checkers", "plan_graph"]


def plan_checkers(
    checkers: Sequence[SplitChecker] | None = None, *, reversible_only: bool = False
) -> tuple[SplitChecker, ...]:
    """The checkers a plan search adds to the product's defaults: `checkers`, and with
    `reversible_only` the seed's graph of reversible operations (section II: the backward
    search "corresponds ... to the problem of disassembling the product using reversible
    operations"), i.e. no split that cuts a permanent joint (`AttachmentCheck(cut_permanent=
    False)`). A glued product then has no plan; by default the operation that makes the joint
    is kept (and marked), so it plans.

    Parameters
    ----------
    checkers : sequence of SplitChecker, optional
        Preconditions added to the product's own.
    reversible_only : bool, optional
        Also refuse every split that cuts a permanent joint.

    Returns
    -------
    tuple of SplitChecker
        The checkers to add (empty: the defaults alone).

    Examples
    --------
    >>> [c.name for c in plan_checkers(reversible_only=True)]
    ['attachments']
    """
    check_type(checkers, (Iterable, type(None)), "checkers")
    check_type(reversible_only, bool, "reversible_only")
    extra = (AttachmentCheck(cut_permanent=False),) if reversible_only else ()
    return (*tuple(checkers or ()), *extra)


def plan_graph(
    assembly: Assembly,
    *,
    checkers: Sequence[SplitChecker] | None = None,
    reversible_only: bool = False,
    max_nodes: int | None = None,
    progress: Callable[[int, int, int], None] | None = None,
    reach: int | None = None,
) -> AndOrGraph:
    """The complete AND/OR graph the plan searches use (`plan_checkers`).

    Parameters
    ----------
    assembly : Assembly
        The product.
    checkers : sequence of SplitChecker, optional
        Preconditions added to the product's own.
    reversible_only : bool, optional
        Only reversible operations (no split cuts a permanent joint).
    max_nodes : int, optional
        Stop with `LimitExceeded` past this many nodes.
    progress : callable, optional
        ``progress(nodes expanded, nodes found, hyperarcs)`` as `hyperarc.generate` calls it.
    reach : int, optional
        Stop with `hyperarc.andor.generate.PastReach` once the graph is estimated past this
        many nodes (`hyperarc.generate`'s `reach`).

    Returns
    -------
    AndOrGraph
        The graph.

    Examples
    --------
    A tile glued to its base: the one operation makes the joint, so the graph of reversible
    operations has none and the product no plan:

    >>> from hyperarc.readwrite import assembly_from_document
    >>> tile = assembly_from_document({
    ...     "parts": ["T", "B"],
    ...     "contacts": [{"parts": ["T", "B"], "free": ["+z"]}],
    ...     "attachments": [{"parts": ["T", "B"], "kind": "glue", "releasable": False}],
    ... })
    >>> plan_graph(tile).n_hyperarcs, plan_graph(tile, reversible_only=True).n_hyperarcs
    (1, 0)
    """
    extra = plan_checkers(checkers, reversible_only=reversible_only)
    return generate(assembly, extra or None, max_nodes=max_nodes, progress=progress, reach=reach)
