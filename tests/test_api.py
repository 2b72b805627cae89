"""The public API a user finds at `import hyperarc`: names, load, networkx view, CLI basics."""

from __future__ import annotations

import doctest
import importlib
import importlib.util
import inspect
import json
import pkgutil
from pathlib import Path

import networkx as nx
import pytest

import hyperarc
from hyperarc.errors import InputError

ROOT = Path(__file__).resolve().parents[1]
SATELLITE = ROOT / "examples" / "satellite.yaml"
RECTANGLE = ROOT / "examples" / "parts" / "rectangle.yaml"

ASSEMBLY_PACKAGES = [
    "hyperarc",
    "hyperarc.andor",
    "hyperarc.feasibility",
    "hyperarc.model",
    "hyperarc.plans",
    "hyperarc.readwrite",
    "hyperarc.repair",
]


@pytest.mark.parametrize("name", ASSEMBLY_PACKAGES)
def test_every_package_lists_names_that_exist(name: str) -> None:
    module = importlib.import_module(name)
    assert module.__all__, f"{name} has an empty __all__"
    missing = [n for n in module.__all__ if not hasattr(module, n)]
    assert not missing, f"{name}.__all__ names missing attributes: {missing}"


def test_public_functions_carry_examples() -> None:
    finder = doctest.DocTestFinder(recurse=False)
    without = []
    for name in hyperarc.__all__:
        value = getattr(hyperarc, name)
        if inspect.isfunction(value):
            tests = finder.find(value, name)
            if not any(t.examples for t in tests):
                without.append(name)
    assert not without, f"public functions without a >>> example: {without}"


def test_load_reads_every_kind_of_input(tmp_path: Path) -> None:
    product = hyperarc.load(SATELLITE)
    assert isinstance(product, hyperarc.Assembly) and product.n_parts == 5
    part = hyperarc.load(RECTANGLE)
    assert type(part).__name__ == "Part"
    folder = tmp_path / "blocking"
    folder.mkdir()
    for axis in "XYZ":
        graph = {"nodes": [{"id": "A"}, {"id": "B"}], "edges": []}
        (folder / f"GeomConstraints_POS_{axis}.json").write_text(json.dumps(graph))
    assert hyperarc.load(folder).parts == ("A", "B")
    with_contacts = hyperarc.load(folder, contacts=[("A", "B")])
    assert with_contacts.contact_neighbours == (0b10, 0b01)


def test_load_names_the_file_it_cannot_read(tmp_path: Path) -> None:
    odd = tmp_path / "model.xyz"  # no loader for the suffix: read as a native document
    odd.write_text("[1, 2]")
    with pytest.raises(InputError, match=r"model\.xyz: document: expected a mapping"):
        hyperarc.load(odd)
    with pytest.raises(InputError, match="no such file"):
        hyperarc.load(tmp_path / "absent.yaml")
    with pytest.raises(InputError, match="got a part file"):
        hyperarc.load_assembly(RECTANGLE)
    with pytest.raises(InputError, match=r"^contacts: only applies to a folder"):
        hyperarc.load(SATELLITE, contacts=[("F", "P")])


def test_to_networkx_keeps_names_and_hyperarcs() -> None:
    graph = hyperarc.generate(hyperarc.load(SATELLITE))
    g = hyperarc.to_networkx(graph)
    assert isinstance(g, nx.MultiDiGraph)
    assert g.number_of_nodes() == graph.n_nodes
    assert g.number_of_edges() == 2 * graph.n_hyperarcs
    assert g.nodes[0]["name"] == "FPMAB" and g.nodes[0]["parts"] == ("F", "P", "M", "A", "B")
    for arc in range(graph.n_hyperarcs):
        h = graph.hyperarc(arc)
        base = g.edges[h.parent_node, h.base_node, arc]
        moving = g.edges[h.parent_node, h.moving_node, arc]
        assert (base["role"], moving["role"]) == ("base", "moving")
        assert base["task"] == hyperarc.format_tree(graph, _one_step(graph, arc)).split()[1]
        assert base["directions"] == h.directions
    dead = {n for n, d in g.nodes(data=True) if d["dead_end"]}
    assert dead == set(graph.dead_ends.tolist())


def _one_step(graph: hyperarc.AndOrGraph, arc: int) -> hyperarc.SolutionTree:
    h = graph.hyperarc(arc)
    tips = (hyperarc.SolutionTree(h.base), hyperarc.SolutionTree(h.moving))
    return hyperarc.SolutionTree(h.parent, arc, tips)


def test_hyperarcs_give_indices_and_masks() -> None:
    graph = hyperarc.generate(hyperarc.load(SATELLITE))
    for arc in range(graph.n_hyperarcs):
        h = graph.hyperarc(arc)
        assert graph.node_mask(h.parent_node) == h.parent
        assert tuple(graph.node_mask(n) for n in h.child_nodes) == h.children
        assert h.parent_node == int(graph.arc_parent[arc])


def test_precedence_graphs_and_sequences_carry_part_names() -> None:
    graph = hyperarc.generate(hyperarc.load(SATELLITE))
    tree = next(hyperarc.solution_trees(graph))
    order = hyperarc.precedence_graph(graph, tree)
    for arc, data in order.nodes(data=True):
        assert data["task"] == graph.task_name(arc)
        assert "".join(data["base"]) + "|" + "".join(data["moving"]) == data["task"]
    named = list(hyperarc.task_sequences(graph, tree))
    indexed = list(hyperarc.linear_sequences(tree))
    assert named == [tuple(graph.task_name(a) for a in seq) for seq in indexed]


def test_the_graph_comes_first_and_a_wrong_argument_is_a_type_error_naming_it() -> None:
    from hyperarc.plans.trees import linear_sequences
    from hyperarc.synthetic import chain

    graph = hyperarc.generate(chain(3))
    tree = next(hyperarc.solution_trees(graph))
    assert set(hyperarc.precedence_graph(graph, tree)) == set(tree.arcs())
    with pytest.raises(TypeError, match=r"^graph: expected AndOrGraph, got SolutionTree$"):
        hyperarc.precedence_graph(tree, graph)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"^tree: expected SolutionTree, got str$"):
        hyperarc.precedence_graph(graph, "(d0d1d2)")  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"^tree: "):
        list(linear_sequences([1, 2]))  # type: ignore[arg-type]


PUBLIC_MODULES = sorted(
    info.name
    for info in pkgutil.walk_packages(hyperarc.__path__, prefix="hyperarc.")
    if not any(part.startswith("_") for part in info.name.split("."))
)


@pytest.mark.parametrize("name", PUBLIC_MODULES)
def test_every_public_module_says_what_it_exports(name: str) -> None:
    module = importlib.import_module(name)
    assert "__all__" in vars(module), f"{name} has no __all__"
    assert len(set(module.__all__)) == len(module.__all__), f"{name}.__all__ repeats a name"
    # A package may list its submodules (`from hyperarc.drawing import *` imports them).
    missing = [
        n
        for n in module.__all__
        if not hasattr(module, n) and importlib.util.find_spec(f"{name}.{n}") is None
    ]
    assert not missing, f"{name}.__all__ lists names it does not define: {missing}"


def test_the_module_walk_finds_the_modules() -> None:
    # The parametrised test above is only as good as the walk: it must reach nested packages.
    assert {"hyperarc.errors", "hyperarc.manipulation.fences.push", "hyperarc.cli.common"} <= set(
        PUBLIC_MODULES
    )
    assert not [m for m in PUBLIC_MODULES if m.endswith("__main__")]
