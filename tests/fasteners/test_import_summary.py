"""The import summary (text and --json) describes the file written: with --fasteners attach
the fasteners are no parts of it, so neither are their contacts, fits, blocking or threads
(QA round, session 5)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from hyperarc.cad.commands import import_to_native

from .bolted import bolted_joint

AS1 = Path(__file__).parents[1] / "cad" / "corpus" / "as1_oc_214" / "as1-oc-214.stp"


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    where = tmp_path_factory.mktemp("joint")
    for body in bolted_joint():
        body.mesh.export(where / f"{body.name}.stl")
    return where


def _written(path: Path) -> dict:
    return yaml.safe_load(path.read_text())


def _blocking_pairs(doc: dict) -> int:
    return sum(len(hits) for rows in doc.get("blocking", {}).values() for hits in rows.values())


def test_attach_counts_what_the_file_holds(folder, tmp_path) -> None:
    out = tmp_path / "attached.yaml"
    report = import_to_native(folder, out, fasteners="attach", use_cache=False)
    doc, written = report.as_dict(), _written(out)
    assert written["parts"] == ["bracket", "plate"]
    assert doc["parts"] == 2
    assert doc["contacts"] == len(written["contacts"]) == 1
    assert doc["blocking_pairs"] == _blocking_pairs(written)
    assert doc["threads"] == 0  # the bolts and nuts became attachments, no thread is written
    assert doc["attachments"] == len(written["attachments"]) == 2
    assert doc["fasteners"] == {"bolt": 2, "nut": 2}  # what was recognised stays said
    text = report.text()
    assert "  contacts        1\n" in text
    assert "  fasteners       2 bolts, 2 nuts (attach; threads 0, attachments 2)\n" in text


def test_keep_counts_are_unchanged(folder, tmp_path) -> None:
    out = tmp_path / "kept.yaml"
    report = import_to_native(folder, out, use_cache=False)
    doc, written = report.as_dict(), _written(out)
    assert doc["contacts"] == len(written["contacts"]) == 9
    assert doc["threads"] == doc["attachments"] == 2
    assert "  fasteners       2 bolts, 2 nuts (keep; threads 2)\n" in report.text()


@pytest.mark.slow
def test_as1_attach_summary_is_the_file_written(tmp_path) -> None:
    out = tmp_path / "a.yaml"
    done = subprocess.run(
        [sys.executable, "-m", "hyperarc", "import", str(AS1), "--fasteners", "attach", "--out",
         str(out), "--json"],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    doc, written = json.loads(done.stdout), _written(out)
    assert doc["parts"] == len(written["parts"]) == 4
    assert doc["contacts"] == len(written["contacts"]) == 4
    assert doc["clearance_fits"] == []  # the fits were nut_1 / nut_2 in rod_1: nuts are gone
    assert doc["threads"] == 0 and doc["attachments"] == len(written["attachments"]) == 8
    assert doc["blocking_pairs"] == _blocking_pairs(written)
