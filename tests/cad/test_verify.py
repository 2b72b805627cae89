"""`hyperarc verify`: a plan replayed on the geometry, step by step."""

from __future__ import annotations

import json

from .shapes import clamp_and_block, write_scene


def test_the_first_plan_replays_collision_free(cli, tmp_path):
    scene = write_scene(clamp_and_block(), tmp_path / "clamp.glb")
    run = cli("verify", scene, "--json")
    assert run.code == 0, run.err
    data = json.loads(run.out)
    assert data["clear"] is True
    (step,) = data["steps"]
    # The block leaves the C-clamp through its opening, +x (or the clamp along -x).
    assert step["direction"] in {"+x", "-x"} and step["clear"]


def test_a_plan_from_an_edited_file_that_passes_through_a_part_fails_with_exit_1(cli, tmp_path):
    scene = write_scene(clamp_and_block(), tmp_path / "clamp.glb")
    native = tmp_path / "clamp.yaml"
    assert cli("import", scene, "--out", native).code == 0
    # Someone edits the file to say the block lifts out (+z) and only that way; on the
    # geometry +z runs through the clamp's upper arm.
    native.write_text("parts: [clamp, block]\ncontacts: [{parts: [block, clamp], free: [+z]}]\n")
    plan = "(clamp+block clamp|block (clamp) (block))"
    run = cli("verify", scene, "--model", native, "--plan", plan)
    assert run.code == 1, run.err
    assert "+z  hits clamp" in run.out and "COLLIDES" in run.out
    assert "1 colliding" in run.out


def test_verify_draws_an_exploded_view_a_picture_per_step_and_a_gif(cli, tmp_path):
    from PIL import Image

    from .shapes import stack

    scene = write_scene(stack(), tmp_path / "stack.glb")
    run = cli("verify", scene, "--draw", tmp_path / "pictures")
    assert run.code == 0, run.err
    folder = tmp_path / "pictures"
    names = sorted(p.name for p in folder.iterdir())
    assert names == ["disassembly.gif", "exploded.png", "step_01.png", "step_02.png"]
    assert run.out.splitlines()[-1] == f"pictures: 4 files in {folder}"
    for name in names[1:]:
        with Image.open(folder / name) as picture:
            assert picture.format == "PNG" and picture.size[0] == 1280
    with Image.open(folder / "disassembly.gif") as gif:
        assert gif.n_frames == 3  # one render per step (the step pictures), then the layout
    assert (folder / "step_01.png").read_bytes() != (folder / "step_02.png").read_bytes()
