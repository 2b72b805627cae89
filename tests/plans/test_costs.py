"""The shared cost model: vectorised weights equal the scalar formulas, bounds are admissible,
the registry and the weights file behave as documented."""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from unittest import mock

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from tests.andor.strategies import AXES, assembly_documents
from tests.plans.oracle import op_weight

from hyperarc.andor import generate
from hyperarc.errors import InputError
from hyperarc.plans.best import best_plan
from hyperarc.plans.costs import (
    COSTS,
    ChecksSplits,
    Complexity,
    DeviceAccuracy,
    Operations,
    PlanCost,
    check_accuracy,
    huffman_excess,
    register_cost,
    resolve_cost,
)
from hyperarc.readwrite import assembly_from_document, read_product
from hyperarc.readwrite.weights_file import read_task_weights

ROOT = Path(__file__).resolve().parents[2]
SATELLITE = ROOT / "examples" / "satellite.yaml"
COSTS_MODULE = "hyperarc.plans.costs"


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(assembly_documents(max_parts=6))
def test_vectorised_weights_equal_the_scalar_formulas(document: dict) -> None:
    graph = generate(assembly_from_document(document))
    for name in COSTS:
        weights = COSTS[name]().arc_weights(graph)
        expected = [op_weight(graph, a, name) for a in range(graph.n_hyperarcs)]
        assert np.allclose(weights, expected), name


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(assembly_documents(max_parts=6))
def test_lower_bounds_never_exceed_the_best_plan(document: dict) -> None:
    graph = generate(assembly_from_document(document))
    for name in COSTS:
        cost = COSTS[name]()
        bound = cost.lower_bound(graph.assembly, graph.node_masks)
        plan = best_plan(graph, cost)
        if plan is None:
            continue
        assert bound[0] <= plan.cost + 1e-9
        if cost.exact_bound:
            assert bound[0] == pytest.approx(plan.cost)


def test_operations_bound_is_size_minus_one() -> None:
    graph = generate(read_product(SATELLITE))
    sizes = graph.node_sizes
    assert (
        Operations().lower_bound(graph.assembly, graph.node_masks).tolist() == (sizes - 1).tolist()
    )


def test_registry_takes_a_users_cost_and_settings() -> None:
    class Doubled(Operations):
        def split_weights(self, assembly, batch):
            return 2 * super().split_weights(assembly, batch)

    register_cost("doubled", Doubled)
    try:
        graph = generate(read_product(SATELLITE))
        plan = best_plan(graph, resolve_cost("doubled"))
        assert plan is not None and plan.cost == 8.0
    finally:
        del COSTS["doubled"]
    tuned = resolve_cost("complexity:contact=2,direction_change=0")
    assert isinstance(tuned, Complexity) and tuned.contact == 2 and tuned.direction_change == 0
    with pytest.raises(InputError, match="unknown weight 'foo'"):
        resolve_cost("complexity:foo=1")
    with pytest.raises(InputError, match="unknown cost"):
        resolve_cost("cheapest")
    with pytest.raises(InputError, match=r"missing/w\.yaml: weights file not found"):
        resolve_cost("missing/w.yaml", read_product(SATELLITE))


@dataclass(frozen=True)
class _Sloppy(Operations):
    """A user's cost whose operations cost the device's accuracy: it declares
    `DeviceAccuracy` (an `accuracy` and `with_accuracy`), nothing else."""

    name: str = "sloppy"
    accuracy: float = 1.0

    def split_weights(self, assembly, batch):
        return self.accuracy * super().split_weights(assembly, batch)

    def with_accuracy(self, accuracy: float) -> _Sloppy:
        return replace(self, accuracy=accuracy)


@dataclass(frozen=True)
class _Fielded(Operations):
    """A dataclass field named accuracy without the declaration: no device accuracy."""

    accuracy: float = 1.0


