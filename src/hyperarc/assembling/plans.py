"""`hyperarc plans`, `explain`, `draw`, `best` and `replan` as one call each, taking the
product or the path the command got (read by `hyperarc.assembling.product.read_product`)."""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

from hyperarc.assembling.product import Contacts, Importing, read_product
from hyperarc.errors import check_type

if TYPE_CHECKING:
    from hyperarc.drawing.andor import GraphDrawing
    from hyperarc.model.assembly import Assembly
    from hyperarc.plans.costs import PlanCost
    from hyperarc.plans.graph_reports import ExplainReport, PlansReport
    from hyperarc.plans.select import Selection

Generation = Callable[[int, int, int], None]


def _source(source: str, product: Assembly, given: Assembly | str | os.PathLike[str]) -> str:
    """`source`, else the path the product was read from (nothing for an `Assembly`)."""
    check_type(source, str, "source")
    return source or ("" if product is given else str(given))


def product_plans(
    assembly: Assembly | str | os.PathLike[str],
    *,
    contacts: Contacts | None = None,
    importing: Importing | None = None,
    source: str = "",
    limit: int = 10,
    sequences: int = 0,
    max_nodes: int | None = None,
    reversible_only: bool = False,
    progress: Generation | None = None,
) -> PlansReport:
    """`hyperarc plans` as one call: read the product, then list its first `limit` solution
    trees in the seed's list syntax (`hyperarc.plans.graph_reports.plans_report`; seed
    section II).

    Parameters
    ----------
    assembly : Assembly or str or PathLike
        The product, or its file or folder (read by `hyperarc.inputs.load_assembly`).
    contacts : str, PathLike or sequence of (str, str), optional
        For a folder of blocking graphs: its contacts file, or the touching part pairs.
    importing : context manager, optional
        Entered around a CAD model's import (`hyperarc.assembling.product.Importing`).
    source : str, optional
        Names the product where it has no name (default: the path it was read from).
    limit : int, optional
        How many solution trees to list.
    sequences : int, optional
        Linear sequences listed per tree.
    max_nodes : int, optional
        Stop generating the graph beyond this many nodes (`LimitExceeded`).
    reversible_only : bool, optional
        The seed's graph of reversible operations only.
    progress : callable, optional
        Hears the graph's generation ``(expanded, found, hyperarcs)``.

    Returns
    -------
    PlansReport
        The trees and their number (``as_dict``, ``text``).

    Raises
    ------
    TypeError
        A parameter of the wrong type, named.
    InputError
        The product cannot be read.
    ParameterError
        A negative `limit` or `sequences`.

    Examples
    --------
    >>> import hyperarc
    >>> report = product_plans(hyperarc.example("satellite.yaml"), limit=1)
    >>> report.as_dict()["solution_trees"], report.as_dict()["plans"][0]["tree"][:20]
    (4, '(FPMAB FPMB|A (FPMB ')
    """
    from hyperarc.plans.graph_reports import plans_report

    product = read_product(assembly, contacts, importing)
    return plans_report(
        product,
        source=_source(source, product, assembly),
        limit=limit,
        sequences=sequences,
        max_nodes=max_nodes,
        reversible_only=reversible_only,
        progress=progress,
    )


def explain_product(
    assembly: Assembly | str | os.PathLike[str],
    node: str | None = None,
    *,
    contacts: Contacts | None = None,
    importing: Importing | None = None,
    source: str = "",
    limit: int = 50,
) -> ExplainReport:
    """`hyperarc explain` as one call: read the product, then list every candidate split of
    `node` with the first precondition that rejects it
    (`hyperarc.plans.graph_reports.explain_report`; seed section II's four preconditions).

    Parameters
    ----------
    assembly : Assembly or str or PathLike
        The product, or its file or folder (read by `hyperarc.inputs.load_assembly`).
    node : str, optional
        The subassembly, named like ``FPM`` or ``a+b``; None: the whole product.
    contacts : str, PathLike or sequence of (str, str), optional
        For a folder of blocking graphs: its contacts file, or the touching part pairs.
    importing : context manager, optional
        Entered around a CAD model's import (`hyperarc.assembling.product.Importing`).
    source : str, optional
        Names the product where it has no name (default: the path it was read from).
    limit : int, optional
        Candidate splits shown.

    Returns
    -------
    ExplainReport
        Each candidate split and the precondition that rejects it (``as_dict``, ``text``).

    Raises
    ------
    TypeError
        A parameter of the wrong type, named.
    InputError
        The product cannot be read, or `node` names no subassembly of it.

    Examples
    --------
    >>> import hyperarc
    >>> report = explain_product(hyperarc.example("satellite.yaml"), "FPM")
    >>> report.as_dict()["node"]
    'FPM'
    """
    from hyperarc.plans.graph_reports import explain_report

    product = read_product(assembly, contacts, importing)
    return explain_report(product, node, limit=limit, source=_source(source, product, assembly))


