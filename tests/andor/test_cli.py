"""The `hyperarc graph`, `plans`, `draw` and `schema` commands, happy paths and errors."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SATELLITE = ROOT / "examples" / "satellite.yaml"
PUMP = ROOT.parent / "shared" / "data" / "aplan-benchmark" / "005_centrifugal_pump"


def run(*args: str) -> subprocess.CompletedProcess:
    """``hyperarc ARGS`` in-process (`tests.cli_run.completed`): these tests read what the
    commands print and their status, which a new interpreter per command only made slower."""
    from tests.cli_run import completed

    return completed(*args)


def test_graph_json_has_the_integer_keys() -> None:
    result = run("graph", str(SATELLITE), "--json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    for key in ("parts", "nodes", "hyperarcs", "dead_ends", "solution_trees", "sequences"):
        assert isinstance(data[key], int)
    assert (data["parts"], data["nodes"], data["hyperarcs"], data["solution_trees"]) == (
        5,
        11,
        8,
        4,
    )


def test_graph_reads_a_blocking_graph_folder() -> None:
    data = json.loads(run("graph", str(PUMP), "--json").stdout)
    assert data["parts"] == 22 and data["nodes"] > 1000


def test_graph_with_a_contact_graph(tmp_path) -> None:
    folder = ROOT / "examples" / "bourjault_pen"
    contacts = tmp_path / "contacts.yaml"
    contacts.write_text(
        "- [cap_001, head_001]\n- [head_001, body_001]\n- [body_001, button_001]\n"
        "- [body_001, cartridge_001]\n- [cartridge_001, ink_001]\n"
    )
    everything = json.loads(run("graph", str(folder), "--json").stdout)
    result = run("graph", str(folder), "--json", "--contacts", str(contacts))
    assert result.returncode == 0, result.stderr
    sparse = json.loads(result.stdout)
    assert 0 < sparse["hyperarcs"] < everything["hyperarcs"]


def test_plans_prints_trees_in_list_syntax() -> None:
    result = run("plans", str(SATELLITE), "--limit", "2")
    assert result.returncode == 0
    # The first two plans by hand: connectors off (A, then B), then M lifted off FP, or PM
    # lifted off F; the README shows this very output.
    assert result.stdout.splitlines() == [
        "4 solution trees; showing 2",
        "1. (FPMAB FPMB|A (FPMB FPM|B (FPM FP|M (FP F|P (F) (P)) (M)) (B)) (A))",
        "2. (FPMAB FPMB|A (FPMB FPM|B (FPM F|PM (F) (PM P|M (P) (M))) (B)) (A))",
    ]
    readme = (ROOT / "README.md").read_text()
    assert "\n".join(result.stdout.splitlines()[1:]) in readme


def test_max_nodes_stops_with_a_message() -> None:
    result = run("graph", str(PUMP), "--max-nodes", "50")
    assert result.returncode == 2
    assert "more than 50 nodes" in result.stderr and "Traceback" not in result.stderr


def test_schema_is_json_schema() -> None:
    schema = json.loads(run("schema").stdout)
    assert schema["title"] == "hyperarc assembly" and "parts" in schema["properties"]


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["graph", "missing.yaml"], "missing.yaml: no such file or folder"),
        (["graph", str(SATELLITE), "--out", "graph.txt"], "expected a .json, .graphml or .dot"),
        (["plans", str(SATELLITE), "--limit", "-1"], "--limit"),
        (["graph", str(SATELLITE), "--contacts", "c.yaml"], "only applies to a folder"),
    ],
)
def test_errors_are_one_line_with_status_2(args, words: str) -> None:
    result = run(*args)
    assert result.returncode == 2
    assert words in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and "Traceback" not in result.stderr


def test_a_bad_file_is_reported_before_any_output_is_written(tmp_path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("parts: [A, A]\n")
    out = tmp_path / "graph.json"
    result = run("graph", str(bad), "--out", str(out))
    assert result.returncode == 2
    assert result.stderr.strip() == f"hyperarc: error: {bad}: parts[1]: duplicate part name 'A'"
    assert not out.exists()


def test_out_exports_json_with_counts(tmp_path) -> None:
    out = tmp_path / "satellite.json"
    result = run("graph", str(SATELLITE), "--out", str(out))
    assert result.returncode == 0, result.stderr
    data = json.loads(out.read_text())
    assert len(data["nodes"]) == 11 and len(data["hyperarcs"]) == 8
    assert data["counts"]["solution_trees"] == 4


def test_progress_is_reported_per_batch() -> None:
    from hyperarc.andor import generate
    from hyperarc.readwrite import read_product

    calls = []
    graph = generate(read_product(PUMP), progress=lambda *args: calls.append(args))
    assert len(calls) >= 2, "no progress reported"
    # The last call says the graph is complete; the one before it is the last batch's.
    *batches, last = calls
    assert last == (graph.n_nodes, graph.n_nodes, graph.n_hyperarcs)
    expanded, _found, arcs = batches[-1]
    assert (
        arcs == graph.n_hyperarcs and expanded == graph.n_nodes - graph.node_sizes.tolist().count(1)
    )
    assert [c[0] for c in calls] == sorted(c[0] for c in calls)


def test_a_blocking_folder_missing_an_axis_is_refused(tmp_path) -> None:
    pen = ROOT / "examples" / "bourjault_pen"
    (tmp_path / "GeomConstraints_POS_X.json").write_text(
        (pen / "GeomConstraints_POS_X.json").read_text()
    )
    result = run("graph", str(tmp_path))
    assert result.returncode == 2
    assert "GeomConstraints_POS_Y.json: missing" in result.stderr


def test_a_blocking_folder_with_no_parts_is_refused(tmp_path) -> None:
    for axis in "XYZ":
        (tmp_path / f"GeomConstraints_POS_{axis}.json").write_text('{"nodes": [], "links": []}')
    result = run("graph", str(tmp_path))
    assert result.returncode == 2 and "expected at least one part" in result.stderr
