"""Frontier states against flood fills and the brute force, with and without hubs.

The reverse sweep (`unplaced_connected`) runs over the graph without its hubs (parts touching
every other part); these tests check that path against a plain connectivity test, and the
generator on products with a hub against the brute-force reference.
"""

from __future__ import annotations

from unittest.mock import patch

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hyperarc.andor import Expander, generate
from hyperarc.andor import frontier as frontier_module
from hyperarc.andor.bruteforce import brute_force_graph
from hyperarc.andor.frontier import Frontier, FrontierStates, open_slot_bits, unplaced_connected
from hyperarc.model.masks import words_of_ints
from hyperarc.readwrite import assembly_from_document
from hyperarc.synthetic import chain, grid, star

from .strategies import assembly_documents


def induces_connected(mask: int, graph: list[int]) -> bool:
    """Breadth-first search over the parts of `mask` (the empty set counts as connected)."""
    if not mask:
        return True
    reach = mask & -mask
    while True:
        grown = reach
        for p in range(len(graph)):
            if reach >> p & 1:
                grown |= graph[p] & mask
        if grown == reach:
            return reach == mask
        reach = grown


@st.composite
def graphs_with_hubs(draw, percent: int = 50) -> tuple[list[int], list[int], list[int]]:
    """(neighbours, order, nodes): a random graph (each edge with `percent` % chance), some
    parts joined to every other."""
    n = draw(st.integers(1, 10))
    graph = [0] * n
    for i in range(n):
        for j in range(i + 1, n):
            if draw(st.integers(0, 99)) < percent:
                graph[i] |= 1 << j
                graph[j] |= 1 << i
    for h in draw(st.lists(st.integers(0, n - 1), unique=True, max_size=min(n, 3))):
        for p in range(n):
            if p != h:
                graph[h] |= 1 << p
                graph[p] |= 1 << h
    order = draw(st.permutations(range(n)))
    nodes = draw(st.lists(st.integers(1, (1 << n) - 1), min_size=1, max_size=12))
    return graph, list(order), nodes


@settings(max_examples=200, deadline=None)
@given(graphs_with_hubs())
def test_unplaced_connected_equals_a_flood_fill_of_each_suffix(case) -> None:
    graph, order, nodes = case
    n = len(graph)
    states = FrontierStates(Frontier(order[::-1], graph, n))
    found = unplaced_connected(words_of_ints(nodes, 1), order, states)
    for s, node in enumerate(nodes):
        for k in range(n - 1):
            after = sum(1 << p for p in order[k + 1 :])
            assert found[s, k] == induces_connected(node & after, graph), (node, k)


@settings(max_examples=200, deadline=None)
@given(graphs_with_hubs(percent=12))
def test_unplaced_connected_of_sparse_graphs_equals_a_flood_fill(case) -> None:
    """Sparse graphs have parts whose only neighbours are hubs: a suffix holding one and
    another part is decided without the sweep (and the sweep stops once all are)."""
    graph, order, nodes = case
    n = len(graph)
    states = FrontierStates(Frontier(order[::-1], graph, n))
    found = unplaced_connected(words_of_ints(nodes, 1), order, states)
    for s, node in enumerate(nodes):
        for k in range(n - 1):
            after = sum(1 << p for p in order[k + 1 :])
            assert found[s, k] == induces_connected(node & after, graph), (node, k)


