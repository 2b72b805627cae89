"""The library names its parameters; only the CLI spells them as flags."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from hyperarc.andor import generate
from hyperarc.errors import InputError, LimitExceeded
from hyperarc.repair import repair_problem
from hyperarc.synthetic import chain

SATELLITE = Path(__file__).resolve().parents[1] / "examples" / "satellite.yaml"


def test_generate_names_max_nodes_not_a_flag() -> None:
    with pytest.raises(LimitExceeded) as caught:
        generate(chain(8), max_nodes=5)
    assert str(caught.value).endswith("raise max_nodes")
    assert "--" not in str(caught.value)


def test_repair_problem_names_the_parameter() -> None:
    graph = generate(chain(4))
    with pytest.raises(InputError) as caught:
        repair_problem(graph, "Q")
    assert caught.value.parameter == "replace"
    assert str(caught.value).startswith("replace: 'Q' is not a part")


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "hyperarc", *args], capture_output=True, text=True, check=False
    )


def test_the_cli_prints_its_flags() -> None:
    result = _cli("graph", str(SATELLITE), "--max-nodes", "3")
    assert result.returncode == 2
    assert result.stderr.strip().endswith("raise --max-nodes")
    result = _cli("repair", str(SATELLITE), "--replace", "Q")
    assert result.returncode == 2
    assert result.stderr.startswith("hyperarc: error: --replace: 'Q' is not a part")