def test_a_users_cost_takes_a_device_accuracy_by_declaring_it() -> None:
    assert isinstance(_Sloppy(), DeviceAccuracy) and isinstance(_Sloppy(), PlanCost)
    graph = generate(read_product(SATELLITE))
    assert resolve_cost(_Sloppy(), accuracy=0.5).accuracy == 0.5
    register_cost("sloppy", _Sloppy)
    try:
        plan = best_plan(graph, resolve_cost("sloppy", accuracy=2.0))
        assert plan is not None and plan.cost == 8.0  # 4 operations at 2 each
        with pytest.raises(InputError, match="given twice"):
            check_accuracy("sloppy:accuracy=3", 2.0)
    finally:
        del COSTS["sloppy"]
    # The field alone is no declaration: the accuracy is refused, never silently dropped.
    assert not isinstance(_Fielded(), DeviceAccuracy)
    with pytest.raises(InputError, match="the cost 'operations' has no device accuracy"):
        check_accuracy(_Fielded(), 0.1)


class _Naming(Operations):
    """A user's cost that names one split, FPMAB|`side`, and checks it (`ChecksSplits`)."""

    def __init__(self, side: int) -> None:
        object.__setattr__(self, "side", side)

    def check_against(self, graph) -> None:
        if not graph.has_split(0b11111, self.side):
            raise InputError("mine.txt", "FPMAB|?", "no such split")


@pytest.mark.parametrize("search", ["dp", "aostar"])
def test_a_users_cost_checks_the_splits_it_names_before_every_search(search: str) -> None:
    from hyperarc.plans.select import select_plans
    from hyperarc.repair.plan import repair_report

    assembly = read_product(SATELLITE)
    assert isinstance(_Naming(0b01000), ChecksSplits)
    # FPMAB|A is a split (A = 0b01000): the search runs; FPMAB|F is none: a one-line error.
    found = select_plans(assembly, _Naming(0b01000), search=search)
    assert found.plans and found.plans[0].cost == 4.0
    with pytest.raises(InputError, match=r"mine\.txt: FPMAB\|\?: no such split"):
        select_plans(assembly, _Naming(0b00001), search=search)
    with pytest.raises(InputError, match="no such split"):
        repair_report(assembly, "A", cost=_Naming(0b00001))


def test_built_in_costs_declare_their_capabilities() -> None:
    """Only entropy takes a device accuracy; every built-in has the split check (a no-op
    but for a weights file's tasks)."""
    with_accuracy = {
        name for name, factory in COSTS.items() if isinstance(factory(), DeviceAccuracy)
    }
    assert with_accuracy == {"entropy"}
    graph = generate(read_product(SATELLITE))
    for factory in COSTS.values():
        cost = factory()
        assert isinstance(cost, ChecksSplits)
        assert cost.check_against(graph) is None


def test_weights_file_sides_in_any_order(tmp_path: Path) -> None:
    assembly = read_product(SATELLITE)
    graph = generate(assembly)
    path = tmp_path / "w.yaml"
    path.write_text("'A|B+M+P+F': 5\nF|P: 0\n")
    cost = read_task_weights(assembly, path)
    cost.check_against(graph)
    weights = dict(
        zip(
            [
                f"{graph.node_name(int(b))}|{graph.node_name(int(m))}"
                for b, m in zip(graph.arc_base, graph.arc_moving, strict=True)
            ],
            cost.arc_weights(graph).tolist(),
            strict=True,
        )
    )
    assert weights["FPMB|A"] == 5 and weights["F|P"] == 0
    assert all(w == 1 for t, w in weights.items() if t not in {"FPMB|A", "F|P"})


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("FP|MAB: 2\n", "no hyperarc"),
        ("F|Q: 2\n", "unknown part"),
        ("F|P: -1\n", ">= 0"),
        ("F|P: x\n", "expected a number"),
        ("FP: 1\n", "two sides"),
        ("F|F: 1\n", "without common parts"),
    ],
)
def test_weights_file_errors_name_the_task(tmp_path: Path, text: str, message: str) -> None:
    assembly = read_product(SATELLITE)
    path = tmp_path / "w.yaml"
    path.write_text(text)
    with pytest.raises(InputError, match=message) as info:
        read_task_weights(assembly, path).check_against(generate(assembly))
    assert str(path) in str(info.value)


