"""The sensorless calls take the part file as well as the `Part` (issue 20.1): `feeder`,
`configmap`, `orient` and `simulate` are each one library call on the path the command got."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from tests.cli_run import run
from tests.documents import timeless

from hyperarc.errors import InputError, ParameterTypeError
from hyperarc.readwrite.part_file import load_part
from hyperarc.sensorless.feeder import feeder_design_report, fence_map_report
from hyperarc.sensorless.orienting import orient_part
from hyperarc.sensorless.part import read_part
from hyperarc.sensorless.simulation import simulate_feeder

RECTANGLE = Path(__file__).resolve().parents[2] / "examples" / "parts" / "rectangle.yaml"

#: Each call with arguments small enough for the quick tier.
CALLS: dict[str, tuple[Any, dict[str, Any]]] = {
    "feeder": (feeder_design_report, {}),
    "configmap": (fence_map_report, {"push_angle": 150.0}),
    "orient": (orient_part, {"by": "push-grasp"}),
    "simulate": (simulate_feeder, {"samples": 10}),
}


@pytest.mark.parametrize("command", sorted(CALLS))
def test_a_path_and_a_str_give_the_document_of_the_part_read_first(command: str) -> None:
    function, options = CALLS[command]
    expected = timeless(function(load_part(RECTANGLE), **options).as_dict())
    assert timeless(function(RECTANGLE, **options).as_dict()) == expected
    assert timeless(function(str(RECTANGLE), **options).as_dict()) == expected


@pytest.mark.parametrize("command", sorted(CALLS))
def test_an_unreadable_part_file_is_the_files_error_before_the_options(
    command: str, tmp_path: Path
) -> None:
    function, options = CALLS[command]
    broken = tmp_path / "broken.yaml"
    broken.write_text("vertices: [[0, 0], [1, 0]]\n")  # two vertices: no polygon
    # With a bad picture name too: the part is read first, as the command line did.
    bad_picture = {"configmap": "out", "simulate": "draw"}
    if command in bad_picture:
        options = {**options, bad_picture[command]: tmp_path / "x.gif"}
    with pytest.raises(InputError, match=rf"^{broken}: "):
        function(broken, **options)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["broken.yaml"]


def test_read_part_returns_a_part_as_given_and_refuses_other_types() -> None:
    part = load_part(RECTANGLE)
    assert read_part(part) is part
    assert read_part(RECTANGLE) == part
    with pytest.raises(ParameterTypeError, match=r"^part: expected "):
        read_part(3)  # type: ignore[arg-type]
    with pytest.raises(InputError, match=r"^part: expected a file path, got an empty string$"):
        read_part("")


def test_the_cli_prints_the_report_of_the_call_on_the_path(
    capsys: pytest.CaptureFixture[str],
) -> None:
    code, out, err = run(["orient", str(RECTANGLE), "--by", "push-grasp"], capsys)
    assert (code, err) == (0, "")
    assert out.splitlines() == orient_part(RECTANGLE, "push-grasp").text().splitlines()