def draw_product_graph(
    assembly: Assembly | str | os.PathLike[str],
    out: str | os.PathLike[str],
    *,
    contacts: Contacts | None = None,
    importing: Importing | None = None,
    source: str = "",
    max_nodes: int | None = None,
    progress: Generation | None = None,
) -> GraphDrawing:
    """`hyperarc draw` as one call: check the picture's name, read the product, and draw its
    AND/OR graph like the seed's figures 1 and 4 (`hyperarc.drawing.andor.draw_product`).

    Parameters
    ----------
    assembly : Assembly or str or PathLike
        The product, or its file or folder (read by `hyperarc.inputs.load_assembly`).
    out : str or PathLike
        The picture (.svg, .png or .pdf), checked before the product is read.
    contacts : str, PathLike or sequence of (str, str), optional
        For a folder of blocking graphs: its contacts file, or the touching part pairs.
    importing : context manager, optional
        Entered around a CAD model's import (`hyperarc.assembling.product.Importing`).
    source : str, optional
        The product's file, for the note and the refusal (default: the path it was read
        from).
    max_nodes : int, optional
        Stop generating past this many nodes.
    progress : callable, optional
        Hears the graph's generation ``(expanded, found, hyperarcs)``.

    Returns
    -------
    GraphDrawing
        The picture's path and the graph's size.

    Raises
    ------
    TypeError
        A parameter of the wrong type, named.
    InputError
        A bad suffix, a product that cannot be read, or a graph too large to draw.

    Examples
    --------
    >>> import pathlib, tempfile, hyperarc
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "satellite.svg"
    >>> drawing = draw_product_graph(hyperarc.example("satellite.yaml"), out)
    >>> drawing.nodes, out.read_text().startswith("<?xml")
    (11, True)
    """
    from hyperarc.drawing.andor import check_drawing_path, draw_product
    from hyperarc.model.assembly import Assembly  # a light module, for the check

    check_type(assembly, (Assembly, str, os.PathLike), "assembly")  # before `out`'s check
    check_type(out, (str, os.PathLike), "out")
    check_drawing_path(out)  # before the product is read (a CAD model is imported)
    product = read_product(assembly, contacts, importing)
    return draw_product(
        product,
        out,
        source=_source(source, product, assembly),
        max_nodes=max_nodes,
        progress=progress,
    )


def best_product_plans(
    assembly: Assembly | str | os.PathLike[str],
    cost: str | PlanCost = "operations",
    *,
    contacts: Contacts | None = None,
    importing: Importing | None = None,
    k: int = 1,
    search: str = "dp",
    state: str | Sequence[str] | None = None,
    max_nodes: int | None = None,
    reversible_only: bool = False,
    progress: Generation | None = None,
    accuracy: float | None = None,
    time_limit: float | None = None,
) -> Selection:
    """`hyperarc best` (and, with `state`, `hyperarc replan`) as one call: read the product,
    then select its `k` cheapest plans under `cost` (`hyperarc.plans.select.plan_best`,
    which also takes added preconditions, ``checkers``).

    Parameters
    ----------
    assembly : Assembly or str or PathLike
        The product, or its file or folder (read by `hyperarc.inputs.load_assembly`).
    cost : str or PlanCost, optional
        The cost to minimise (default: the number of operations).
    contacts : str, PathLike or sequence of (str, str), optional
        For a folder of blocking graphs: its contacts file, or the touching part pairs.
    importing : context manager, optional
        Entered around a CAD model's import (`hyperarc.assembling.product.Importing`).
    k : int, optional
        How many of the cheapest plans.
    search : {"dp", "aostar"}, optional
        k-best over the complete graph, or AO*.
    state : str or sequence of str, optional
        Pieces on hand (``replan``); None plans from single parts.
    max_nodes : int, optional
        Stop generating the graph beyond this many nodes (`LimitExceeded`).
    reversible_only : bool, optional
        Refuse operations that cut a permanent attachment.
    progress : callable, optional
        Hears the graph's generation, or AO*'s rounds.
    accuracy : float, optional
        The positioning device's accuracy of the entropy cost.
    time_limit : float, optional
        Search aostar only: CPU seconds after which AO* returns the cheapest plan it knows
        and a proven lower bound (`Selection.optimal`, `Selection.gap`).

    Returns
    -------
    Selection
        The plans; `Selection.as_dict` is ``best --json``.

    Raises
    ------
    TypeError
        A parameter of the wrong type, named.
    InputError
        The product cannot be read; an unknown cost or search, or a bad `state`.
    LimitExceeded
        `max_nodes` stopped the graph's generation.

    Examples
    --------
    >>> import hyperarc
    >>> best = best_product_plans(hyperarc.example("satellite.yaml"), "operations")
    >>> best.as_dict()["plans"][0]["operations"]
    4
    """
    from hyperarc.plans.select import plan_best

    product = read_product(assembly, contacts, importing)
    return plan_best(
        product,
        cost,
        k=k,
        search=search,
        state=state,
        max_nodes=max_nodes,
        reversible_only=reversible_only,
        progress=progress,
        accuracy=accuracy,
        time_limit=time_limit,
    )


__all__ = ["best_product_plans", "draw_product_graph", "explain_product", "product_plans"]
