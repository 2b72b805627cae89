"""`import --json` and `verify --json` validate against ``hyperarc schema --output
import|verify`` (here, where every test has its own user cache folder)."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest
from tests.cli_run import run

from .shapes import stack, write_folder

#: The output names whose schemas these tests check on real runs.
CHECKED = {"import", "verify"}


def _schema(name: str, capsys: pytest.CaptureFixture[str]) -> dict:
    code, out, err = run(["schema", "--output", name], capsys)
    assert code == 0, err
    return json.loads(out)


def test_import_json_validates_and_says_what_the_text_says(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = write_folder(stack(), tmp_path / "stack")
    out = tmp_path / "stack.yaml"
    code, text, err = run(["import", str(folder), "--out", str(out), "--json"], capsys)
    assert code == 0, err
    document = json.loads(text)
    jsonschema.validate(document, _schema("import", capsys))
    assert document["written"] == str(out) and out.is_file()
    assert document["parts"] == 3 and document["fastener_mode"] == "keep"
    code, text, err = run(["import", str(folder), "--out", str(out)], capsys)
    assert code == 0, err
    assert f"  contacts        {document['contacts']}" in text.splitlines()
    assert "derived from the cache" in text and document["cached"] is False


def test_verify_json_validates_against_its_schema(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = write_folder(stack(), tmp_path / "stack")
    code, text, err = run(["verify", str(folder), "--json"], capsys)
    assert code == 0, err
    document = json.loads(text)
    jsonschema.validate(document, _schema("verify", capsys))
    assert document["clear"] is True and len(document["steps"]) == 2
