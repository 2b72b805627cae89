"""Planning a CAD file directly plans what `hyperarc import` writes (issue 19 item 4):
fasteners kept as threads, groups and gravity, not the bare derived model."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from hyperarc.cad.replay import replay_cad
from hyperarc.inputs import load_assembly
from hyperarc.readwrite import read_assembly

from .bolted import bolted_joint

ROOT = Path(__file__).resolve().parents[2]
AS1 = ROOT / "tests" / "cad" / "corpus" / "as1_oc_214" / "as1-oc-214.stp"


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    where = tmp_path_factory.mktemp("joint")
    for body in bolted_joint():
        body.mesh.export(where / f"{body.name}.stl")
    return where


def hyperarc(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "hyperarc", *args], capture_output=True, text=True, timeout=600
    )


def test_loading_a_cad_folder_gives_the_imported_model(folder) -> None:
    direct = load_assembly(folder)
    assert direct.stability == "gravity" and direct.gravity_name == "-z"
    threads = sorted(
        (direct.parts[a.parts[0]], direct.parts[a.parts[1]])
        for a in direct.attachments
        if a.threaded
    )
    assert threads == [("nut_1", "bolt_1"), ("nut_2", "bolt_2")]


def test_verify_without_a_model_replays_the_imported_models_plan(folder) -> None:
    done = replay_cad(folder)
    assert any(a.threaded for a in done.graph.assembly.attachments)
    assert done.replay.clear
    assert [s.unscrew for s in done.replay.steps if s.unscrew]  # the nuts come off by turning


@pytest.mark.slow
def test_best_on_the_step_file_equals_best_on_its_imported_yaml(folder, tmp_path) -> None:
    yaml = tmp_path / "joint.yaml"
    assert hyperarc("import", str(folder), "--out", str(yaml)).returncode == 0
    pairs = [(str(folder), str(yaml)), (str(AS1), str(ROOT / "examples/as1_bolted/as1.yaml"))]
    for cad, native in pairs:
        runs = [hyperarc("best", path, "--cost", "complexity", "--json") for path in (cad, native)]
        assert all(r.returncode == 0 for r in runs), [r.stderr for r in runs]
        direct, imported = (json.loads(r.stdout)["plans"][0] for r in runs)
        assert direct["plan"] == imported["plan"] and direct["cost"] == imported["cost"], cad
        assert any(split["unscrew"] for split in direct["split"])
    assert read_assembly(yaml).parts == load_assembly(folder).parts
