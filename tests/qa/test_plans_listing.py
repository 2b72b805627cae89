"""`plans --limit N` writes the listing as it is made (session 6): the first plan appears at
once and memory stays bounded however large N is, with the same text and JSON as the
collected report. `plans --limit 1000000000` on the centrifugal pump (7.9e12 plans) printed
nothing until it had collected a billion trees."""

from __future__ import annotations

import json
import os
import selectors
import subprocess
import sys
import time
from pathlib import Path

import pytest

import hyperarc
from hyperarc.cli.common import json_text
from hyperarc.plans.graph_reports import plans_report
from hyperarc.plans.listing import json_chunks
from hyperarc.synthetic import chain

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
PUMP = ROOT.parent / "shared/data/aplan-benchmark/005_centrifugal_pump"


def _products():
    from tests.fasteners.test_groups import bearing

    from hyperarc.readwrite import assembly_from_document

    yield "satellite", hyperarc.load(EXAMPLES / "satellite.yaml"), {"sequences": 2}
    yield "glued", hyperarc.load(EXAMPLES / "glued_tile.yaml"), {}
    yield (
        "glued, reversible only",
        hyperarc.load(EXAMPLES / "glued_tile.yaml"),
        {"reversible_only": True},
    )
    yield "as1 (symbols)", hyperarc.load(EXAMPLES / "as1_bolted" / "as1.yaml"), {"limit": 3}
    yield "chain of 6, all", chain(6), {"limit": 10**12}
    yield "chain, none", chain(4), {"limit": 0}
    grouped = assembly_from_document(bearing(groups={"bearing": ["outer", "inner", "ball_*"]}))
    yield "grouped bearing", grouped, {}
    yield "no plan", assembly_from_document(bearing()), {}


@pytest.mark.parametrize(("label", "product", "options"), list(_products()))
def test_the_streamed_listing_is_the_collected_report(label, product, options) -> None:
    report = plans_report(product, **options)
    entries = list(report.entries())
    assert len(entries) == report.shown == len(report.plans)  # the count is the enumeration's
    for full_names in (False, True):
        streamed = "\n".join(report.text_lines(full_names=full_names))
        assert streamed == report.text(full_names=full_names)
    assert "".join(report.json_chunks()) == json_text(report.as_dict())
    assert json.loads("".join(report.json_chunks()))["shown"] == len(entries)


def test_the_cli_prints_what_the_report_says(capsys) -> None:
    from hyperarc.cli import main

    path = EXAMPLES / "as1_bolted" / "as1.yaml"
    report = plans_report(hyperarc.load(path), limit=4, sequences=1, source=str(path))
    for extra, expected in (
        ([], report.text() + "\n"),
        (["--json"], json_text(report.as_dict()) + "\n"),
    ):
        with pytest.raises(SystemExit) as stop:
            main(["plans", str(path), "--limit", "4", "--sequences", "1", *extra])
        assert stop.value.code == 0
        assert capsys.readouterr().out == expected


@pytest.mark.parametrize(
    ("document", "rows"),
    [
        ({"n": 1, "rows": None}, []),
        ({"rows": None, "m": {"k": [1, 2]}}, [{"a": 1}, {"b": [1, {"c": None}]}]),
        ({"big": 10**5000, "rows": None}, [{"x": 10**4400}]),
        ({"text": '"rows": []', "rows": None}, [{"q": '\n  "rows": []'}]),
    ],
)
def test_json_chunks_write_what_json_dumps_writes(document, rows) -> None:
    limit = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)
    try:
        expected = json.dumps({**document, "rows": rows}, indent=2)
    finally:
        sys.set_int_max_str_digits(limit)
    assert "".join(json_chunks(document, "rows", iter(rows))) == expected
    assert sys.get_int_max_str_digits() == limit  # the guard is back


def test_json_chunks_put_a_missing_key_last_and_never_a_nested_one() -> None:
    text = "".join(json_chunks({"inner": {"rows": None}}, "rows", iter([{"a": 1}])))
    assert text == json.dumps({"inner": {"rows": None}, "rows": [{"a": 1}]}, indent=2)


def _status_kb(pid: int, field: str) -> int:
    with open(f"/proc/{pid}/status") as status:
        return int(next(line.split()[1] for line in status if line.startswith(field)))


@pytest.mark.slow
@pytest.mark.skipif(not PUMP.exists(), reason="the APLAN benchmark data (../shared) is absent")
@pytest.mark.skipif(not Path("/proc/self/status").exists(), reason="reads /proc")
@pytest.mark.parametrize("as_json", [False, True])
def test_a_billion_plans_start_at_once_in_bounded_memory(as_json: bool) -> None:
    args = ["plans", str(PUMP), "--limit", "1000000000"] + (["--json"] if as_json else [])
    start = time.monotonic()
    proc = subprocess.Popen(
        [sys.executable, "-m", "hyperarc", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        env={**os.environ, "PYTHONPATH": str(ROOT / "src")},
    )
    try:
        assert proc.stdout is not None
        chooser = selectors.DefaultSelector()
        chooser.register(proc.stdout, selectors.EVENT_READ)
        seen = b""
        marker = b'"tree": "(' if as_json else b"\n2. ("
        while marker not in seen:
            assert time.monotonic() - start < 60, "no plan after 60 s"
            if chooser.select(timeout=1):
                seen += os.read(proc.stdout.fileno(), 1 << 16)
        head = seen.decode().split("\n")[0]
        assert head == ("{" if as_json else "7922218844812 solution trees; showing 1000000000")
        # keep reading: after a few thousand more plans its memory has not grown with them
        rss_then = _status_kb(proc.pid, "VmRSS:")
        lines = seen.count(b"\n")
        while lines < 5000:
            assert time.monotonic() - start < 120
            if chooser.select(timeout=1):
                chunk = os.read(proc.stdout.fileno(), 1 << 16)
                lines += chunk.count(b"\n")
        assert _status_kb(proc.pid, "VmHWM:") < rss_then + 64 * 1024
        assert proc.poll() is None  # still listing
    finally:
        proc.kill()
        proc.wait()


def test_a_reader_that_stops_reading_stops_the_listing_quietly() -> None:
    """``plans FILE --limit 1000000000 | head -2``: the listing stops when the pipe closes,
    with no error line and the status the command has anyway (0: plans were found)."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "hyperarc", "plans", str(EXAMPLES / "as1_bolted" / "as1.yaml"),
         "--limit", "1000000000"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE,
        env={**os.environ, "PYTHONPATH": str(ROOT / "src")},
    )  # fmt: skip
    assert proc.stdout is not None and proc.stderr is not None
    first = proc.stdout.readline()
    assert first.endswith(b"solution trees; showing 1000000000\n")
    assert proc.stdout.readline().startswith(b"1. (")
    proc.stdout.close()
    assert proc.wait(timeout=60) == 0
    assert proc.stderr.read() == b""
