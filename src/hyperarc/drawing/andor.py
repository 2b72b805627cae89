"""Pictures of AND/OR graphs in the manner of the seed's Figs. 1 and 4, through Graphviz.

A box per subassembly labelled by its parts, the product on top and one rank per
subassembly size; each hyperarc is a 2-connector drawn as a stem from its parent to a small
junction dot, from which the two arrows to its successors leave together. The styled DOT
text comes from `hyperarc.drawing.andor_dot`, which also writes it for ``--out graph.dot``,
so a graph too large to draw here can be exported and rendered by hand with the same look.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import graphviz

from hyperarc.andor.graph import AndOrGraph
from hyperarc.drawing.andor_dot import dot_text
from hyperarc.errors import HyperarcError, InputError, MissingTool
from hyperarc.plans.trees import SolutionTree
from hyperarc.readwrite.output import write_with

DRAWING_FORMATS = {".svg": "svg", ".png": "png", ".pdf": "pdf"}

# Resolution of PNG pictures (SVG and PDF are vector formats and ignore it).
PNG_DPI = "150"

# Above this many hyperarcs, dot's crossing minimisation and x-placement dominate (minutes
# for a thousand hyperarcs: the arrows to small subassemblies span many ranks); a coarser
# layout keeps it to seconds (chain of 16 discs, 680 hyperarcs: 25 s -> 7 s on 2 cores).
FAST_LAYOUT_ARCS = 300
FAST_LAYOUT = {"nslimit": "0.5", "nslimit1": "0.5", "mclimit": "0.1"}

MISSING_DOT = (
    "the Graphviz 'dot' program is not installed; install the Debian package graphviz "
    "(scripts/setup.sh does)"
)


def draw_graph(
    graph: AndOrGraph,
    path: str | os.PathLike[str],
    *,
    highlight: SolutionTree | None = None,
    max_nodes: int = 400,
    max_hyperarcs: int = 1000,
) -> None:
    """Draw `graph` to `path` (.svg, .png or .pdf by suffix) with Graphviz ``dot``.

    `highlight` draws the hyperarcs of one solution tree, and the nodes they join, in bold
    colour. Raises `InputError` for another suffix or a graph of more than `max_nodes`
    nodes or `max_hyperarcs` hyperarcs (beyond that dot takes minutes and the picture is
    unreadable), and `MissingTool` when ``dot`` is not installed. The file appears only once
    complete.
    """
    fmt = DRAWING_FORMATS.get(Path(path).suffix.lower())
    if fmt is None:
        raise InputError(str(path), None, "expected a .svg, .png or .pdf file name")
    if graph.n_nodes > max_nodes or graph.n_hyperarcs > max_hyperarcs:
        raise InputError(
            str(path),
            None,
            f"the AND/OR graph has {graph.n_nodes} nodes and {graph.n_hyperarcs} hyperarcs, "
            f"too large to draw (at most {max_nodes} nodes and {max_hyperarcs} hyperarcs); "
            "export it as Graphviz text with `hyperarc graph FILE --out x.dot` instead",
        )
    if shutil.which("dot") is None:
        raise MissingTool(MISSING_DOT)

    arcs = tuple(_tree_arcs(graph, highlight)) if highlight is not None else ()
    extra = {"dpi": PNG_DPI} if fmt == "png" else {}
    if graph.n_hyperarcs > FAST_LAYOUT_ARCS:
        extra.update(FAST_LAYOUT)
    source = graphviz.Source(dot_text(graph, highlight_arcs=arcs, graph_attributes=extra))
    try:
        picture = source.pipe(format=fmt, engine="dot")
    except graphviz.ExecutableNotFound as exc:
        raise MissingTool(MISSING_DOT) from exc
    except (graphviz.CalledProcessError, subprocess.CalledProcessError) as exc:
        detail = (exc.stderr or b"").decode("utf-8", "replace").strip().splitlines()
        reason = detail[-1] if detail else f"exit status {exc.returncode}"
        raise HyperarcError(f"{path}: Graphviz 'dot' failed: {reason}") from exc
    write_with(path, lambda tmp: tmp.write_bytes(picture))


def _tree_arcs(graph: AndOrGraph, tree: SolutionTree) -> list[int]:
    """The tree's hyperarc indices, checked to belong to `graph`."""
    arcs = list(tree.arcs())
    for arc in arcs:
        if not 0 <= arc < graph.n_hyperarcs:
            raise InputError(None, None, f"hyperarc {arc} of the solution tree is not in the graph")
    return arcs


__all__ = ["DRAWING_FORMATS", "draw_graph"]
