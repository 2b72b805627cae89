"""Every command's face is the same (issue 20 item 5): `-h` is `--help`, usage lines name
arguments in capitals, every --json document is one pretty-printed object."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from tests.cli_run import run_redirected

from hyperarc.cli.app import app

ROOT = Path(__file__).resolve().parents[1]
COMMANDS = sorted(c.name for c in app.registered_commands if c.name)


def _help(*args: str) -> tuple[int, str, str]:
    return run_redirected(list(args))


@pytest.mark.parametrize("command", COMMANDS)
def test_h_is_help_and_usage_names_arguments_in_capitals(command: str) -> None:
    code, short, _ = _help(command, "-h")
    long_code, long, _ = _help(command, "--help")
    assert code == long_code == 0 and short == long
    usage = next(line for line in short.splitlines() if line.startswith("Usage:"))
    assert "{" not in usage and "<" not in usage, usage
    for word in usage.split()[3:]:
        if word not in ("[OPTIONS]",):
            assert re.fullmatch(r"\[?[A-Z][A-Za-z.]*\]?(\.\.\.)?", word), usage
    assert "<list[" not in short


# One small run of each command that prints a --json document.
JSON_RUNS = [
    ["graph", "examples/satellite.yaml", "--json"],
    ["plans", "examples/satellite.yaml", "--json"],
    ["best", "examples/satellite.yaml", "--json"],
    ["best", "examples/satellite.yaml", "--k", "2", "--json"],
    ["replan", "examples/satellite.yaml", "--state", "FP,M,A,B", "--json"],
    ["repair", "examples/satellite.yaml", "--replace", "M", "--json"],
    ["explain", "examples/boxed_part.yaml", "--json"],
    ["feeder", "examples/parts/l_bracket.yaml", "--json"],
    ["configmap", "examples/parts/l_bracket.yaml", "--push-angle", "150", "--json"],
    ["orient", "examples/parts/l_bracket.yaml", "--json"],
]


@pytest.mark.parametrize("argv", JSON_RUNS, ids=lambda a: " ".join(a[:1] + a[2:-1]))
def test_every_json_document_is_one_object_printed_with_indent_2(argv: list[str]) -> None:
    argv = [str(ROOT / a) if a.startswith("examples/") else a for a in argv]
    code, out, err = run_redirected(argv)
    assert code in (0, 1), err
    document = json.loads(out)
    assert isinstance(document, dict)
    assert out == json.dumps(document, indent=2) + "\n"


# Issue 20, QA: a single-value option given twice kept the last value without a word.
REPEATED_OPTIONS = [
    (["replan", "examples/satellite.yaml", "--state", "FP,M", "--state", "F,P,M"], "--state"),
    (["plans", "examples/satellite.yaml", "--limit", "2", "--limit", "3"], "--limit"),
    (["best", "examples/satellite.yaml", "--k", "2", "--k", "3"], "--k"),
    (["verify", "examples/satellite.yaml", "--plan", "x", "--plan", "y"], "--plan"),
    (
        ["report", "examples/satellite.yaml", "--out", "{tmp}/a.html", "--out", "{tmp}/b.html"],
        "--out",
    ),
]


@pytest.mark.parametrize(
    ("argv", "flag"), REPEATED_OPTIONS, ids=lambda a: a[0] if isinstance(a, list) else a
)
def test_a_single_value_option_given_twice_is_refused_in_one_line(
    argv: list[str], flag: str, tmp_path: Path
) -> None:
    argv = [
        str(ROOT / a) if a.startswith("examples/") else a.replace("{tmp}", str(tmp_path))
        for a in argv
    ]
    code, out, err = run_redirected(argv)
    assert (code, out, err) == (2, "", f"hyperarc: error: {flag}: given twice\n")
    assert list(tmp_path.iterdir()) == []


def test_a_repeatable_option_and_help_still_take_repeats(tmp_path: Path) -> None:
    corpus = ROOT / "tests" / "cad" / "corpus" / "press_fit"
    out = tmp_path / "o.yaml"
    code, _, err = run_redirected(
        ["import", str(corpus), "--out", str(out), "--group", "g=shaft", "--group", "g=housing"]
    )
    assert code == 2 and "given twice" in err and "--group" in err and "--out" not in err
    code, short, _ = run_redirected(
        ["best", "examples/satellite.yaml", "--k", "2", "--k", "3", "-h"]
    )
    assert code == 0 and short.startswith("Usage: hyperarc best")
