"""`hyperarc import`, CAD files given to planning commands, and bad CAD files."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from hyperarc.readwrite import read_assembly

from .shapes import Body, box, stack, write_folder, write_scene

PEN = (
    Path(__file__).resolve().parents[2].parent
    / "shared/data/aplan-benchmark/001_bourjault_pen_simple/asm_bourjault_ballpoint.stp"
)


@pytest.mark.slow
def test_import_writes_an_editable_native_file_that_plans_like_the_cad_file(cli, tmp_path):
    out = tmp_path / "pen.yaml"
    run = cli("import", PEN, "--out", out, "--no-cache")
    assert run.code == 0, run.err
    assert "6 parts" in run.out and "head_001" in run.err  # the open body is named
    text = out.read_text()
    assert "# attachments: none derived from the geometry" in text
    assert "# fasteners: none recognised" in text
    assembly = read_assembly(out)
    assert assembly.n_parts == 6 and len(assembly.contacts) == 5
    from_file = json.loads(cli("graph", out, "--json").out)
    direct = cli("graph", PEN, "--json")
    assert direct.code == 0, direct.err
    from_cad = json.loads(direct.out)
    for key in ("parts", "nodes", "hyperarcs", "solution_trees"):
        assert from_file[key] == from_cad[key]
    assert from_cad["solution_trees"] > 0


def test_a_folder_of_meshes_is_one_part_per_file_and_plans(cli, tmp_path):
    folder = write_folder(stack(), tmp_path / "stack")
    run = cli("plans", folder, "--json")
    assert run.code == 0, run.err
    data = json.loads(run.out)
    # base, plate, cube stacked: first split off the cube (up) or the base (down).
    assert data["solution_trees"] == 2
    assert "cube" in data["plans"][0]["tree"]


def test_a_multi_body_file_keeps_the_body_names(cli, tmp_path):
    scene = write_scene(stack(), tmp_path / "stack.glb")
    out = tmp_path / "stack.yaml"
    assert cli("import", scene, "--out", out).code == 0
    assert set(read_assembly(out).parts) == {"base", "plate", "cube"}


def test_the_derived_model_is_cached_in_the_user_cache_keyed_by_options(cli, tmp_path):
    from hyperarc.cad.cache import cache_folder

    scene = write_scene(stack(), tmp_path / "stack.glb")
    out = tmp_path / "a.yaml"
    first = cli("import", scene, "--out", out)
    assert "derived in" in first.out
    assert len(list(cache_folder().glob("stack.glb." + "?" * 16 + ".json"))) == 1
    assert "from the cache" in cli("import", scene, "--out", out).out
    other = cli("import", scene, "--out", out, "--directions", "14")
    assert "derived in" in other.out  # other options: another cache entry
    assert len(list(cache_folder().glob("stack.glb." + "?" * 16 + ".json"))) == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.yaml", "stack.glb"]


def test_bad_cad_files_are_one_line_and_exit_2(cli, clean_error, tmp_path):
    not_mesh = tmp_path / "notes.stl"
    not_mesh.write_text("this is not a mesh\n")
    clean_error(cli("import", not_mesh, "--out", tmp_path / "x.yaml"), "notes.stl")
    empty = tmp_path / "empty.obj"
    empty.write_text("")
    clean_error(cli("graph", empty), "empty.obj", "empty")
    blank = tmp_path / "points.obj"  # vertices and no faces: an empty scene
    blank.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\n")
    clean_error(cli("graph", blank), "points.obj")
    single = tmp_path / "one.stl"
    box((0, 0, 0), (1, 1, 1)).export(single)
    clean_error(cli("graph", single), "one.stl", "single body")
    step = tmp_path / "broken.step"
    step.write_text("ISO-10303-21;\nHEADER;\nnonsense\n")
    clean_error(cli("import", step, "--out", tmp_path / "x.yaml"), "broken.step", "STEP")
    assert not (tmp_path / "x.yaml").exists()
    clean_error(
        cli("import", PEN, "--out", tmp_path / "x.yaml", "--directions", "7"), "--directions"
    )
    clean_error(cli("import", PEN, "--out", tmp_path / "x.yaml", "--tolerance", "0"), "--tolerance")


def test_an_open_body_is_a_warning_naming_it_and_the_import_goes_on(cli, tmp_path):
    bodies = stack()
    leaky = bodies[2].mesh.copy()
    leaky.update_faces(list(range(1, len(leaky.faces))))  # drop one triangle: a hole
    scene = write_scene((bodies[0], bodies[1], Body("cube", leaky)), tmp_path / "leaky.glb")
    run = cli("import", scene, "--out", tmp_path / "leaky.yaml")
    assert run.code == 0, run.err
    warnings = [line for line in run.err.splitlines() if "warning" in line]
    assert len(warnings) == 1 and "'cube'" in warnings[0] and "not watertight" in warnings[0]
    assert read_assembly(tmp_path / "leaky.yaml").n_parts == 3


@pytest.mark.slow
def test_the_library_loader_reads_cad_files_and_mesh_folders(tmp_path):
    from hyperarc import inputs

    folder = write_folder(stack(), tmp_path / "stack")
    assert set(inputs.load_assembly(folder).parts) == {"base", "plate", "cube"}
    assert inputs.load_assembly(PEN).n_parts == 6


def test_plan_choosing_commands_take_the_cad_file_too(cli):
    for command in (["best"], ["repair", "--replace", "button_001"]):
        run = cli(*command[:1], PEN, *command[1:])
        assert run.code == 0, (command, run.err)
        assert "button_001" in run.out