@pytest.mark.parametrize("value", ["-1", "inf", "nan", "1e308", "2e6"])
@pytest.mark.parametrize("weight", ["operation", "contact", "direction_change"])
def test_complexity_weights_out_of_range_name_the_weight(weight: str, value: str) -> None:
    with pytest.raises(InputError) as info:
        resolve_cost(f"complexity:{weight}={value}")
    message = str(info.value)
    assert message.startswith(f"cost: complexity weight '{weight}': expected a finite number")
    assert ">= 0 and <= 1000000," in message and "\n" not in message


def test_cost_constructors_check_their_weights() -> None:
    for bad in (float("inf"), float("nan"), -0.5, 1e7, 10**400):
        with pytest.raises(ValueError, match=r"^contact: expected a finite number >= 0"):
            Complexity(contact=bad)
    with pytest.raises(ValueError, match=r"^direction_change: expected a number"):
        Operations(direction_change="1")  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"^contact: expected a number, got '1'"):
        Complexity(contact="1")  # type: ignore[arg-type]
    assert Complexity(contact=1e6).contact == 1e6 and Complexity(contact=0).contact == 0


def test_cli_cost_weight_out_of_range_is_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    from tests.cli_run import run

    code, out, err = run(["best", str(SATELLITE), "--cost", "complexity:contact=1e308"], capsys)
    assert code == 2 and out == ""
    assert err == (
        "hyperarc: error: --cost: complexity weight 'contact': expected a finite number >= 0 "
        "and <= 1000000, got 1e+308\n"
    )


def test_weights_file_weight_above_the_bound(tmp_path: Path) -> None:
    path = tmp_path / "w.yaml"
    path.write_text("F|P: 1.0e+300\n")
    expected = r"w\.yaml: F\|P: expected a finite number >= 0 and <= 1000000,"
    with pytest.raises(InputError, match=expected):
        read_task_weights(read_product(SATELLITE), path)


def test_complexity_terms_tell_the_satellite_plans_apart_and_add_up() -> None:
    """Seed Fig. 3's four plans: carrying PM (F|PM) as a subassembly costs the handling
    term, so the plans that lift M off FP come first; the terms add up to each cost."""
    from hyperarc.plans.best import best_plans, operation_rows, plan_terms

    graph = generate(read_product(SATELLITE))
    cost = resolve_cost("complexity")
    plans = best_plans(graph, cost, 4)
    costs = [p.cost for p in plans]
    assert costs[0] == pytest.approx(costs[1]) and costs[2] == pytest.approx(costs[3])
    assert costs[2] - costs[0] == pytest.approx(0.25)  # one part more carried, once
    for plan in plans:
        terms = plan_terms(graph.assembly, cost, plan)
        assert sum(terms.values()) == pytest.approx(plan.cost)
        assert terms["direction_change"] == pytest.approx(1.0)  # two turns at 0.5
        rows = operation_rows(graph.assembly, plan, cost)
        for row, op in zip(rows, plan.root.operations(), strict=True):
            assert sum(row["terms"].values()) == pytest.approx(op.weight)
    carried = [plan_terms(graph.assembly, cost, p)["handling"] for p in plans]
    assert carried == [0.0, 0.0, 0.25, 0.25]
    # Without the handling term the four tie again, as in session 3.
    flat = best_plans(graph, resolve_cost("complexity:handling=0"), 4)
    assert len({round(p.cost, 9) for p in flat}) == 1


