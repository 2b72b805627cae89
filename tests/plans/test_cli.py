"""`hyperarc best` and `hyperarc replan`: the JSON keys the issue names, errors in one line."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SATELLITE = ROOT / "examples" / "satellite.yaml"
APLAN = ROOT.parent / "shared" / "data" / "aplan-benchmark"
PUMP = APLAN / "005_centrifugal_pump"


def run(*args: str) -> subprocess.CompletedProcess:
    """``hyperarc ARGS`` in-process (`tests.cli_run.completed`): these tests read what the
    commands print and their status, which a new interpreter per command only made slower."""
    from tests.cli_run import completed

    return completed(*args)


def test_best_json_is_one_object_with_a_plans_list_also_with_k() -> None:
    import jsonschema

    from hyperarc.schemas import schema

    one = run("best", str(SATELLITE), "--json")
    assert one.returncode == 0, one.stderr
    data = json.loads(one.stdout)
    jsonschema.validate(data, schema("best"))
    assert len(data["plans"]) == 1 and data["no_plan_reasons"] == []
    assert data["plans"][0]["cost"] == 4.0 and data["plans"][0]["plan"].startswith("(FPMAB ")
    assert data["cost_model"]["name"] == "operations" and data["search"] == "dp"
    ranked = json.loads(run("best", str(SATELLITE), "--k", "10", "--json").stdout)
    jsonschema.validate(ranked, schema("best"))
    plans = ranked["plans"]
    assert len(plans) == 4  # the satellite has four plans
    assert [r["rank"] for r in plans] == [1, 2, 3, 4]
    assert [r["cost"] for r in plans] == sorted(r["cost"] for r in plans)
    assert len({r["plan"] for r in plans}) == 4


def test_best_rows_use_the_graph_exports_release_records(tmp_path: Path) -> None:
    data = json.loads(run("best", str(SATELLITE), "--json").stdout)
    first = data["plans"][0]["split"][0]  # FPMB|A unlocks A
    assert first["task"] == "FPMB|A" and first["joins"] == []
    run("graph", str(SATELLITE), "--out", str(tmp_path / "g.json"))
    graph = json.loads((tmp_path / "g.json").read_text())
    exported = [h["releases"] for h in graph["hyperarcs"] if h["releases"]]
    assert first["releases"] in exported  # the same record, key for key


@pytest.mark.slow
def test_best_aostar_reports_expanded_and_equals_dp_on_the_pump() -> None:
    dp = json.loads(run("best", str(PUMP), "--cost", "entropy", "--json").stdout)
    ao = run("best", str(PUMP), "--cost", "entropy", "--search", "aostar", "--json")
    assert ao.returncode == 0, ao.stderr
    found = json.loads(ao.stdout)
    assert found["plans"][0]["cost"] == pytest.approx(dp["plans"][0]["cost"])
    assert 0 < found["expanded"] < dp["graph_nodes"] and found["graph_nodes"] is None


def test_replan_json_from_the_state(tmp_path: Path) -> None:
    result = run("replan", str(SATELLITE), "--state", "FP,M,A,B", "--json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["state"] == ["FP", "M", "A", "B"] and data["loose"] == []
    plan = data["plans"][0]
    assert plan["cost"] == 3.0
    assert plan["plan"] == "(FPMAB FPMB|A (FPMB FPM|B (FPM FP|M (FP) (M)) (B)) (A))"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["best", str(SATELLITE), "--cost", "cheap"], "--cost: unknown cost 'cheap'"),
        (["best", str(SATELLITE), "--search", "bfs"], "--search: unknown search"),
        (["best", str(SATELLITE), "--k", "0"], "--k: expected a number of plans >= 1"),
        (["best", str(SATELLITE), "--search", "aostar", "--k", "2"], "--k: AO*"),
        (["replan", str(SATELLITE), "--state", "FM,P,A,B"], "'FM' is not a feasible"),
        (["replan", str(SATELLITE), "--state", "FP,X"], "'X' names no subassembly"),
        (["replan", str(SATELLITE), "--state", "F+Q"], "'F+Q' names no subassembly (no part 'Q')"),
        (["replan", str(SATELLITE), "--state", "F+F"], "(part 'F' named twice)"),
        (["best", "nope.yaml"], "nope.yaml"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(args: list[str], message: str) -> None:
    result = run(*args)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0], result.stderr


@pytest.mark.parametrize("command", ["best", "replan"])
def test_aostar_with_k_above_1_names_the_flags_on_the_cli_and_parameters_in_python(
    command: str,
) -> None:
    import hyperarc
    from hyperarc.errors import InputError
    from hyperarc.plans.select import plan_best

    state = ["--state", "FP,M,A,B"] if command == "replan" else []
    result = run(command, str(SATELLITE), *state, "--search", "aostar", "--k", "3")
    assert result.returncode == 2
    assert result.stderr.strip() == (
        "hyperarc: error: --k: AO* finds the one cheapest plan; use --search dp for --k > 1"
    )
    with pytest.raises(InputError) as raised:
        plan_best(hyperarc.load(SATELLITE), search="aostar", k=3)
    assert str(raised.value) == "k: AO* finds the one cheapest plan; use search dp for k > 1"


@pytest.mark.slow
def test_best_without_a_plan_says_why_and_exits_1() -> None:
    boxed = ROOT / "examples" / "boxed_part.yaml"
    for search in ("dp", "aostar"):
        result = run("best", str(boxed), "--json", "--search", search)
        assert result.returncode == 1, result.stderr
        data = json.loads(result.stdout)
        assert data["plans"] == [] and data["reason"].startswith("no assembly plan")
        if search == "dp":  # the complete graph's dead ends, explained
            assert any("blocked along every direction" in r for r in data["no_plan_reasons"])
    text = run("best", str(boxed))
    assert text.returncode == 1 and "no assembly plan" in text.stdout


# Four parts in a ring: AB and CD are both subassemblies (ABC -> AB|C, BCD -> B|CD), but no
# split of ABCD keeps both whole (AB|CD is blocked along every direction).
RING = """\
name: ring
parts: [A, B, C, D]
contacts:
  - {parts: [A, B], free: [+y, -y, +z]}
  - {parts: [B, C], free: [+x, +z]}
  - {parts: [C, D], free: [-y, +y]}
  - {parts: [A, D], free: [+y, -y]}
