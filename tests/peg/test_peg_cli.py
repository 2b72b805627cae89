"""CLI: `hyperarc peg` and `hyperarc orient`, happy and error paths."""

from __future__ import annotations

import itertools
import json
import math
import subprocess
import sys
from pathlib import Path

import pytest
from tests.cli_run import run_redirected

EXAMPLES = Path(__file__).parents[2] / "examples" / "parts"


def run(*args: str) -> subprocess.CompletedProcess[str]:
    """The CLI in-process (fast): `hyperarc.cli.main` with its exit status and output."""
    return subprocess.CompletedProcess(list(args), *run_redirected(list(args)))


def run_process(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "hyperarc", *args], capture_output=True, text=True, check=False
    )


def test_the_installed_command_runs_and_fails_cleanly() -> None:
    ok = run_process("peg", "--json")
    assert ok.returncode == 0 and json.loads(ok.stdout)["output_bands"]
    bad = run_process("peg", "--hole", "0.5")
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1
    assert "Traceback" not in bad.stderr


def test_peg_json_has_the_bands_of_fig_9() -> None:
    result = run("peg", "--json")
    assert result.returncode == 0, result.stderr
    doc = json.loads(result.stdout)
    assert [b["label"] for b in doc["output_bands"]] == ["missed-left", "inserted", "missed-right"]
    assert len(doc["input_bands"]) == 5
    assert [b["outputs"] for b in doc["input_bands"]] == [
        ["missed-left"],
        ["missed-left", "inserted"],
        ["inserted"],
        ["inserted", "missed-right"],
        ["missed-right"],
    ]
    ends = [b["interval"] for b in doc["input_bands"]]
    assert all(a[1] == b[0] for a, b in itertools.pairwise(ends))  # a partition
    assert ends[0][0] == -3.0 and ends[-1][1] == 3.0


def test_peg_flags_change_the_map() -> None:
    result = run("peg", "--json", "--direction", "30", "--height", "0.5", "--mu", "0.3")
    assert result.returncode == 0, result.stderr
    doc = json.loads(result.stdout)
    # tilted past the friction cone: every landing left of the hole slides in, none misses left
    outputs = [b["outputs"] for b in doc["input_bands"]]
    assert outputs[0] == ["inserted"] and outputs[-1] == ["missed-right"]
    assert all("missed-left" not in o for o in outputs)
    assert doc["move"]["direction_deg"] == pytest.approx(30)


@pytest.mark.parametrize(
    ("args", "flag"),
    [
        (["--hole", "0.8"], "--hole"),
        (["--cone", "95"], "--cone"),
        (["--direction", "85"], "--direction"),
        (["--mu", "-1"], "--mu"),
        (["--height", "0"], "--height"),
        (["--chamfer", "2"], "--chamfer"),
        (["--width", "nan"], "--width"),
    ],
)
def test_peg_bad_input_is_one_line_and_exit_2(args: list[str], flag: str) -> None:
    result = run("peg", *args)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and flag in lines[0]
    assert result.stdout == ""


def test_peg_draw_writes_both_figures(tmp_path: Path) -> None:
    result = run("peg", "--draw", str(tmp_path / "pics"))
    assert result.returncode == 0, result.stderr
    for name in ("peg_cspace.png", "peg_map.png"):
        assert (tmp_path / "pics" / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_peg_draw_onto_a_file_fails_without_output(tmp_path: Path) -> None:
    target = tmp_path / "taken"
    target.write_text("x")
    result = run("peg", "--draw", str(target))
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1
    assert list(tmp_path.iterdir()) == [target]


@pytest.mark.parametrize("by", ["squeeze", "push-grasp"])
def test_orient_json_matches_goldberg(by: str) -> None:
    result = run("orient", str(EXAMPLES / "squeeze_house.yaml"), "--by", by, "--json")
    assert result.returncode == 0, result.stderr
    doc = json.loads(result.stdout)
    assert doc["plan_length"] == doc["goldberg_length"] == len(doc["rotations"])
    assert len(doc["code_sets"][-1]) == 1


def test_orient_draw(tmp_path: Path) -> None:
    result = run("orient", str(EXAMPLES / "squeeze_triangle.yaml"), "--draw", str(tmp_path))
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "squeeze_plan_squeeze.png").read_bytes()[:4] == b"\x89PNG"


def test_orient_bad_part_files(tmp_path: Path) -> None:
    bowtie = tmp_path / "bowtie.yaml"
    bowtie.write_text("vertices: [[0, 0], [2, 2], [2, 0], [0, 2]]\n")
    for path in (bowtie, tmp_path / "missing.yaml"):
        result = run("orient", str(path), "--json")
        assert result.returncode == 2
        lines = result.stderr.strip().splitlines()
        assert len(lines) == 1 and path.name in lines[0]
        assert result.stdout == ""


def test_orient_unknown_family_is_a_usage_error() -> None:
    result = run("orient", str(EXAMPLES / "squeeze_house.yaml"), "--by", "shake")
    assert result.returncode == 2


def test_orient_by_fence_delegates_to_the_feeder_design() -> None:
    result = run("orient", str(EXAMPLES / "rectangle.yaml"), "--by", "fence", "--json")
    assert result.returncode == 0, result.stderr
    doc = json.loads(result.stdout)
    assert len(doc["fences"]) >= 1
    assert doc == json.loads(run("feeder", str(EXAMPLES / "rectangle.yaml"), "--json").stdout) | {
        "seconds": doc["seconds"]
    }
    low, high = doc["final_orientation"]
    assert high - low <= math.radians(doc["tolerance_deg"]) + 1e-12
