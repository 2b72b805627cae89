"""A YAML boolean where the assembly file wants a number is refused, never read as 1 or 0.

Found by the session-5 QA round: ``clearance: true`` was priced as a clearance of 1.0 and
``depth: false`` kept as 0.0, both with exit 0.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from tests.cli_run import run

DOCUMENT = """parts: [A, B]
contacts:
  - {{parts: [A, B], free: [+z], {key}: {value}}}
"""


@pytest.mark.parametrize("key", ["clearance", "depth"])
@pytest.mark.parametrize("value", ["true", "false", "yes"])
def test_a_boolean_for_a_contact_number_is_refused_naming_the_field(
    key: str, value: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "a.yaml"
    path.write_text(DOCUMENT.format(key=key, value=value))
    code, out, err = run(["graph", str(path)], capsys)
    if value == "yes":  # YAML 1.2 core: 'yes' is text, refused as not a number
        assert code == 2 and f"contacts[0].{key}" in err
        return
    assert code == 2
    assert (
        err.strip() == f"hyperarc: error: {path}: contacts[0].{key}: expected a number, got {value}"
    )
    assert out == ""


def test_a_number_for_a_contact_clearance_is_still_read(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "a.yaml"
    path.write_text(DOCUMENT.format(key="clearance", value="2"))
    code, out, _ = run(["graph", str(path)], capsys)
    assert code == 0 and "2 parts" in out


@pytest.mark.parametrize(
    ("options", "place"),
    [
        ("{tolerance: -1}", "import_options.tolerance"),
        ("{deflection: 5}", "import_options.deflection"),
        ("{split: weird}", "import_options.split"),
        ("{resolution: 0}", "import_options.resolution"),
        ("{drop_small: 2}", "import_options.drop_small"),
        ("{tolerance: true}", "import_options.tolerance"),
    ],
)
def test_report_refuses_import_options_out_of_range_before_any_work(
    options: str, place: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "a.yaml"
    path.write_text(
        "parts: [A, B]\ncontacts:\n  - {parts: [A, B], free: [+z]}\n"
        f"source: a.stl\nimport_options: {options}\n"
    )
    out_file = tmp_path / "r.html"
    code, _, err = run(["report", str(path), "--out", str(out_file)], capsys)
    assert code == 2
    assert err.startswith(f"hyperarc: error: {path}: {place}: ") and err.count("\n") == 1
    assert not out_file.exists()