def _open_tables_one_bit_at_a_time(later: list[int], slots: list[int]) -> list:
    """The byte tables of `Frontier` computed from Python integers, bit by bit."""
    union = 0
    for mask in later:
        union |= mask
    tables = []
    for start in range(0, union.bit_length(), 8):
        if not union >> start & 255:
            continue
        table = [0] * 256
        for value in range(256):
            for b in range(8):
                if value >> b & 1:
                    for mask, slot in zip(later, slots, strict=True):
                        if mask >> (start + b) & 1:
                            table[value] |= 1 << slot
        tables.append((start // 64, start % 64, table))
    return tables


@settings(max_examples=100, deadline=None)
@given(
    st.integers(1, 200).flatmap(
        lambda n: st.tuples(
            st.just(n),
            st.lists(st.integers(0, (1 << n) - 1), min_size=1, max_size=6),
        )
    ),
    st.randoms(use_true_random=False),
)
def test_open_slot_tables_equal_a_bit_by_bit_reference(case, rnd) -> None:
    n, later = case
    slots = rnd.sample(range(62), len(later))
    words = -(-n // 64)
    tables = frontier_module._open_tables(words_of_ints(later, words), slots)
    expected = _open_tables_one_bit_at_a_time(later, slots)
    assert [(w, b, t.tolist()) for w, b, t in tables] == expected


@settings(max_examples=100, deadline=None)
@given(graphs_with_hubs(), st.randoms(use_true_random=False))
def test_moves_one_by_one_equal_moves_as_arrays(case, rnd) -> None:
    """The Python path for a handful of new moves and the array path give the same states.

    Every part of each node is placed on a random side (parts outside the node free their
    slots), once with every new move computed in Python and once with all as arrays.
    """
    graph, order, nodes = case
    n = len(graph)
    frontier = Frontier(order, graph, n)
    words = words_of_ints(nodes, 1)
    sides = np.array([[rnd.randrange(2) for _ in range(n)] for _ in nodes], dtype=np.int64)
    traces = []
    for few in (10**9, 0):
        with patch.object(frontier_module, "FEW_MOVES", few):
            states = FrontierStates(frontier)
            state = np.zeros(len(nodes), dtype=np.int32)
            trace = []
            for k, step in enumerate(frontier.steps):
                has = (words[:, 0] & step.bit) != 0
                at, rest = np.flatnonzero(has), np.flatnonzero(~has)
                opened = open_slot_bits(words[at], step)
                state[at] = states.place(k, state[at], sides[at, k], opened)
                state[rest] = states.free(k, state[rest])
                trace.append(np.concatenate([states._labels[state], states._closed[state]], 1))
                assert (states.facts_at(state) == states.facts()[state]).all()
            traces.append(np.stack(trace))
    assert (traces[0] == traces[1]).all()


@settings(max_examples=100, deadline=None)
@given(graphs_with_hubs())
def test_a_sweep_that_gave_up_answers_only_what_it_knows(case) -> None:
    """Given up at once: True exactly where the suffix holds a hub or at most one part."""
    graph, order, nodes = case
    n = len(graph)
    states = FrontierStates(Frontier(order[::-1], graph, n))
    hubs, _ = states.hubless()
    with patch.multiple(frontier_module, SWEEP_STATES=0, SWEEP_NODES_PER_STATE=10**9):
        found = unplaced_connected(words_of_ints(nodes, 1), order, states)
    for s, node in enumerate(nodes):
        for k in range(n - 1):
            suffix = node & sum(1 << p for p in order[k + 1 :])
            known = bool(suffix & hubs) or suffix.bit_count() <= 1
            assert found[s, k] == known
            assert not known or induces_connected(suffix, graph)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(assembly_documents(min_parts=3, max_parts=8))
def test_graph_equals_brute_force_when_the_reverse_sweep_gives_up(document: dict) -> None:
    """The splits the sweep would have accepted go through the flood fill instead."""
    document["stability"] = "contacts"
    document["all_in_contact"] = False
    assembly = assembly_from_document(document)
    with patch.multiple(frontier_module, SWEEP_STATES=0, SWEEP_NODES_PER_STATE=10**9):
        graph = generate(assembly)
    nodes, arcs = brute_force_graph(assembly)
    assert graph.node_set() == nodes
    assert graph.hyperarc_set() == arcs


def two_hubs(k: int):
    """Two touching hubs with k satellites each: no part touches every other one."""
    names = ["+x", "-x", "+y", "-y", "+z", "-z"]
    parts = ["A", "B"] + [f"a{i}" for i in range(k)] + [f"b{i}" for i in range(k)]
    contacts = [{"parts": ["A", "B"], "free": ["+z"]}]
    for i in range(k):
        contacts.append({"parts": [f"a{i}", "A"], "free": [names[i % 6]]})
        contacts.append({"parts": [f"b{i}", "B"], "free": [names[(i + 1) % 6]]})
    return assembly_from_document({"parts": parts, "contacts": contacts})


def sweep_gave_up(assembly) -> bool:
    """Whether the reverse sweep gave up while every node of the graph was expanded."""
    graph = generate(assembly)
    expander = Expander(assembly)
    nodes = np.array(sorted(graph.node_set()), dtype=np.uint64)
    for start in range(0, len(nodes), 2048):  # in chunks, as generate does
        expander(nodes[start : start + 2048])
    back = expander.plan.back_states
    assert back is not None
    return back.hubless()[1].gave_up


def test_the_reverse_sweep_gives_up_when_its_states_grow_with_the_nodes() -> None:
    """Two hubs' satellites stay on the reverse frontier together: about one state per
    node, so the sweep gives up; a chain's and a grid's do not."""
    assert sweep_gave_up(two_hubs(7))
    assert not sweep_gave_up(chain(30))
    assert not sweep_gave_up(grid(3, 4))
    assembly = two_hubs(3)
    with patch.object(frontier_module, "SWEEP_STATES", 4):
        assert sweep_gave_up(assembly)
        graph = generate(assembly)
    nodes, arcs = brute_force_graph(assembly)
    assert graph.node_set() == nodes and graph.hyperarc_set() == arcs


def test_hubs_are_the_parts_touching_every_other_part() -> None:
    graph = [0b1110, 0b0101, 0b0011, 0b0001]  # part 0 touches 1, 2, 3; 1 and 2 each other
    hubs, reduced = FrontierStates(Frontier([0, 1, 2, 3], graph, 4)).hubless()
    assert hubs == 0b0001
    assert reduced.frontier.neighbours == (0, 0b0100, 0b0010, 0)
    # Without hubs the sweep runs over the graph itself.
    path = [0b10, 0b101, 0b1010, 0b0100]
    states = FrontierStates(Frontier([0, 1, 2, 3], path, 4))
    assert states.hubless() == (0, states)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(assembly_documents(min_parts=3, max_parts=8), st.data())
def test_graph_of_a_product_with_a_hub_equals_brute_force(document: dict, data) -> None:
    """A part touching every other one (a base plate, a star's hub), stability by contacts."""
    parts = document["parts"]
    hub = data.draw(st.sampled_from(parts))
    touching = {frozenset(c if isinstance(c, list) else c["parts"]) for c in document["contacts"]}
    for p in parts:
        if p != hub and frozenset((p, hub)) not in touching:
            document["contacts"].append([hub, p])
    document["stability"] = "contacts"
    document["all_in_contact"] = False
    assembly = assembly_from_document(document)
    graph = generate(assembly)
    nodes, arcs = brute_force_graph(assembly)
    assert graph.node_set() == nodes
    assert graph.hyperarc_set() == arcs


def test_star_graph_equals_brute_force() -> None:
    assembly = star(7)
    graph = generate(assembly)
    nodes, arcs = brute_force_graph(assembly)
    assert graph.node_set() == nodes and graph.hyperarc_set() == arcs
