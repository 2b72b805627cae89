"""`plans`, `explain`, `draw`, `best` and `replan` as one library call each on the path the
command got (`hyperarc.assembling`, issue 20.1): the call on the path gives the report of the
product read first; `draw` refuses a bad picture name before the product is read; the CLI
prints exactly the call's report."""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import pytest
from tests.cli_run import run
from tests.documents import timeless

import hyperarc
from hyperarc.assembling import (
    best_product_plans,
    draw_product_graph,
    explain_product,
    product_plans,
)
from hyperarc.cli.common import json_text
from hyperarc.drawing.andor import draw_product
from hyperarc.errors import InputError
from hyperarc.plans.graph_reports import explain_report, plans_report
from hyperarc.plans.select import plan_best

SATELLITE = Path(__file__).resolve().parents[1] / "examples" / "satellite.yaml"
needs_dot = pytest.mark.skipif(shutil.which("dot") is None, reason="needs Graphviz's dot")


@pytest.fixture(scope="module")
def satellite() -> hyperarc.Assembly:
    return hyperarc.load_assembly(SATELLITE)


def test_plans_and_explain_on_the_path_are_the_reports_of_the_product_read_first(
    satellite: hyperarc.Assembly,
) -> None:
    source = str(SATELLITE)
    expected = plans_report(satellite, limit=2, sequences=1, source=source).as_dict()
    assert product_plans(SATELLITE, limit=2, sequences=1).as_dict() == expected
    assert product_plans(source, limit=2, sequences=1).as_dict() == expected
    expected = explain_report(satellite, "FPM", source=source).as_dict()
    assert explain_product(SATELLITE, "FPM").as_dict() == expected
    # An Assembly names itself: no path to name it by.
    assert explain_product(satellite).as_dict() == explain_report(satellite).as_dict()


def test_best_and_replan_on_the_path_are_plan_best_of_the_product(
    satellite: hyperarc.Assembly,
) -> None:
    expected = plan_best(satellite, "entropy", k=2).as_dict()
    assert timeless(best_product_plans(SATELLITE, "entropy", k=2).as_dict()) == timeless(expected)
    expected = plan_best(satellite, state="FP,M,A,B").as_dict()
    got = best_product_plans(str(SATELLITE), state="FP,M,A,B").as_dict()
    assert timeless(got) == timeless(expected)


def test_a_path_that_cannot_be_read_is_the_files_error(tmp_path: Path) -> None:
    missing = tmp_path / "missing.yaml"
    for call in (product_plans, explain_product, best_product_plans):
        with pytest.raises(InputError, match=r"missing\.yaml"):
            call(missing)
    with pytest.raises(InputError, match=r"^contacts: only applies to a product read"):
        product_plans(hyperarc.load_assembly(SATELLITE), contacts=tmp_path / "c.yaml")


def test_draw_refuses_a_bad_picture_name_before_reading_the_product(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    def never(*args: Any, **kwargs: Any) -> Any:
        raise AssertionError("the product was read although the picture name was refused")

    monkeypatch.setattr("hyperarc.assembling.plans.read_product", never)
    with pytest.raises(InputError, match=r"graph\.gif"):
        draw_product_graph(SATELLITE, tmp_path / "graph.gif")
    with pytest.raises(TypeError, match=r"^out: expected"):
        draw_product_graph(SATELLITE, 3)  # type: ignore[arg-type]
    assert list(tmp_path.iterdir()) == []


@needs_dot
def test_draw_on_the_path_draws_what_draw_product_draws(
    satellite: hyperarc.Assembly, tmp_path: Path
) -> None:
    drawing = draw_product_graph(SATELLITE, tmp_path / "a.svg")
    expected = draw_product(satellite, tmp_path / "b.svg", source=str(SATELLITE))
    assert (drawing.nodes, drawing.source) == (expected.nodes, expected.source)
    assert drawing.path == str(tmp_path / "a.svg")
    assert (tmp_path / "a.svg").read_bytes() == (tmp_path / "b.svg").read_bytes()


def test_the_cli_prints_the_calls_report(capsys: pytest.CaptureFixture[str]) -> None:
    file = str(SATELLITE)
    code, out, err = run(["explain", file, "--node", "FPM", "--json"], capsys)
    assert (code, err) == (0, "")
    assert out == json_text(explain_product(SATELLITE, "FPM").as_dict()) + "\n"
    code, out, _ = run(["plans", file, "--limit", "2"], capsys)
    assert code == 0
    assert out.splitlines() == list(product_plans(SATELLITE, limit=2).text_lines())
    code, out, _ = run(["replan", file, "--state", "FP,M,A,B", "--json"], capsys)
    expected = best_product_plans(SATELLITE, state="FP,M,A,B").as_dict()
    assert code == 0 and timeless(json.loads(out)) == timeless(expected)
