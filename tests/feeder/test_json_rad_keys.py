"""`feeder --json` and `simulate --json`: every radian key without a unit gets a ``_rad`` twin;
the keys scripts already read stay, with their values."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from tests.cli_run import run

from hyperarc.manipulation.fences import Conveyor
from hyperarc.manipulation.fences.feeder import design_feeder
from hyperarc.readwrite.part_file import load_part
from hyperarc.sensorless.angles import FEEDER_RADIAN_KEYS as RADIAN_KEYS

PARTS = Path(__file__).resolve().parents[2] / "examples" / "parts"


def _pairs(record: object, path: str = ""):
    """(where, key, value, record) for every key at any depth."""
    if isinstance(record, list):
        for i, item in enumerate(record):
            yield from _pairs(item, f"{path}[{i}]")
    elif isinstance(record, dict):
        for key, value in record.items():
            yield path, key, value, record
            yield from _pairs(value, f"{path}.{key}")


def _check_twins(doc: dict) -> int:
    twins = 0
    for where, key, value, record in _pairs(doc):
        if key in RADIAN_KEYS:
            assert record[f"{key}_rad"] == value, f"{where}.{key}"
            keys = list(record)
            assert keys.index(f"{key}_rad") == keys.index(key) + 1  # right beside it
            if f"{key}_deg" in record:
                degrees = record[f"{key}_deg"]
                radians = value if isinstance(value, list) else [value]
                shown = degrees if isinstance(degrees, list) else [degrees]
                assert shown == pytest.approx([math.degrees(r) for r in radians])
            twins += 1
    return twins


@pytest.mark.parametrize("part", ["l_bracket", "pinwheel"])
def test_feeder_json_adds_rad_twins_and_keeps_every_key(part, capsys) -> None:
    code, out, err = run(["feeder", str(PARTS / f"{part}.yaml"), "--json"], capsys)
    assert code == 0, err
    doc = json.loads(out)
    library = design_feeder(load_part(PARTS / f"{part}.yaml"), Conveyor(), fence_length=None)
    # the fences' length differs (the CLI's default length); compare the keys and the angles
    expected = json.loads(json.dumps(library.as_dict()))
    assert set(expected) | {"drawings"} <= set(doc)
    for key in ("part", "symmetry_period", "friction_angle", "tolerance_deg", "pruning"):
        assert doc[key] == expected[key], key
    for fence, original in zip(doc["fences"], expected["fences"], strict=False):
        assert set(original) <= set(fence)
    assert _check_twins(doc) == 3 + len(doc["fences"])
    assert {k for k in doc if k.endswith("_rad")} == {
        "final_orientation_rad",
        "symmetry_period_rad",
        "friction_angle_rad",
    }


def test_simulate_json_adds_rad_twins(capsys) -> None:
    args = ["simulate", str(PARTS / "rectangle.yaml"), "--samples", "5", "--json"]
    code, out, err = run(args, capsys)
    assert code in (0, 1), err
    doc = json.loads(out)
    assert doc["tolerance_rad"] == 0.002  # already named: left as it was
    assert "friction_angle" in doc and "push_angle" in doc["fence"]
    # friction_angle, the one fence, each design fence, final_orientation
    assert _check_twins(doc) == 1 + 1 + len(doc["feeder"]["fences"]) + 1
