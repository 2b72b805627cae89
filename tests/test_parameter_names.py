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


def test_the_cli_prints_its_flags() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "hyperarc", "graph", str(SATELLITE), "--max-nodes", "3"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 2
    assert result.stderr.strip().endswith("raise --max-nodes")
    result = subprocess.run(
        [sys.executable, "-m", "hyperarc", "repair", str(SATELLITE), "--replace", "Q"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 2
    assert result.stderr.startswith("hyperarc: error: --replace: 'Q' is not a part")