def test_help_texts_name_the_registrys_built_in_costs() -> None:
    from hyperarc.plans.cost_names import BUILT_IN_COSTS, cost_help

    # The help's list is the registry's built-ins, in the registry's order: a built-in
    # added to one and not the other fails here.
    # (The built-ins are the factories the costs module defines; tests register others.)
    built_in = [name for name, factory in COSTS.items() if factory.__module__ == COSTS_MODULE]
    assert tuple(built_in) == BUILT_IN_COSTS
    assert all(name in cost_help() for name in BUILT_IN_COSTS)


def _huffman_by_heap(weights: list[float]) -> float:
    """Huffman's least weighted depth by the textbook heap, minus the weights' sum."""
    import heapq

    heap = list(weights)
    heapq.heapify(heap)
    total = 0.0
    while len(heap) > 1:
        merged = heapq.heappop(heap) + heapq.heappop(heap)
        total += merged
        heapq.heappush(heap, merged)
    return total - sum(weights) if len(weights) > 1 else 0.0


@settings(max_examples=200, deadline=None)
@given(
    st.lists(
        st.lists(st.one_of(st.none(), st.floats(0, 8, allow_nan=False)), min_size=1, max_size=9),
        min_size=1,
        max_size=6,
    )
)
def test_huffman_excess_of_every_row_at_once_equals_the_heap_one_row_at_a_time(
    rows: list[list[float | None]],
) -> None:
    width = max(len(r) for r in rows)
    padded = [r + [None] * (width - len(r)) for r in rows]
    present = np.asarray([[v is not None for v in r] for r in padded])
    weights = np.asarray([[0.0 if v is None else v for v in r] for r in padded])
    from hyperarc.plans import costs

    got = huffman_excess(weights, present)
    with mock.patch.object(costs, "HEAP_ROWS", 0):  # every row on the two queues
        queued = huffman_excess(weights, present)
    with mock.patch.object(costs, "HEAP_ROWS", len(rows)):  # every row on its own heap
        heaped = huffman_excess(weights, present)
    for k, row in enumerate(padded):
        expected = _huffman_by_heap([v for v in row if v is not None])
        assert got[k] == pytest.approx(expected, abs=1e-9)
        assert queued[k] == pytest.approx(expected, abs=1e-9)
        assert heaped[k] == pytest.approx(expected, abs=1e-9)


def test_freedom_bound_of_a_row_on_base_counts_each_part_at_every_depth_it_is_held() -> None:
    """Row-on-base 12 under freedom: without the lowest part's path the product's bound is
    Huffman's (32, well above the first split's H(S) - max term and the inner count, 11
    before it); with it, the optimum itself. No node's bound exceeds the cheapest
    disassembly of that node (DP over the complete graph)."""
    from hyperarc.plans.aostar import estimates
    from hyperarc.plans.best import Goal, _Items, cost_table
    from hyperarc.synthetic import row_on_base

    assembly = row_on_base(12)
    graph = generate(assembly)
    cost = COSTS["freedom"]()
    best = cost_table(_Items(graph, cost, Goal()))[0][:, 0]
    bound = estimates(assembly, cost, graph.node_masks)[:, 0]
    assert np.all(bound <= best)
    assert bound[0] == pytest.approx(best[0])
    with mock.patch("hyperarc.plans.costs.freedom_chain_bound", _floor_only):
        tree = estimates(assembly, cost, graph.node_masks)[:, 0]
        with mock.patch("hyperarc.plans.costs.huffman_excess", _no_excess):
            older = estimates(assembly, cost, graph.node_masks)[:, 0]
    assert tree[0] == pytest.approx(32.0) and older[0] == pytest.approx(11.0)
    # Each argument is strictly tighter than the one before on most nodes of three parts or
    # more.
    several = graph.node_sizes >= 3
    assert np.mean(tree[several] > older[several] + 1e-9) > 0.5
    assert np.mean(bound[several] > tree[several] + 1e-9) > 0.5
    assert np.all(bound >= tree) and np.all(tree >= older)


