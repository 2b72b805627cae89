"""The `hyperarc feeder` and `hyperarc configmap` commands: happy paths and error paths."""

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest
from tests.cli_run import run_redirected

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "parts"


class Result:
    def __init__(self, returncode: int, stdout: str, stderr: str) -> None:
        self.returncode, self.stdout, self.stderr = returncode, stdout, stderr


def run(*args: str) -> Result:
    """Run the CLI in this process (fast); `test_error_in_a_real_process` checks a subprocess."""
    return Result(*run_redirected(list(args)))


def test_error_in_a_real_process(tmp_path):
    part = tmp_path / "part.yaml"
    part.write_text("vertices: [[0, 0], [2, 2], [2, 0], [0, 2]]\n")
    r = subprocess.run(
        [sys.executable, "-m", "hyperarc", "feeder", str(part)],
        capture_output=True,
        text=True,
        check=False,
        timeout=120,
    )
    assert r.returncode == 2
    assert len(r.stderr.strip().splitlines()) == 1 and "edges cross" in r.stderr


def test_feeder_json_has_the_issue_keys():
    r = run("feeder", str(EXAMPLES / "l_bracket.yaml"), "--angles", "40", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["fences"]
    for f in out["fences"]:
        assert set(f) >= {"push_angle", "side", "length"}
        assert 0 <= f["push_angle"] < 2 * math.pi
        assert f["side"] in ("left", "right")
        assert f["length"] > 0
    low, high = out["final_orientation"]
    assert 0 <= high - low <= math.radians(5)


@pytest.mark.slow
def test_feeder_ideal_text_and_drawings(tmp_path, monkeypatch):
    import hyperarc.drawing.feeder as feeder_drawing

    calls = []

    def fake_draw_feeder(path, part, fences, conveyor=None, **kw):
        # The simulator engineer's picture simulates parts (slow; tested in tests/simulation):
        # here only the wiring is checked.
        calls.append((part.name, len(fences), kw.get("final_orientation")))
        Path(path).write_bytes(b"\x89PNG stub")

    monkeypatch.setattr(feeder_drawing, "draw_feeder", fake_draw_feeder)
    r = run(
        "feeder",
        str(EXAMPLES / "rectangle.yaml"),
        "--ideal",
        "--angles",
        "20",
        "--draw",
        str(tmp_path / "pics"),
    )
    assert r.returncode == 0, r.stderr
    assert "final orientation" in r.stdout and "length ideal" in r.stdout
    made = sorted(p.name for p in (tmp_path / "pics").iterdir())
    assert {
        "configmap_fence1.png",
        "configmap_product.png",
        "feeder_search_tree.png",
        "feeder_layout.png",
    } <= set(made)
    for name in made:
        assert (tmp_path / "pics" / name).read_bytes()[:4] == b"\x89PNG"
    assert len(calls) == 1 and calls[0][0] == "rectangle" and calls[0][2] is not None


def test_configmap_writes_the_picture(tmp_path):
    out = tmp_path / "map.png"
    r = run("configmap", str(EXAMPLES / "pinwheel.yaml"), "--push-angle", "140", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize(
    ("part_text", "args", "words"),
    [
        ("vertices: [[0, 0], [2, 2], [2, 0], [0, 2]]\n", [], "edges cross"),
        ("vertices: [[0, 0], [1, 1], [2, 2]]\n", [], "one line"),
        # qa (session 10): an assembly file here said only "vertices: missing"
        ("parts: [A, B]\ncontacts: []\n", [], "expected a part file (vertices), got an assembly"),
        (None, ["--fence-length", "10"], "too short"),
        (None, ["--min-angle", "60", "--max-angle", "30"], "impossible angle limits"),
        (None, ["--friction-angle", "89"], "impossible angle limits"),
    ],
)
@pytest.mark.parametrize("command", ["feeder", "configmap"])
def test_bad_input_is_one_line_exit_2_and_no_file(tmp_path, part_text, args, words, command):
    if part_text is None:
        part = EXAMPLES / "rectangle.yaml"
    else:
        part = tmp_path / "part.yaml"
        part.write_text(part_text)
    out = tmp_path / "map.png"
    pics = tmp_path / "pics"
    extra = (
        ["--push-angle", "150", "--out", str(out)]
        if command == "configmap"
        else ["--draw", str(pics)]
    )
    r = run(command, str(part), *args, *extra)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and words in lines[0], r.stderr
    assert "Traceback" not in r.stderr
    assert not out.exists()
    assert not pics.exists()


def test_unusable_push_angle_is_rejected(tmp_path):
    out = tmp_path / "m.png"
    r = run("configmap", str(EXAMPLES / "rectangle.yaml"), "--push-angle", "0", "--out", str(out))
    assert r.returncode == 2 and "--push-angle" in r.stderr and not out.exists()


def test_angles_reduce_whole_turns_and_pictures_need_a_known_format(tmp_path):
    plain = json.loads(
        run("feeder", str(EXAMPLES / "rectangle.yaml"), "--angles", "20", "--json").stdout
    )
    # 1e20 deg is a whole number of degrees: 1e20 mod 360 = 280, the same belt as -80 deg.
    huge = run(
        "feeder",
        str(EXAMPLES / "rectangle.yaml"),
        "--angles",
        "20",
        "--belt-angle",
        "1e20",
        "--json",
    )
    same = run(
        "feeder",
        str(EXAMPLES / "rectangle.yaml"),
        "--angles",
        "20",
        "--belt-angle",
        "-80",
        "--json",
    )
    assert huge.returncode == 0 and same.returncode == 0
    a, b = json.loads(huge.stdout)["fences"], json.loads(same.stdout)["fences"]
    assert [f["side"] for f in a] == [f["side"] for f in b]
    for f, g in zip(a, b, strict=True):
        assert math.isclose(f["push_angle"], g["push_angle"], abs_tol=1e-9)
    assert len(plain["fences"]) == len(json.loads(same.stdout)["fences"])
    target = tmp_path / "map.txt"
    r = run(
        "configmap", str(EXAMPLES / "rectangle.yaml"), "--push-angle", "200", "--out", str(target)
    )
    assert r.returncode == 2 and "map.txt" in r.stderr and "format" in r.stderr
    assert not target.exists()


def test_configmap_accepts_only_the_picture_formats_its_help_names(tmp_path):
    # matplotlib writes .raw (and .ps, .eps, ...) too, but the help promises PNG, SVG or PDF.
    target = tmp_path / "cm.raw"
    r = run(
        "configmap", str(EXAMPLES / "l_bracket.yaml"), "--push-angle", "200", "--out", str(target)
    )
    assert r.returncode == 2
    assert "unknown picture format '.raw' (expected one of png, svg, pdf)" in r.stderr
    assert "Traceback" not in r.stderr and not target.exists()
