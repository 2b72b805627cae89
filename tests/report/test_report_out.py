"""`build_report(..., out=)` writes its own page (issue 20.1): the target is checked before
the work, the page appears only once complete, and the report's text names it."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from tests.cli_run import run

from hyperarc.cli.common import json_text
from hyperarc.errors import InputError
from hyperarc.report.build import build_report

SATELLITE = Path(__file__).resolve().parents[2] / "examples" / "satellite.yaml"
RECTANGLE = Path(__file__).resolve().parents[2] / "examples" / "parts" / "rectangle.yaml"


def test_the_call_writes_the_page_and_its_text_names_it(tmp_path: Path) -> None:
    page = tmp_path / "sat.html"
    report = build_report(SATELLITE, out=page, plans=2)
    assert page.read_text() == report.html()
    assert report.written == str(page)
    assert report.text() == f"wrote {page}: 11 nodes, 8 hyperarcs, 2 plans"
    plain = build_report(SATELLITE, plans=2)
    assert plain.written is None and plain.text() == "11 nodes, 8 hyperarcs, 2 plans"
    assert plain.as_dict() == report.as_dict()  # the document is the same, as before


def test_a_part_page_has_no_summary_so_its_text_is_the_file_alone(tmp_path: Path) -> None:
    # The part's report shares `page_text` with the product's: no summary, no ": ".
    page = tmp_path / "rect.html"
    report = build_report(RECTANGLE, out=page, samples=10)
    assert page.read_text() == report.html()
    assert report.text() == f"wrote {page}"
    assert build_report(RECTANGLE, samples=10).text() == ""


def test_a_bad_target_is_refused_before_the_work(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    def never(*args: Any, **kwargs: Any) -> Any:
        raise AssertionError("the report was built although its target was refused")

    monkeypatch.setattr("hyperarc.report.build._build", never)
    with pytest.raises(InputError, match=r"sat\.txt: expected an \.html file name"):
        build_report(SATELLITE, out=tmp_path / "sat.txt")
    with pytest.raises(InputError, match=r"output folder .* does not exist"):
        build_report(SATELLITE, out=tmp_path / "no" / "sat.html")
    with pytest.raises(TypeError, match=r"^out: expected"):
        build_report(SATELLITE, out=3)  # type: ignore[arg-type]
    assert list(tmp_path.iterdir()) == []


def test_the_cli_prints_the_reports_text_or_document(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    page = tmp_path / "cli.html"
    code, out, err = run(["report", str(SATELLITE), "--out", str(page), "--plans", "1"], capsys)
    assert (code, err) == (0, "")
    assert (
        out
        == build_report(SATELLITE, out=tmp_path / "lib.html", plans=1)
        .text()
        .replace("lib.html", "cli.html")
        + "\n"
    )
    code, out, _ = run(["report", str(SATELLITE), "--out", str(page), "--json"], capsys)
    assert code == 0 and out == json_text(build_report(SATELLITE).as_dict()) + "\n"