@pytest.mark.parametrize("n", [3, 4, 6, 9, 12])
def test_freedom_bound_of_a_row_on_base_product_is_its_optimum(n: int) -> None:
    from hyperarc.synthetic import row_on_base

    assembly = row_on_base(n)
    graph = generate(assembly)
    cost = COSTS["freedom"]()
    plan = best_plan(graph, cost)
    assert plan is not None
    assert cost.lower_bound(assembly, graph.node_masks)[0] == pytest.approx(plan.cost)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(assembly_documents(min_parts=3, max_parts=7))
def test_freedom_chain_bound_never_exceeds_the_cheapest_disassembly_of_any_node(
    document: dict,
) -> None:
    """The lowest part's path bound alone (no floor) against the dynamic programme's optimum
    of every node of a random product's complete graph."""
    from hyperarc.plans.best import Goal, _Items, cost_table
    from hyperarc.plans.costs import _part_freedom_terms, freedom_chain_bound

    graph = generate(assembly_from_document(document))
    a, nodes = graph.assembly, graph.node_masks
    best = cost_table(_Items(graph, COSTS["freedom"](), Goal()))[0][:, 0]
    chain = freedom_chain_bound(a, nodes, _part_freedom_terms(a, nodes), np.zeros(len(nodes)))
    assert np.all(chain <= best)
    assert np.all(chain[graph.node_sizes < 3] == 0.0)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(assembly_documents(max_parts=7))
def test_freedom_terms_on_the_hit_matrices_equal_the_look_up_tables(document: dict) -> None:
    from hyperarc.plans import costs

    graph = generate(assembly_from_document(document))
    a, nodes = graph.assembly, graph.node_masks
    dense = costs._part_freedom_terms(a, nodes)  # a small batch: on the matrices
    least = costs._least_freedom(a, nodes)
    with mock.patch.object(costs, "DENSE_PAIR_CELLS", 0):
        looped = costs._part_freedom_terms(a, nodes)
        assert np.array_equal(least, costs._least_freedom(a, nodes))  # on look-up tables
    assert np.array_equal(dense, looped)
    total = np.zeros(len(nodes))
    for i in range(a.n_parts):
        total += dense[:, i]
    assert np.array_equal(total, costs.subassembly_freedom(a, nodes))


def _floor_only(assembly, nodes: np.ndarray, terms: np.ndarray, floor: np.ndarray) -> np.ndarray:
    return floor


def _no_excess(weights: np.ndarray, present: np.ndarray) -> np.ndarray:
    return np.zeros(len(weights))


def _chain_by_hand(a_j: float, least_a: float, least_b: float, t: int) -> float:
    """`freedom_chain_bound`'s F(t), one node at a time from its docstring's recurrence."""
    from hyperarc.plans.costs import least_depths

    depths = least_depths(max(t, 1)).tolist()
    chain = [0.0] * (t + 1)
    for step in range(1, t + 1):
        chain[step] = min(
            least_b * depths[r]
            + (a_j + least_a * (step - r) if step > r else 0.0)
            + chain[step - r]
            for r in range(1, step + 1)
        )
    return chain[t]


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(assembly_documents(min_parts=3, max_parts=7))
def test_freedom_chain_bound_worked_out_per_distinct_triple_equals_it_node_by_node(
    document: dict,
) -> None:
    """The chain is computed once per distinct (a_j, A, B) and read off per node: the same
    value as the recurrence worked out for each node alone."""
    from hyperarc.model.masks import mask_ints
    from hyperarc.plans.costs import _part_freedom_terms, freedom_chain_bound

    graph = generate(assembly_from_document(document))
    a, nodes = graph.assembly, graph.node_masks
    terms = _part_freedom_terms(a, nodes)
    chain = freedom_chain_bound(a, nodes, terms, np.zeros(len(nodes)))
    for row, mask in enumerate(mask_ints(nodes)):
        parts = [i for i in range(a.n_parts) if mask >> i & 1]
        if len(parts) < 3:
            assert chain[row] == 0.0
            continue
        j, others = parts[0], parts[1:]
        rest = np.asarray([mask & ~(1 << j)], dtype=np.uint64)
        least_b = float(_part_freedom_terms(a, rest)[0, others].min())
        a_j, least_a = float(terms[row, j]), float(terms[row, others].min())
        t = len(others)
        singles = a_j * (t - 1) + least_a * t * (t - 1) / 2
        by_hand = _chain_by_hand(a_j, least_a, least_b, t) * (1.0 - 1e-12)
        # Where a simplest sequence does not beat 0 the bound is not worked out (0).
        assert chain[row] == pytest.approx(by_hand if singles > 0 and least_b > 0 else 0.0)


