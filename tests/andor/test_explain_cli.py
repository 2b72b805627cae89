"""`hyperarc explain`, and the dead-end reasons `graph` and `plans` print."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from tests.cli_run import run

ROOT = Path(__file__).resolve().parents[2]
SATELLITE = ROOT / "examples" / "satellite.yaml"

STUCK = (
    "HS: no split \u2014 S is blocked along every direction: "
    "+x by H, -x by H, +y by H, -y by H, +z by H, -z by H"
)


@pytest.fixture
def boxed() -> Path:
    """S in housing H under cover C, with a lip of H above S: once C is off, S is stuck."""
    return ROOT / "examples" / "boxed_part.yaml"


def test_explain_lists_every_candidate_of_the_product(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(["explain", str(SATELLITE)], capsys)
    lines = out.splitlines()
    assert code == 0 and lines[0] == "FPMAB: 2 feasible split(s) of 15 candidates"
    assert len(lines) == 1 + 15
    assert lines[1].split()[:2] == ["feasible", "FPMB|A"]
    assert any(line.split()[:2] == ["global", "F|PMAB"] for line in lines)
    assert "PMAB can leave F at its contacts only along +z, and is blocked there: +z by F" in out


def test_explain_one_node_as_json(capsys: pytest.CaptureFixture[str], boxed: Path) -> None:
    code, out, _ = run(["explain", str(boxed), "--node", "HS", "--json"], capsys)
    doc = json.loads(out)
    assert code == 0 and doc["node"] == "HS" and doc["parts"] == ["H", "S"]
    assert doc["candidates"] == doc["examined"] == 1 and doc["counts"] == {"global": 1}
    assert doc["summary"] == STUCK
    (split,) = doc["splits"]
    assert split["task"] == "H|S" and split["verdict"] == "global" and split["directions"] == []


def test_explain_limits_the_listing(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(["explain", str(SATELLITE), "--limit", "2"], capsys)
    assert code == 0 and out.splitlines()[-1] == "  ... 13 more (--limit N)"


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["--node", "FQ"], "--node: 'FQ' names no subassembly"),
        (["--limit", "-1"], "--limit: expected a value >= 0"),
    ],
)
def test_explain_bad_options(
    capsys: pytest.CaptureFixture[str], argv: list[str], words: str
) -> None:
    code, out, err = run(["explain", str(SATELLITE), *argv], capsys)
    assert code == 2 and out == "" and words in err and err.count("\n") == 1


def test_graph_and_plans_say_why_there_is_no_plan(
    capsys: pytest.CaptureFixture[str], boxed: Path
) -> None:
    code, out, _ = run(["graph", str(boxed)], capsys)
    assert code == 0 and f"  dead end       {STUCK}" in out.splitlines()
    code, out, _ = run(["graph", str(boxed), "--json"], capsys)
    assert json.loads(out)["dead_end_reasons"] == [STUCK]
    code, out, _ = run(["plans", str(boxed)], capsys)
    assert code == 1  # nothing found (hyperarc.cli docstring)
    assert out.splitlines()[:3] == [
        "0 solution trees; showing 0",
        "no assembly plan: every way of taking the product apart ends in a dead end",
        f"  dead end       {STUCK}",
    ]
    code, out, _ = run(["plans", str(boxed), "--json"], capsys)
    assert json.loads(out)["no_plan_reasons"] == [STUCK]
    # A product with plans and no dead end prints no reasons.
    code, out, _ = run(["graph", str(SATELLITE), "--json"], capsys)
    assert "dead_end_reasons" not in json.loads(out)
