"""`--accuracy`: the positioning device's accuracy for the entropy cost, on every command that
takes `--cost` (best, replan, repair, report, batch), and its refusals (issue 23 item 2)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from hyperarc.cli import main
from hyperarc.errors import InputError
from hyperarc.plans.costs import PositionalEntropy, check_accuracy, resolve_cost

# A peg in a hole: x and y fitted (free only +z), clearance 0.025.
PEG = {
    "parts": ["peg", "hole"],
    "contacts": [{"parts": ["peg", "hole"], "free": ["+z"], "clearance": 0.025}],
}
# Accuracy 0.05 against clearance 0.025: one bit on each of the two fitted axes.
BITS = 2 * math.log2(0.05 / 0.025)


def _run(argv: list[str], capsys) -> tuple[int, str, str]:
    code = 0
    try:
        main(argv)
    except SystemExit as stop:
        code = int(stop.code or 0)
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.fixture
def peg(tmp_path: Path) -> Path:
    path = tmp_path / "peg.yaml"
    path.write_text(json.dumps(PEG))
    return path


def test_the_library_parameter_sets_the_entropy_cost_accuracy() -> None:
    assert resolve_cost("entropy", accuracy=0.05) == PositionalEntropy(accuracy=0.05)
    assert resolve_cost("entropy:clearance=0.02", accuracy=0.3) == PositionalEntropy(
        accuracy=0.3, clearance=0.02
    )
    assert resolve_cost(PositionalEntropy(), accuracy=0.2).accuracy == 0.2


@pytest.mark.parametrize(
    ("spec", "accuracy", "message"),
    [
        ("entropy", 0.0, "accuracy: expected a finite number > 0, got 0.0"),
        ("entropy", -1.0, "expected a finite number > 0, got -1.0"),
        ("entropy", math.inf, "expected a finite number > 0, got inf"),
        ("entropy", math.nan, "expected a finite number > 0, got nan"),
        ("operations", 0.1, "the cost 'operations' has no device accuracy"),
        ("complexity:contact=2", 0.1, "the cost 'complexity' has no device accuracy"),
        ("weights.yaml", 0.1, "the cost 'weights.yaml' has no device accuracy"),
        ("entropy:accuracy=0.2", 0.1, "given twice, here and in the cost 'entropy:accuracy=0.2'"),
    ],
)
def test_an_accuracy_that_cannot_apply_is_refused(spec: str, accuracy: float, message: str) -> None:
    with pytest.raises(InputError) as caught:
        check_accuracy(spec, accuracy)
    assert caught.value.parameters == ("accuracy",)
    assert message in str(caught.value)


def test_best_takes_the_accuracy(peg: Path, capsys) -> None:
    code, out, _ = _run(
        ["best", str(peg), "--cost", "entropy", "--accuracy", "0.05", "--json"], capsys
    )
    assert code == 0
    document = json.loads(out)
    assert document["plans"][0]["cost"] == pytest.approx(BITS)
    assert document["cost_model"]["accuracy"] == 0.05
    # The same figure as the cost setting: the two spellings are one parameter.
    code, out, _ = _run(["best", str(peg), "--cost", "entropy:accuracy=0.05", "--json"], capsys)
    assert json.loads(out)["plans"][0]["cost"] == pytest.approx(BITS)


def test_replan_takes_the_accuracy(peg: Path, capsys) -> None:
    argv = ["replan", str(peg), "--state", "peg,hole", "--cost", "entropy", "--accuracy", "0.05"]
    code, out, _ = _run([*argv, "--json"], capsys)
    assert code == 0
    assert json.loads(out)["plans"][0]["cost"] == pytest.approx(BITS)


def test_repair_takes_the_accuracy(peg: Path, capsys) -> None:
    argv = ["repair", str(peg), "--replace", "peg", "--best", "--cost", "entropy"]
    code, out, _ = _run([*argv, "--accuracy", "0.05", "--json"], capsys)
    assert code == 0
    assert json.loads(out)["best"]["cost"] == pytest.approx(2 * BITS)  # out and back in


def test_report_takes_the_accuracy(peg: Path, tmp_path: Path, capsys) -> None:
    page = tmp_path / "peg.html"
    argv = ["report", str(peg), "--out", str(page), "--cost", "entropy", "--accuracy", "0.05"]
    code, _, err = _run(argv, capsys)
    assert code == 0, err
    assert f"cost {BITS:g}" in page.read_text(encoding="utf-8")
    other = tmp_path / "other.html"
    argv = ["report", str(peg), "--out", str(other), "--cost", "entropy", "--accuracy", "0.4"]
    assert _run(argv, capsys)[0] == 0
    assert f"cost {BITS:g}" not in other.read_text(encoding="utf-8")  # 0.4: 8 bits


def test_the_batch_library_call_takes_the_accuracy(peg: Path) -> None:
    from hyperarc.batch import plan_batch

    (row,) = plan_batch([peg], workers=0, cost="entropy", accuracy=0.05).rows
    assert row.best_cost == pytest.approx(BITS)
    with pytest.raises(InputError, match="has no device accuracy"):  # once, before any product
        plan_batch([peg], workers=0, cost="operations", accuracy=0.05)


@pytest.mark.slow  # starts a Dask worker (~20 s)
def test_batch_takes_the_accuracy(peg: Path, tmp_path: Path, capsys) -> None:
    pyarrow_parquet = pytest.importorskip("pyarrow.parquet")
    table = tmp_path / "rows.parquet"
    argv = ["batch", str(peg), "--out", str(table), "--workers", "1", "--cost", "entropy"]
    code, _, err = _run([*argv, "--accuracy", "0.05"], capsys)
    assert code == 0, err
    rows = pyarrow_parquet.read_table(table).to_pylist()
    assert rows[0]["best_cost"] == pytest.approx(BITS)


@pytest.mark.parametrize(
    "command",
    [
        ["best", "{peg}"],
        ["replan", "{peg}", "--state", "peg,hole"],
        ["repair", "{peg}", "--replace", "peg", "--best"],
        ["report", "{peg}", "--out", "{out}/r.html"],
        ["batch", "{peg}", "--out", "{out}/r.parquet", "--workers", "1"],
    ],
)
@pytest.mark.parametrize(
    ("options", "expected"),
    [
        (["--cost", "entropy", "--accuracy", "0"], "--accuracy: expected a finite number > 0"),
        (["--cost", "operations", "--accuracy", "0.1"], "--accuracy: the cost 'operations' has no"),
        (
            ["--cost", "entropy:accuracy=0.2", "--accuracy", "0.1"],
            "--accuracy: the device accuracy is given twice",
        ),
    ],
)
def test_every_command_refuses_a_bad_accuracy_in_one_line(
    command: list[str], options: list[str], expected: str, peg: Path, tmp_path: Path, capsys
) -> None:
    argv = [a.format(peg=peg, out=tmp_path) for a in command] + options
    code, _, err = _run(argv, capsys)
    assert code == 2
    assert expected in err
    assert len(err.strip().splitlines()) == 1
    assert "Traceback" not in err
    assert not list(tmp_path.glob("r.*"))  # nothing written
