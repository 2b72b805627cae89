"""QA: `hyperarc peg` options out of range, far-away starts, drawings onto folders."""

from __future__ import annotations

import json

import pytest


def test_peg_json_has_bands_with_labels_and_outputs(cli) -> None:
    run = cli("peg", "--json")
    assert run.code == 0, run.err
    data = json.loads(run.out)
    assert {b["label"] for b in data["output_bands"]} == {"missed-left", "inserted", "missed-right"}
    for band in data["input_bands"]:
        low, high = band["interval"]
        assert low < high and band["label"] and band["outputs"]


@pytest.mark.parametrize(
    ("args", "flag"),
    [
        (["--width", "0"], "--width"),
        (["--width", "2", "--hole", "1.5"], "--hole"),
        (["--mu", "-1"], "--mu"),
        (["--mu", "nan"], "--mu"),
        (["--cone", "90"], "--cone"),
        (["--cone", "-1"], "--cone"),
        (["--direction", "85"], "--direction"),
        (["--height", "0"], "--height"),
        (["--span", "0.5"], "--span"),
        (["--chamfer", "1"], "--chamfer"),
    ],
)
def test_peg_out_of_range_options_get_one_line(cli, clean_error, args, flag) -> None:
    clean_error(cli("peg", *args, "--json"), flag)


@pytest.mark.parametrize("height", ["1e8", "1e300"])
def test_peg_start_far_above_the_walls_is_bad_input_not_a_crash(cli, clean_error, height) -> None:
    # the workspace walls end at a finite height; a start above them flew out of the
    # workspace and raised RuntimeError("the peg left the workspace").
    clean_error(cli("peg", "--height", height, "--json"), "--height")


def test_peg_huge_workspace_does_not_silently_lose_the_inserted_band(cli) -> None:
    # --span 1e300 used to print a map with no "inserted" band at all (exit 0).
    run = cli("peg", "--span", "1e300", "--json")
    if run.code == 0:
        labels = {b["label"] for b in json.loads(run.out)["output_bands"]}
        assert "inserted" in labels
    else:
        assert run.code == 2 and "--span" in run.err and "Traceback" not in run.err


def test_peg_high_but_valid_start_still_works(cli) -> None:
    run = cli("peg", "--height", "1000", "--json")
    assert run.code == 0, run.err
    labels = [b["label"] for b in json.loads(run.out)["output_bands"]]
    assert labels == ["missed-left", "inserted", "missed-right"]


def test_peg_draw_onto_a_file_is_a_clean_error(cli, clean_error, tmp_path) -> None:
    target = tmp_path / "pictures"
    target.write_text("not a folder")
    clean_error(cli("peg", "--draw", target), "pictures")


def test_peg_draw_where_a_picture_name_is_a_folder(cli, clean_error, tmp_path) -> None:
    (tmp_path / "peg_map.png").mkdir()
    clean_error(cli("peg", "--draw", tmp_path), "peg_map.png")


@pytest.mark.parametrize(
    ("direction", "x0", "thetas"),
    [(1.0, 0.6758, (0.5, 1.9)), (32.0, 0.0707, (31.1, 32.9))],
)
def test_peg_map_keeps_a_band_narrower_than_its_sampling_grid(direction, x0, thetas) -> None:
    # Frictionless peg, hole 2 (clearance c = 0.5), chamfer h = 0.1875, cone +-1 deg, z0 = 1:
    # starts in [c + h - tan(direction + 1deg), c + h - tan(direction - 1deg)] can land on the
    # chamfer (inserted) or on the flat (slides away: missed-right). That band is narrower
    # than the x0 grid, and the map jumped straight from {inserted} to {missed-right}
    # (found by tests/peg's hypothesis test, which failed intermittently).
    import math

    from hyperarc.manipulation import peg

    setup = peg.PegSetup(hole_width=2.0, chamfer=0.1875, mu=0.0)
    move = peg.CompliantMove(math.radians(direction), math.radians(1.0), 1.0)
    reached = {peg.simulate_direction(setup, x0, 1.0, math.radians(t)).label for t in thetas}
    assert reached == {"inserted", "missed-right"}  # the mechanics, independent of the map
    for grid in (61, 121):
        symbolic = peg.peg_map(setup, move, grid=grid)
        band = next(b for b in symbolic.inputs if b.set.contains(x0))
        assert reached <= symbolic.codes(band), grid
        edge = setup.clearance + setup.chamfer - math.tan(move.direction + move.cone)
        assert any(abs(peg.ends(b)[0] - edge) < 1e-6 for b in symbolic.inputs), grid


@pytest.mark.parametrize(
    ("args", "flag"),
    [
        (["--height", "1e-12"], "--height"),
        (["--chamfer", "0.999999999", "--depth", "1"], "--chamfer"),
        (["--width", "1", "--hole", "1.0000000001"], "--hole"),
    ],
)
def test_peg_features_below_the_contact_tolerance_are_bad_input(cli, clean_error, args, flag):
    # each of these made the peg miss every surface: RuntimeError("the peg left the workspace")
    clean_error(cli("peg", *args, "--json"), flag)


@pytest.mark.parametrize(
    "args", [["--height", "1e-5"], ["--chamfer", "0.9999", "--depth", "1"], ["--hole", "1.0001"]]
)
def test_peg_small_but_resolvable_features_still_work(cli, args) -> None:
    run = cli("peg", *args, "--json")
    assert run.code == 0, run.err
    assert "inserted" in {b["label"] for b in json.loads(run.out)["output_bands"]}
