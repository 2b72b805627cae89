"""The library names its parameters; only the CLI spells them as flags."""

from __future__ import annotations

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
