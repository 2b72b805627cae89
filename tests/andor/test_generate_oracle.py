"""The fast generator against the brute-force reference on random small assemblies."""

from __future__ import annotations

from functools import cache

import networkx as nx
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings

from hyperarc.andor import expand, generate
from hyperarc.andor.bruteforce import brute_force_graph, cuts_permanent
from hyperarc.feasibility import AttachmentCheck, default_checkers
from hyperarc.model.assembly import popcount
from hyperarc.model.masks import mask_ints
from hyperarc.plans.counting import count_sequences, count_solution_trees
from hyperarc.readwrite import assembly_from_document
from hyperarc.synthetic import chain, stack

from .strategies import assembly_documents


def reference_counts(assembly, arcs) -> tuple[int, int]:
    """Trees and linear sequences by explicit enumeration over the brute-force hyperarcs."""
    by_parent: dict[int, list[tuple[int, int, int]]] = {}
    for parent, base, moving, _ in arcs:
        by_parent.setdefault(parent, []).append((parent, base, moving))

    @cache
    def trees(node: int) -> tuple[frozenset, ...]:
        if popcount(node) == 1:
            return (frozenset(),)
        out = []
        for arc in by_parent.get(node, []):
            for left in trees(arc[1]):
                for right in trees(arc[2]):
                    out.append(left | right | {arc})
        return tuple(out)

    all_trees = trees(assembly.product)
    sequences = 0
    for tree in all_trees:
        order = nx.DiGraph()
        order.add_nodes_from(tree)
        for a in tree:
            for b in tree:
                if b[0] in (a[1], a[2]):  # b splits a child of a: b's assembly comes first
                    order.add_edge(b, a)
        sequences += sum(1 for _ in nx.all_topological_sorts(order)) if tree else 1
    return len(all_trees), sequences


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(assembly_documents(max_parts=9))
def test_graph_equals_brute_force(document: dict) -> None:
    assembly = assembly_from_document(document)
    graph = generate(assembly)
    nodes, arcs = brute_force_graph(assembly)
    assert graph.node_set() == nodes
    assert graph.hyperarc_set() == arcs
    assert graph.n_nodes == len(nodes) and graph.n_hyperarcs == len(arcs)
    assert graph.node_mask(0) == assembly.product
    dead = {m for m in nodes if popcount(m) > 1 and not any(a[0] == m for a in arcs)}
    assert {graph.node_mask(i) for i in graph.dead_ends} == dead
    # The permanent-joint flag, against the pair-by-pair definition.
    for h in graph.hyperarcs():
        flagged = bool(graph.arc_permanent[h.index])
        assert flagged == cuts_permanent(assembly, h.base, h.moving) == h.makes_permanent_joint


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(assembly_documents(max_parts=8))
def test_reversible_only_graph_equals_brute_force(document: dict) -> None:
    """With permanent cuts rejected, the graph is the one of reversible operations only."""
    assembly = assembly_from_document(document)
    checkers = [AttachmentCheck(cut_permanent=False), *default_checkers(assembly)[1:]]
    graph = generate(assembly, checkers, replace_defaults=True)
    # Added to the defaults instead, the stricter check gives the same graph.
    assert generate(assembly, [AttachmentCheck(cut_permanent=False)]).hyperarc_set() == (
        graph.hyperarc_set()
    )
    nodes, arcs = brute_force_graph(assembly, cut_permanent=False)
    assert graph.node_set() == nodes
    assert graph.hyperarc_set() == arcs
    assert not graph.arc_permanent.any()


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(assembly_documents(max_parts=6))
def test_counts_equal_enumeration(document: dict) -> None:
    assembly = assembly_from_document(document)
    graph = generate(assembly)
    _, arcs = brute_force_graph(assembly)
    trees, sequences = reference_counts(assembly, arcs)
    assert count_solution_trees(graph) == trees
    assert count_sequences(graph) == sequences


def _catalan(k: int) -> int:
    value = 1
    for j in range(k):
        value = value * 2 * (2 * j + 1) // (j + 2)
    return value


@pytest.mark.parametrize(
    ("family", "n"), [(stack, 65), (chain, 65), (stack, 97), (chain, 130), (stack, 130)]
)
def test_past_64_parts_masks_are_words_and_counts_closed_forms(family, n: int) -> None:
    # Runs of discs are the nodes: n(n+1)/2 of them, C(n+1, 3) hyperarcs, Catalan(n-1) trees.
    graph = generate(family(n))
    assert graph.node_masks.dtype == np.uint64 and graph.node_masks.shape[1] == -(-n // 64)
    assert graph.n_nodes == n * (n + 1) // 2
    assert graph.n_hyperarcs == (n + 1) * n * (n - 1) // 6
    assert graph.node_mask(0) == (1 << n) - 1
    runs = {((1 << (j - i)) - 1) << i for i in range(n) for j in range(i + 1, n + 1)}
    assert graph.node_set() == runs
    if n <= 65:
        assert count_solution_trees(graph) == _catalan(n - 1)


def _padded(document: dict, extra: int) -> dict:
    """The same product with `extra` isolated blocks first, so its parts sit past bit 64.

    A block touches nothing and nothing hits it, so it only adds its own node and the splits
    that take it off; the padded product's graph restricted to the original parts is the
    original graph shifted by `extra` bits.
    """
    blocks = [f"pad{k}" for k in range(extra)]
    return {**document, "parts": blocks + list(document["parts"])}


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(assembly_documents(max_parts=6))
def test_products_padded_past_64_parts_equal_brute_force(document: dict) -> None:
    extra = 66
    assembly = assembly_from_document(document)
    nodes, arcs = brute_force_graph(assembly)
    padded = assembly_from_document(_padded(document, extra))
    graph = expand_all(padded, [m << extra for m in nodes])
    assert graph == {(p << extra, b << extra, m << extra, d) for p, b, m, d in arcs}


def expand_all(assembly, masks) -> set[tuple[int, int, int, int]]:
    """Every feasible split of the given nodes, as mask tuples (through `expand`)."""
    splits = expand(assembly, masks)
    parent, base, moving = (mask_ints(x) for x in (splits.parent, splits.base, splits.moving))
    return set(zip(parent, base, moving, splits.directions.tolist(), strict=True))


def test_chain_counts_are_closed_forms() -> None:
    n = 12
    graph = generate(chain(n))
    assert graph.n_nodes == n * (n + 1) // 2
    assert graph.n_hyperarcs == (n + 1) * n * (n - 1) // 6
    assert count_solution_trees(graph) == 58786  # Catalan(11)