@pytest.mark.parametrize("build", ["row_on_base(70)", "grid(9, 9)", "star(80)"])
@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_freedom_terms_from_short_hit_lists_equal_the_word_by_word_loop(
    build: str, data: st.DataObject
) -> None:
    """Past one word of mask, products whose parts hit few others get their freedom terms
    from the hit lists: the same terms, totals and bounds as the loop over every part and
    direction on every word."""
    from hyperarc import synthetic
    from hyperarc.model.masks import as_masks
    from hyperarc.plans import costs

    assembly = eval(build, vars(synthetic))
    n = assembly.n_parts
    masks = data.draw(st.lists(st.integers(1, (1 << n) - 1), min_size=1, max_size=40))
    nodes = as_masks(masks, n)
    assert costs._sparse_hits(assembly, nodes) is not None
    listed = costs._part_freedom_terms(assembly, nodes)
    total = costs.subassembly_freedom(assembly, nodes)
    bound = costs.Freedom().lower_bound(assembly, nodes)
    with mock.patch.object(costs, "_sparse_hits", lambda assembly, nodes: None):
        assert np.array_equal(listed, costs._part_freedom_terms(assembly, nodes))
        assert np.array_equal(total, costs.subassembly_freedom(assembly, nodes))
        assert np.array_equal(bound, costs.Freedom().lower_bound(assembly, nodes))


def test_freedom_terms_of_a_product_whose_parts_hit_many_others_keep_the_word_loop() -> None:
    from hyperarc.model.masks import as_masks
    from hyperarc.plans import costs
    from hyperarc.synthetic import row_on_base, stack

    assert costs._sparse_hits(stack(70), as_masks([1], 70)) is None  # every disc hits all
    assert costs._sparse_hits(row_on_base(40), as_masks([1], 40)) is None  # one word
    hits = costs._sparse_hits(row_on_base(70), as_masks([1], 70))
    assert hits is not None  # the base hits every part, the others the base and two more
    assert all(len(hit) <= 3 for per_part in hits for hit in per_part[1:])


