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
