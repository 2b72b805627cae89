"""An imported native file names its CAD model (`source`); `hyperarc report` draws it in 3D."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from hyperarc.readwrite import read_assembly
from hyperarc.readwrite.assembly_file import assembly_schema, assembly_source

CORPUS_PEN = Path(__file__).parent / "corpus/bourjault_pen_simple/asm_bourjault_ballpoint.stp"


@pytest.fixture(scope="module")
def imported_pen(tmp_path_factory) -> Path:
    """The corpus pen copied to model/pen.stp and imported to out/pen.yaml, once for the
    module (an import costs seconds; each test works on a copy of the folder)."""
    from hyperarc_qa_runner import run_cli  # tests/cad/conftest.py loads it

    folder = tmp_path_factory.mktemp("imported-pen")
    model = folder / "model"
    model.mkdir()
    step = model / "pen.stp"
    shutil.copy(CORPUS_PEN, step)
    out = folder / "out"
    out.mkdir()
    yaml = out / "pen.yaml"
    with pytest.MonkeyPatch.context() as patch:  # the import's derived model: not kept
        patch.setenv("XDG_CACHE_HOME", str(tmp_path_factory.mktemp("import-cache")))
        run = run_cli("import", step, "--out", yaml)
    assert run.code == 0, run.err
    return folder


def _imported(imported_pen: Path, tmp_path: Path) -> Path:
    """The imported pen's folder copied into tmp_path: tmp_path/model/pen.stp, imported to
    tmp_path/out/pen.yaml (``source: ../model/pen.stp``)."""
    for name in ("model", "out"):
        shutil.copytree(imported_pen / name, tmp_path / name)
    return tmp_path / "out" / "pen.yaml"


def _scene(html: str) -> dict:
    assert 'id="viewer-data"' in html
    return json.loads(html.split('id="viewer-data">', 1)[1].split("</script>", 1)[0])


def test_import_names_the_cad_file_relative_to_the_output_folder(cli, imported_pen, tmp_path):
    yaml = _imported(imported_pen, tmp_path)
    assert "source: ../model/pen.stp" in yaml.read_text()
    assert assembly_source(yaml) == yaml.parent / "../model/pen.stp"
    assert assembly_source(yaml).resolve() == (tmp_path / "model/pen.stp").resolve()
    assert read_assembly(yaml).n_parts == 6  # the key is part of the format


@pytest.mark.slow  # quick-tier budget (session 9): the full suite runs it
def test_the_report_of_an_imported_file_draws_every_part_of_its_source(cli, imported_pen, tmp_path):
    yaml = _imported(imported_pen, tmp_path)
    page = tmp_path / "pen.html"
    run = cli("report", yaml, "--out", page)
    assert run.code == 0, run.err
    assert "no 3D view" not in run.err
    scene = _scene(page.read_text())
    names = [p["name"] for p in scene["parts"]]
    assert names == list(read_assembly(yaml).parts)
    assert all(p["positions"] and p["indices"] for p in scene["parts"])
    assert scene["missing"] == [] and scene["plan"]  # the cheapest plan plays


def test_a_part_missing_from_the_source_is_named_and_the_rest_drawn(cli, imported_pen, tmp_path):
    yaml = _imported(imported_pen, tmp_path)
    text = yaml.read_text().replace("parts: [head_001,", "parts: [clip, head_001,", 1)
    text = text.replace("contacts:\n", "contacts:\n  - [clip, body_001]\n", 1)
    yaml.write_text(text)
    page = tmp_path / "pen.html"
    run = cli("report", yaml, "--out", page)
    assert run.code == 0, run.err
    html = page.read_text()
    assert "Not in the CAD source, so not drawn (1): clip." in html
    scene = _scene(html)
    drawn = {p["name"]: bool(p["positions"]) for p in scene["parts"]}
    assert drawn.pop("clip") is False
    assert len(drawn) == 6 and all(drawn.values())
    assert scene["missing"] == ["clip"]
    assert all(len(key) == 7 for move in scene["plan"] for key in move["keys"])


def test_a_missing_source_is_one_warning_line_and_the_report_without_the_viewer(
    cli, imported_pen, tmp_path
):
    yaml = _imported(imported_pen, tmp_path)
    (tmp_path / "model/pen.stp").unlink()
    page = tmp_path / "pen.html"
    run = cli("report", yaml, "--out", page)
    assert run.code == 0, run.err
    warnings = [line for line in run.err.splitlines() if "no 3D view" in line]
    assert len(warnings) == 1 and "pen.stp" in warnings[0] and "no such file" in warnings[0]
    assert "Traceback" not in run.err
    html = page.read_text()
    assert 'id="viewer-data"' not in html and "Plans" in html


def test_an_unreadable_source_is_a_warning_too(cli, imported_pen, tmp_path):
    yaml = _imported(imported_pen, tmp_path)
    (tmp_path / "model/pen.stp").write_text("not a STEP file\n")
    page = tmp_path / "pen.html"
    run = cli("report", yaml, "--out", page)
    assert run.code == 0, run.err
    assert sum("no 3D view" in line for line in run.err.splitlines()) == 1
    assert "Traceback" not in run.err and 'id="viewer-data"' not in page.read_text()


def test_a_file_without_source_reports_as_before(cli, imported_pen, tmp_path):
    yaml = _imported(imported_pen, tmp_path)
    lines = [ln for ln in yaml.read_text().splitlines() if not ln.startswith("source:")]
    yaml.write_text("\n".join(lines) + "\n")
    assert assembly_source(yaml) is None
    page = tmp_path / "pen.html"
    run = cli("report", yaml, "--out", page)
    assert run.code == 0 and run.err == "", run.err
    assert 'id="viewer-data"' not in page.read_text()


def test_the_schema_has_source(cli):
    assert assembly_schema()["properties"]["source"]["anyOf"][0]["type"] == "string"
    run = cli("schema")
    assert run.code == 0, run.err
    assert "source" in json.loads(run.out)["properties"]


def test_a_part_group_is_drawn_as_its_members_meshes():
    from types import SimpleNamespace

    import numpy as np

    from hyperarc.cad.bodies import Body
    from hyperarc.model.assembly import Assembly, PartGroup
    from hyperarc.report.viewer import part_bodies

    def tri(x: float) -> SimpleNamespace:
        return SimpleNamespace(vertices=np.eye(3) + x, faces=np.array([[0, 1, 2]]))

    bodies = [Body("a", tri(0)), Body("b", tri(5)), Body("c", tri(9))]
    assembly = Assembly(parts=("g", "c", "lost"), groups=(PartGroup("g", ("a", "b")),))
    drawn = {b.name: b.mesh for b in part_bodies(bodies, assembly)}
    assert set(drawn) == {"g", "c"}  # "lost" has no body
    assert len(drawn["g"].vertices) == 6
    assert drawn["g"].faces.tolist() == [[0, 1, 2], [3, 4, 5]]


@pytest.mark.slow  # quick-tier budget (session 9): the full suite runs it
def test_the_report_reads_the_source_with_the_options_import_used(cli, tmp_path, monkeypatch):
    """`import_options` keeps what import was given (tolerance, directions), so the report's
    re-import is the same model, not one with the defaults."""
    import hyperarc.cad.model as cad_model

    model = tmp_path / "model"
    model.mkdir()
    step = model / "pen.stp"
    shutil.copy(CORPUS_PEN, step)
    yaml = tmp_path / "pen.yaml"
    run = cli("import", step, "--out", yaml, "--tolerance", "0.001", "--directions", "14")
    assert run.code == 0, run.err
    assert "import_options: {tolerance: 0.001, directions: 14," in yaml.read_text()
    seen = []
    real = cad_model.import_cad

    def spy(path, options=None, **kwargs):
        seen.append(options)
        return real(path, options, **kwargs)

    monkeypatch.setattr(cad_model, "import_cad", spy)
    run = cli("report", yaml, "--out", tmp_path / "pen.html")
    assert run.code == 0, run.err
    assert "no 3D view" not in run.err
    assert seen and all(o.tolerance == 0.001 and o.directions == 14 for o in seen)
    assert read_assembly(yaml).n_parts == 6


def test_a_bad_import_option_is_one_line_naming_the_file_and_the_key(cli, imported_pen, tmp_path):
    yaml = _imported(imported_pen, tmp_path)
    text = yaml.read_text()
    yaml.write_text(text.replace("import_options: {tolerance:", "import_options: {tolerence:"))
    run = cli("report", yaml, "--out", tmp_path / "pen.html")
    assert run.code == 2
    assert str(yaml) in run.err and "import_options.tolerence" in run.err
    assert len(run.err.strip().splitlines()) == 1 and not (tmp_path / "pen.html").exists()