@st.composite
def locking_documents(draw: st.DrawFn) -> dict:
    """A random product whose contacts leave one or two directions free (pegs, caps): parts
    locked inside a subassembly are common, unlike `assembly_documents`' (where a node of
    three parts or more with a locked part and a plan hardly ever comes up)."""
    n = draw(st.integers(3, 7))
    parts = [f"p{k}" for k in range(n)]
    contacts: list[dict] = []
    for k in range(1, n):  # a tree of contacts, so the product is connected
        free = draw(st.lists(st.sampled_from(AXES), unique=True, min_size=1, max_size=2))
        contacts.append({"parts": [parts[k], parts[draw(st.integers(0, k - 1))]], "free": free})
    for _ in range(draw(st.integers(0, n))):
        i, j = draw(st.integers(0, n - 1)), draw(st.integers(0, n - 1))
        if i == j or any({parts[i], parts[j]} == set(c["parts"]) for c in contacts):
            continue
        free = draw(st.lists(st.sampled_from(AXES), unique=True, min_size=1, max_size=3))
        contacts.append({"parts": [parts[i], parts[j]], "free": free})
    stability = draw(st.sampled_from(["contacts", "none"]))
    return {"parts": parts, "contacts": contacts, "stability": stability}


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(locking_documents(), assembly_documents(min_parts=3, max_parts=7)))
def test_freedom_bound_with_the_locked_parts_never_exceeds_any_node_s_cheapest_plan(
    document: dict,
) -> None:
    """The freedom bound (its last-node term for locked parts included, alone and with
    Huffman's) at most the dynamic programme's optimum of every node of a random product's
    complete graph; the term alone counts the node's locked parts."""
    from hyperarc.plans.best import Goal, _Items, cost_table
    from hyperarc.plans.costs import Freedom, _part_freedom_terms

    graph = generate(assembly_from_document(document))
    a, nodes = graph.assembly, graph.node_masks
    cost = COSTS["freedom"]()
    best = cost_table(_Items(graph, cost, Goal()))[0][:, 0]
    assert np.all(cost.lower_bound(a, nodes) <= best)
    terms = _part_freedom_terms(a, nodes)
    sizes = graph.node_sizes
    locked = Freedom._locked_parts(a, nodes, terms, sizes)
    assert np.all(locked <= best)
    inside = ((nodes[:, None] >> np.arange(a.n_parts, dtype=np.uint64)) & np.uint64(1)) != 0
    count = (inside & (terms == 0)).sum(axis=1)
    assert np.array_equal(locked, np.where(sizes >= 3, count, 0))


def test_freedom_bound_counts_a_part_locked_between_two_others() -> None:
    """A base with part a leaving it along -z only and part b along +x only: the base is
    locked in the product (a holds it along every direction but +z, b along +z), so the
    plan pays for it at its last node (H = 1 there, whichever part leaves first). Bound 2,
    the optimum; without the locked part's term it was 1."""
    from hyperarc.plans import costs

    document = {
        "parts": ["base", "a", "b"],
        "contacts": [
            {"parts": ["a", "base"], "free": ["-z"]},
            {"parts": ["b", "base"], "free": ["+x"]},
        ],
    }
    assembly = assembly_from_document(document)
    plan = best_plan(generate(assembly), COSTS["freedom"]())
    assert plan is not None and plan.cost == pytest.approx(2.0)
    product = np.asarray([assembly.product], dtype=np.uint64)
    assert float(COSTS["freedom"]().lower_bound(assembly, product)[0]) == pytest.approx(2.0)
    none = np.zeros(1)
    with mock.patch.object(costs.Freedom, "_locked_parts", lambda *_: none):
        assert float(COSTS["freedom"]().lower_bound(assembly, product)[0]) == pytest.approx(1.0)


def test_freedom_bound_counts_the_push_device_s_locked_parts() -> None:
    """The push device (64 parts, most locked in the product: a bolt in its plate, a nut on
    its bolt): each locked part is free at its last node, so the product's bound rises
    from 21 (Huffman's and the lowest part's path) to 75; without symmetric blocking the
    term is not claimed."""
    from hyperarc.plans import costs

    assembly = read_product(ROOT / "benchmarks" / "data" / "push_device.yaml")
    product = np.asarray([assembly.product], dtype=np.uint64)
    cost = COSTS["freedom"]()
    assert float(cost.lower_bound(assembly, product)[0]) == pytest.approx(76.0)
    tables = costs._freedom_tables(assembly)
    assert tables.symmetric
    asymmetric = costs._FreedomTables(tables.some_sink, tables.apart, False)
    with mock.patch.object(costs, "_freedom_tables", lambda _: asymmetric):
        assert float(cost.lower_bound(assembly, product)[0]) == pytest.approx(21.0)
