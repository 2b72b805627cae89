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


def test_verify_of_a_model_with_no_plan_is_nothing_found_exit_1_with_the_reason(
    capsys: pytest.CaptureFixture[str],
) -> None:
    # The corpus model whose parts were exported on top of each other: no plan exists.
    # "Nothing found" is exit 1 with the reason, as in best and plans; not bad input (2).
    corpus = Path(__file__).parent / "corpus" / "multiple_shapes_at_root"
    path = next(corpus.glob("*.stp"))
    code, text, _ = run(["verify", str(path)], capsys)
    assert code == 1
    assert f"{path}: no assembly plan to replay" in text.splitlines()[0]
    assert "dead end" in text and "Part_2" in text
    code, text, _ = run(["verify", str(path), "--json"], capsys)
    assert code == 1
    document = json.loads(text)
    jsonschema.validate(document, _schema("verify", capsys))
    assert document["plan"] is None and document["clear"] is False and document["steps"] == []
    assert document["no_plan_reasons"] and "no assembly plan" in document["reason"]
