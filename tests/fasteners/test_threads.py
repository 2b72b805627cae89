"""Threaded attachments and unscrewing (issue 19 item 2): the thread check's rules, against
the naive generator on random assemblies, and the step text."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from tests.andor.strategies import assembly_documents

from hyperarc.andor import generate
from hyperarc.andor.bruteforce import brute_force_graph
from hyperarc.andor.explain import explain_node
from hyperarc.errors import InputError
from hyperarc.feasibility import ThreadCheck, default_checkers, unscrew_of
from hyperarc.readwrite import assembly_from_document

THROUGH = ["+z", "-z"]  # a bolt in its hole, a nut on its bolt: free along the axis only


def bolted_plate() -> dict:
    """A bolt through a plate from above (head on top), a nut under the plate on the bolt."""
    return {
        "parts": ["plate", "bolt", "nut"],
        "contacts": [
            {"parts": ["bolt", "plate"], "free": ["+z"]},
            {"parts": ["nut", "bolt"], "free": THROUGH},
            {"parts": ["nut", "plate"], "free": ["-z", "+x", "-x", "+y", "-y"]},
        ],
        "attachments": [{"parts": ["nut", "bolt"], "kind": "thread", "axis": "-z"}],
    }


def test_the_nut_comes_off_by_unscrewing_and_nothing_else() -> None:
    a = assembly_from_document(bolted_plate())
    assert [c.name for c in default_checkers(a)] == ["attachments", "stability", "threads"]
    graph = generate(a)
    top = {
        (graph.assembly.node_name(h.base), graph.assembly.node_name(h.moving), h.directions)
        for h in graph.hyperarcs()
        if h.parent == a.product
    }
    # Each threaded part turns off the other alone, along the axis: the nut down off the
    # bolt, or the bolt up out of the held nut; the plate never leaves a screwed pair.
    assert ("plate+bolt", "nut", ("-z",)) in top
    assert ("plate+nut", "bolt", ("+z",)) in top  # the bolt unscrewed out of the held nut
    assert all(moving != "plate" for _, moving, _ in top)  # plate cannot leave a threaded pair
    nut = next(h for h in graph.hyperarcs() if h.moving == a.mask(["nut"]))
    assert str(unscrew_of(a, nut.base, nut.moving, "-z")) == "unscrew nut from bolt (-z)"
    bolt = next(
        h for h in graph.hyperarcs() if h.moving == a.mask(["bolt"]) and h.parent == a.product
    )
    assert str(unscrew_of(a, bolt.base, bolt.moving, "+z")) == "unscrew bolt from nut (+z)"


def test_without_the_thread_the_bolt_slides_out_unreleased() -> None:
    doc = bolted_plate()
    doc["attachments"] = []
    a = assembly_from_document(doc)
    moves = {(h.base, h.moving) for h in generate(a).hyperarcs() if h.parent == a.product}
    assert (a.mask(["plate", "nut"]), a.mask(["bolt"])) in moves
    assert unscrew_of(a, a.mask(["plate", "nut"]), a.mask(["bolt"]), "+z") is None


def test_two_threads_are_not_unscrewed_in_one_motion() -> None:
    """A rod with a nut at each end: the rod cannot leave both nuts at once."""
    doc = {
        "parts": ["nut_1", "rod", "nut_2"],
        "contacts": [
            {"parts": ["nut_1", "rod"], "free": ["+x", "-x"]},
            {"parts": ["nut_2", "rod"], "free": ["+x", "-x"]},
        ],
        "attachments": [
            {"parts": ["nut_1", "rod"], "kind": "thread", "axis": "-x"},
            {"parts": ["nut_2", "rod"], "kind": "thread", "axis": "+x"},
        ],
        "stability": "none",
    }
    a = assembly_from_document(doc)
    arcs = {(h.base, h.moving) for h in generate(a).hyperarcs() if h.parent == a.product}
    assert (a.mask(["nut_1", "nut_2"]), a.mask(["rod"])) not in arcs
    assert (a.mask(["nut_1"]), a.mask(["rod", "nut_2"])) in arcs  # base: the lowest part
    why = ThreadCheck().why_rejected(a, a.mask(["nut_1", "nut_2"]), a.mask(["rod"]))
    assert why.startswith("releases 2 threads at once")
    explained = explain_node(a, a.product)
    verdict = next(v for v in explained.verdicts if v.moving == a.mask(["rod"]))
    assert verdict.rejected_by == "threads" and "unscrew one at a time" in verdict.reason


def test_a_thread_needs_two_parts_and_a_known_axis() -> None:
    base = {"parts": ["a", "b", "c"], "contacts": [["a", "b"]]}
    with pytest.raises(InputError, match=r"attachments\[0\].*exactly two parts"):
        assembly_from_document(
            {**base, "attachments": [{"parts": ["a", "b", "c"], "kind": "thread"}]}, source="f"
        )
    with pytest.raises(InputError, match=r"attachments\[0\]\.axis: unknown direction"):
        assembly_from_document(
            {**base, "attachments": [{"parts": ["a", "b"], "kind": "thread", "axis": "up"}]},
            source="f",
        )
    with pytest.raises(InputError, match=r"attachments\[0\]\.axis: only kind thread"):
        assembly_from_document(
            {**base, "attachments": [{"parts": ["a", "b"], "kind": "bolt", "axis": "+z"}]},
            source="f",
        )


@st.composite
def threaded_documents(draw) -> dict:
    document = draw(assembly_documents(max_parts=7))
    parts = document["parts"]
    pairs = [(i, j) for i in range(len(parts)) for j in range(len(parts)) if i != j]
    for i, j in draw(
        st.lists(st.sampled_from(pairs), unique_by=lambda p: frozenset(p), max_size=2)
    ):
        axis = draw(st.sampled_from(["+x", "-x", "+y", "-y", "+z", "-z", None]))
        entry = {"parts": [parts[i], parts[j]], "kind": "thread"}
        if axis is not None:
            entry["axis"] = axis
        document["attachments"].append(entry)
    return document


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(threaded_documents())
def test_thread_graph_equals_brute_force(document: dict) -> None:
    assembly = assembly_from_document(document)
    graph = generate(assembly)
    nodes, arcs = brute_force_graph(assembly)
    assert graph.node_set() == nodes
    assert graph.hyperarc_set() == arcs


def test_complexity_charges_unscrews_their_own_weight() -> None:
    from hyperarc.plans.costs import resolve_cost

    a = assembly_from_document(bolted_plate())
    graph = generate(a)
    base = resolve_cost("complexity").arc_weights(graph)
    heavy = resolve_cost("complexity:unscrew=5").arc_weights(graph)
    for h in graph.hyperarcs():
        turns = unscrew_of(a, h.base, h.moving, h.directions[0]) is not None
        assert heavy[h.index] - base[h.index] == pytest.approx(4.0 if turns else 0.0)


def test_repair_steps_unscrew_and_screw_back(tmp_path) -> None:
    import yaml
    from tests.cli_run import completed  # in-process: the test reads the steps printed

    path = tmp_path / "bolted.yaml"
    path.write_text(yaml.safe_dump(bolted_plate()))
    done = completed("repair", str(path), "--replace", "plate", "--best")
    assert done.returncode == 0, done.stderr
    steps = [line.strip() for line in done.stdout.splitlines() if line.strip()[:1].isdigit()]
    unscrews = [s for s in steps if "unscrew" in s]
    screws = [s for s in steps if " screw " in f" {s.split('. ', 1)[1]} "]
    # One thread: unscrewed once on the way out, screwed on again on the way back, the
    # release being that motion (no separate "release" step for it).
    assert len(unscrews) == 1 and len(screws) == 1, steps
    assert not any("release" in s for s in steps)
    turned = unscrews[0].split("unscrew ", 1)[1]  # "nut from bolt (-z)" or "bolt from nut (+z)"
    assert turned in ("nut from bolt (-z)", "bolt from nut (+z)")
    back = {"nut from bolt (-z)": "nut onto bolt (+z)", "bolt from nut (+z)": "bolt onto nut (-z)"}
    assert screws[0].endswith("screw " + back[turned])


def test_best_prints_the_unscrew_and_the_report_screws_it_on(tmp_path) -> None:
    import json

    import yaml
    from tests.cli_run import completed  # in-process: the test reads the text and the JSON

    from hyperarc.plans.trees import solution_trees
    from hyperarc.report.assembly import assembly_steps

    path = tmp_path / "bolted.yaml"
    path.write_text(yaml.safe_dump(bolted_plate()))
    run = ["best", str(path), "--cost", "complexity"]
    text = completed(*run)
    assert text.returncode == 0, text.stderr
    rows = [line for line in text.stdout.splitlines() if "unscrew " in line]
    assert len(rows) == 1 and rows[0].rstrip().endswith(("from bolt (-z)", "from nut (+z)"))
    data = json.loads(completed(*run, "--json").stdout)
    unscrews = [op["unscrew"] for op in data["plans"][0]["split"] if op["unscrew"]]
    assert unscrews == [rows[0].split("  ")[-1].strip()]
    a = assembly_from_document(bolted_plate())
    graph = generate(a)
    for tree in solution_trees(graph):
        steps = assembly_steps(graph, tree)
        screwed = [s for s in steps if s.startswith("screw ")]
        assert len(screwed) == 1 and not any(s.startswith("fasten") for s in steps)