blocking:
  +z: {A: [D]}
  +y: {B: [C]}
  +x: {A: [C]}
"""


@pytest.mark.slow
@pytest.mark.parametrize("search", ["dp", "aostar"])
def test_replan_without_a_plan_names_the_pieces_and_the_stuck_node(
    tmp_path: Path, search: str
) -> None:
    ring = tmp_path / "ring.yaml"
    ring.write_text(RING)
    text = run("replan", str(ring), "--state", "AB,CD", "--search", search)
    assert text.returncode == 1, text.stderr
    lines = text.stdout.splitlines()
    assert lines[1] == "on hand: AB, CD; loose parts: none"
    assert lines[2] == (
        "no plan finishes the product from these subassemblies: "
        "every split of ABCD cuts a piece on hand (AB, CD)"
    )
    result = run("replan", str(ring), "--state", "AB,CD", "--json", "--search", search)
    data = json.loads(result.stdout)
    assert result.returncode == 1 and data["plans"] == [] and data["state"] == ["AB", "CD"]
    assert data["stuck"] == ["every split of ABCD cuts a piece on hand (AB, CD)"]
    # The state AB (C and D loose) has a plan.
    assert run("replan", str(ring), "--state", "AB", "--search", search).returncode == 0


def test_replan_names_loose_parts_when_it_plans() -> None:
    text = run("replan", str(SATELLITE), "--state", "FP,M")
    assert text.returncode == 0, text.stderr
    assert text.stdout.splitlines()[1] == "on hand: FP, M; loose parts: A, B"


def test_best_json_splits_the_cost_into_named_terms() -> None:
    data = json.loads(run("best", str(SATELLITE), "--cost", "complexity", "--json").stdout)
    plan = data["plans"][0]
    assert sum(plan["terms"].values()) == pytest.approx(plan["cost"])
    assert plan["terms"]["direction_change"] == pytest.approx(1.0)
    for row in plan["split"]:
        assert sum(row["terms"].values()) == pytest.approx(row["weight"])


GLUED = ROOT / "examples" / "glued_tile.yaml"


def test_reversible_only_graph_has_no_plan_for_a_glued_product(tmp_path: Path) -> None:
    # Default: the operation that makes the glue joint is an assembly operation; it plans.
    assert json.loads(run("graph", str(GLUED), "--json").stdout)["solution_trees"] == 2
    assert run("plans", str(GLUED)).returncode == 0
    # The seed's graph of reversible operations: BT cannot be taken apart, so no plan.
    graph = json.loads(run("graph", str(GLUED), "--json", "--reversible-only").stdout)
    assert graph["solution_trees"] == 0 and graph["hyperarcs"] == 1
    assert any("permanent joint" in line for line in graph["dead_end_reasons"])
    plans = run("plans", str(GLUED), "--reversible-only", "--json")
    assert plans.returncode == 1, plans.stderr
    document = json.loads(plans.stdout)
    assert document["solution_trees"] == 0 and document["no_plan_reason"].startswith("no assembly")
    for search in ("dp", "aostar"):
        best = run("best", str(GLUED), "--reversible-only", "--search", search)
        assert best.returncode == 1 and "no assembly plan" in best.stdout, best.stderr
    assert run("best", str(GLUED)).returncode == 0
    page = tmp_path / "glued.html"
    report = run("report", str(GLUED), "--reversible-only", "--out", str(page))
    assert report.returncode == 0 and "0 plans" in report.stdout and page.exists()
