"""The AND/OR graph as a networkx graph, for users who analyse it with networkx.

A hyperarc joins one parent to two successors, which no single networkx edge can; here it
becomes two edges of a `networkx.MultiDiGraph`, parent -> base and parent -> moving, both
keyed by the hyperarc's index and carrying its attributes. This builds a Python object per
hyperarc: for graphs of millions of hyperarcs, stream them to a file instead
(`hyperarc.export.write_graph`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from hyperarc.andor.graph import AndOrGraph
from hyperarc.errors import check_type
from hyperarc.model.assembly import bits

if TYPE_CHECKING:
    import networkx as nx


def to_networkx(graph: AndOrGraph) -> nx.MultiDiGraph:
    """`graph` as a `networkx.MultiDiGraph` whose nodes are the node indices.

    Node attributes: ``name`` (``FPM``), ``parts`` (tuple of part names), ``size`` and
    ``dead_end``. Each hyperarc ``a`` is the two edges ``(parent, base, a)`` and
    ``(parent, moving, a)`` with attributes ``hyperarc`` (= a), ``role`` (``"base"`` or
    ``"moving"``), ``task`` (``base|moving``), ``directions`` (names along which the moving
    side leaves) and ``releases`` (names of the attachments undone first). Graph attributes:
    ``assembly`` (its name) and ``parts``.

    Parameters
    ----------
    graph : AndOrGraph
        The graph of assembly plans.

    Returns
    -------
    networkx.MultiDiGraph
        Two edges per hyperarc, keyed by the hyperarc's index.

    Raises
    ------
    TypeError
        `graph` is not an `AndOrGraph`.

    Examples
    --------
    >>> from hyperarc.andor import generate
    >>> from hyperarc.synthetic import chain
    >>> g = to_networkx(generate(chain(3)))
    >>> g.number_of_nodes(), g.number_of_edges() // 2
    (6, 4)
    >>> g.nodes[0]["parts"]
    ('d0', 'd1', 'd2')
    >>> sorted({(d["hyperarc"], d["task"]) for _, _, d in g.out_edges(0, data=True)})
    [(0, 'd0+d1|d2'), (1, 'd0|d1+d2')]
    """
    check_type(graph, AndOrGraph, "graph")
    import networkx as nx  # loaded on use: start-up time (issue 12)

    assembly = graph.assembly
    out: nx.MultiDiGraph[int] = nx.MultiDiGraph(assembly=assembly.name, parts=tuple(assembly.parts))
    dead = set(graph.dead_ends.tolist())
    for node, size in enumerate(graph.node_sizes.tolist()):
        mask = graph.node_mask(node)
        out.add_node(
            node,
            name=graph.node_name(node),
            parts=tuple(assembly.parts[i] for i in bits(mask)),
            size=int(size),
            dead_end=node in dead,
        )
    for arc in range(graph.n_hyperarcs):
        h = graph.hyperarc(arc)
        shared = {
            "hyperarc": arc,
            "task": graph.task_name(arc),
            "directions": h.directions,
            "releases": tuple(r.name or r.kind for r in h.releases),
        }
        out.add_edge(h.parent_node, h.base_node, key=arc, role="base", **shared)
        out.add_edge(h.parent_node, h.moving_node, key=arc, role="moving", **shared)
    return out


__all__ = ["to_networkx"]
