"""JSON output prints exact counts of any size (issue 10: a count past Python's 4300-digit
int-to-text guard was a traceback in `explain --json`)."""

from __future__ import annotations

import json
import sys

import pytest

from hyperarc.cli.common import print_json


def test_a_count_of_more_than_4300_digits_prints_exactly(
    capsys: pytest.CaptureFixture[str],
) -> None:
    huge = 2**15000  # 4516 digits
    limit = sys.get_int_max_str_digits()
    print_json({"candidates": huge})
    out = capsys.readouterr().out
    sys.set_int_max_str_digits(0)
    try:
        assert json.loads(out) == {"candidates": huge}
    finally:
        sys.set_int_max_str_digits(limit)
    assert sys.get_int_max_str_digits() == limit  # the guard is back for input parsing
