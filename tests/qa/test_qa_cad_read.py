"""Hostile round 3 (../shared/qa/hostile-round3.md), the reading side of CAD import: each
reproducer's own input, and the contract — one line on stderr naming the file (or option) and
what was expected, exit 2, no traceback, no file written, nothing beside the input.

T2 (NaN vertex, far-apart bodies), O3 (NaN/inf STL vertices), M1 (truncated / huge-header STL,
random bytes), M2 (OFF/PLY header claims, OBJ face index), M5 (renaming collisions), S5
(unreadable mesh-folder entries), P2 (cache beside the input); and the STEP conversion's
time and memory limits (issue 18 item 1).
"""

from __future__ import annotations

import os
import struct
from pathlib import Path

import pytest

pytest.importorskip("trimesh")

CORPUS = Path(__file__).resolve().parents[1] / "cad" / "corpus"


@pytest.fixture(autouse=True)
def _user_cache(tmp_path_factory, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path_factory.mktemp("cache")))


def cubes(name: Path, n: int, spacing: float = 1.0, x0: float = 0.0) -> Path:
    """The round's `cubes.py FILE.stl N [SPACING] [X0]`, byte for byte: one binary STL with
    N unit cubes in a row along x, the first at x = X0."""

    def cube(x: float):
        v = [(x + a, b, c) for a in (0, 1) for b in (0, 1) for c in (0, 1)]
        quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
        return [t for a, b, c, d in quads for t in ((v[a], v[b], v[c]), (v[a], v[c], v[d]))]

    tris = [t for k in range(n) for t in cube(x0 + k * spacing)]
    out = bytearray(80) + struct.pack("<I", len(tris))
    for t in tris:
        out += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *p) for p in t) + b"\0\0"
    name.write_bytes(bytes(out))
    return name


def _only(folder: Path, *names: str) -> None:
    assert sorted(p.name for p in folder.iterdir()) == sorted(names)


# --------------------------------------------------------------------------- T2
NAN_OBJ = (
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n"
    "v 5 0 0\nv 6 0 0\nv 5 1 0\nv 5 0 1\nf 5 6 7\nf 5 6 8\nf 5 7 8\nf 6 7 8\n"
)


@pytest.mark.parametrize("command", ["import", "graph"])
def test_t2_an_obj_with_a_nan_vertex_is_one_line(cli, clean_error, tmp_path, command) -> None:
    nan = tmp_path / "nan.obj"
    nan.write_text(NAN_OBJ)
    args = ["--out", tmp_path / "a.yaml"] if command == "import" else []
    clean_error(cli(command, nan, *args), "nan.obj", "vertex 4", "expected finite coordinates")
    _only(tmp_path, "nan.obj")


def test_t2_three_cubes_1000_apart_import_as_three_parts(cli, tmp_path) -> None:
    far = cubes(tmp_path / "far1.stl", 3, 1000)
    run = cli("import", far, "--out", tmp_path / "b.yaml")
    assert run.code == 0, run.err
    assert "3 parts" in run.out and "Traceback" not in run.err


# --------------------------------------------------------------------------- O3
def test_o3_a_nan_in_a_binary_stl_is_refused(cli, clean_error, tmp_path) -> None:
    two = bytearray(cubes(tmp_path / "two.stl", 2, 2).read_bytes())
    struct.pack_into("<f", two, 96, float("nan"))
    nan = tmp_path / "nan.stl"
    nan.write_bytes(bytes(two))
    clean_error(cli("import", nan, "--out", tmp_path / "a.yaml"), "nan.stl", "triangle 1", "finite")
    assert not (tmp_path / "a.yaml").exists()


@pytest.mark.parametrize("value", ["nan", "inf", "-inf"])
def test_o3_a_non_finite_vertex_in_an_ascii_stl_is_refused(cli, clean_error, tmp_path, value):
    facets = [
        ((0, 0, 0), (1, 0, 0), (0, 1, 0)),
        ((0, 0, 0), (0, 1, 0), (0, 0, 1)),
        ((0, 0, 0), (0, 0, 1), (1, 0, 0)),
        ((1, 0, 0), (0, 0, 1), (0, 1, 0)),
    ]
    lines = ["solid t"]
    for k, facet in enumerate(facets):
        lines += ["facet normal 0 0 0", "outer loop"]
        for j, p in enumerate(facet):
            x = value if (k, j) == (1, 2) else str(p[0])
            lines.append(f"vertex {x} {p[1]} {p[2]}")
        lines += ["endloop", "endfacet"]
    ascii_stl = tmp_path / "ascii.stl"
    ascii_stl.write_text("\n".join([*lines, "endsolid t", ""]))
    clean_error(cli("graph", ascii_stl), "ascii.stl", "expected finite coordinates")


# --------------------------------------------------------------------------- M1
def test_m1_a_binary_stl_claiming_4g_triangles_says_so(cli, clean_error, tmp_path) -> None:
    t = tmp_path / "t.stl"
    t.write_bytes(bytes(80) + struct.pack("<I", 0xFFFFFFFF))
    run = cli("import", t, "--out", tmp_path / "a.yaml")
    clean_error(run, "t.stl", "claims 4294967295 triangles", "84 bytes")
    assert "charset_normalizer" not in run.err


def test_m1_a_truncated_binary_stl_says_so(cli, clean_error, tmp_path) -> None:
    whole = cubes(tmp_path / "two.stl", 2, 2).read_bytes()
    cut = tmp_path / "cut.stl"
    cut.write_bytes(whole[:-30])
    clean_error(cli("import", cut, "--out", tmp_path / "a.yaml"), "cut.stl", "claims 24 triangles")


def test_m1_random_bytes_named_obj_are_not_text(cli, clean_error, tmp_path) -> None:
    noise = tmp_path / "noise.obj"
    noise.write_bytes(bytes(range(256)) * 4)
    run = cli("import", noise, "--out", tmp_path / "a.yaml")
    clean_error(run, "noise.obj", "not text", "expected an OBJ text file")
    assert "charset_normalizer" not in run.err


# --------------------------------------------------------------------------- M2
def test_m2_an_off_header_claiming_2e9_vertices_is_checked_first(cli, clean_error, tmp_path):
    h = tmp_path / "h.off"
    h.write_text("OFF\n2000000000 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    run = cli("import", h, "--out", tmp_path / "a.yaml")
    clean_error(run, "h.off", "header", "claims 2000000000 vertices")
    assert "reshape" not in run.err


def test_m2_a_binary_ply_with_a_huge_count_is_checked_first(cli, clean_error, tmp_path) -> None:
    header = (
        "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\n"
        "property float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
    )
    ply = tmp_path / "huge.ply"
    ply.write_bytes(header.encode() + struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0))
    run = cli("import", ply, "--out", tmp_path / "a.yaml")
    clean_error(run, "huge.ply", "header", "bytes")
    assert "unexpected length" not in run.err


def test_m2_an_obj_face_index_out_of_range_is_said_plainly(cli, clean_error, tmp_path) -> None:
    obj = tmp_path / "bad.obj"
    obj.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -5\n")
    run = cli("import", obj, "--out", tmp_path / "a.yaml")
    assert run.code == 2 and "Traceback" not in run.err
    assert "out of bounds for axis" not in run.err and "bad.obj" in run.err


# --------------------------------------------------------------------------- M5
def test_m5_renamed_files_never_collide(cli, tmp_path) -> None:
    import yaml

    nm = tmp_path / "nm"
    nm.mkdir()
    cubes(nm / "a b.stl", 1)
    cubes(nm / "a_b.stl", 2, 2)
    (nm / "a_b#2.stl").write_bytes((nm / "a_b.stl").read_bytes())
    out = tmp_path / "nm.yaml"
    run = cli("import", nm, "--out", out, "--split", "none")
    assert run.code == 0, run.err
    # The file's part list (the coinciding copies then plan as one group: cadcontact's S2).
    assert sorted(yaml.safe_load(out.read_text(encoding="utf-8"))["parts"]) == [
        "a_b#1",
        "a_b#2",
        "a_b#3",
    ]


# --------------------------------------------------------------------------- S5
def test_s5_a_looping_symlink_in_a_mesh_folder_is_named(cli, clean_error, tmp_path) -> None:
    bl = tmp_path / "bl"
    bl.mkdir()
    cubes(bl / "c.stl", 1)
    cubes(bl / "d.stl", 1, 1, 2)
    os.symlink("b.stl", bl / "a.stl")
    os.symlink("a.stl", bl / "b.stl")
    run = cli("import", bl, "--out", tmp_path / "bl.yaml")
    clean_error(run, "a.stl", "looping symbolic link")
    assert not (tmp_path / "bl.yaml").exists()


# --------------------------------------------------------------------------- P2
def test_p2_reading_a_cad_file_writes_nothing_beside_it(cli, tmp_path) -> None:
    data = tmp_path / "data"
    data.mkdir()
    cubes(data / "m.stl", 2, 2)
    data.chmod(0o755)
    assert cli("graph", data / "m.stl").code == 0
    assert cli("import", data / "m.stl", "--out", tmp_path / "m.yaml").code == 0
    _only(data, "m.stl")


# --------------------------------------------------------------------------- limits
STEP = CORPUS / "red_cube_blue_cylinder" / "red_cube_blue_cylinder.step"


def test_a_step_time_limit_is_one_line_naming_the_file_and_the_limit(cli, clean_error, tmp_path):
    run = cli("import", STEP, "--out", tmp_path / "a.yaml", "--timeout", "0.05", "--no-cache")
    clean_error(run, "red_cube_blue_cylinder.step", "time limit of 0.05 s")
    _only(tmp_path)


@pytest.mark.slow
def test_a_step_memory_limit_is_one_line_naming_the_file_and_the_limit(cli, clean_error, tmp_path):
    run = cli("import", STEP, "--out", tmp_path / "a.yaml", "--memory-limit-mb", "64", "--no-cache")
    clean_error(run, "red_cube_blue_cylinder.step", "memory limit of 64 MiB")
    _only(tmp_path)


@pytest.mark.parametrize(
    ("flag", "value"),
    [
        ("--deflection", "0"),
        ("--deflection", "nan"),
        ("--timeout", "-1"),
        ("--memory-limit-mb", "1"),
    ],
)
def test_limits_out_of_range_name_their_flag(cli, clean_error, tmp_path, flag, value) -> None:
    run = cli("import", STEP, "--out", tmp_path / "a.yaml", flag, value)
    clean_error(run, flag)


def test_the_limits_page_states_the_cad_readers_constants() -> None:
    from hyperarc.cad.meshfiles import MAX_BODIES, MAX_TRIANGLES
    from hyperarc.cad.step import (
        DEFAULT_DEFLECTION,
        DEFAULT_MEMORY_LIMIT_MB,
        DEFAULT_TIMEOUT,
        MAX_MEMORY_LIMIT_MB,
        MAX_TIMEOUT,
    )

    text = (Path(__file__).resolve().parents[2] / "docs" / "limits.md").read_text("utf-8")
    limits = " ".join(text.split())
    assert f"{MAX_BODIES:,} bodies" in limits and f"{MAX_TRIANGLES:,} triangles" in limits
    assert f"default **{DEFAULT_TIMEOUT:g} s**, at most {MAX_TIMEOUT:,.0f}" in limits
    assert f"default **{DEFAULT_MEMORY_LIMIT_MB} MiB**" in limits
    assert f"64 to {MAX_MEMORY_LIMIT_MB:,}" in limits
    assert f"default **{DEFAULT_DEFLECTION:.0e}**" in limits


def test_the_cli_help_states_the_librarys_defaults(cli) -> None:
    from hyperarc.cad.step import DEFAULT_DEFLECTION, DEFAULT_MEMORY_LIMIT_MB, DEFAULT_TIMEOUT

    text = " ".join(cli("import", "--help").out.split())
    assert f"[default: {DEFAULT_DEFLECTION:g}]" in text
    assert f"[default: {DEFAULT_TIMEOUT:g}]" in text
    assert f"[default: {DEFAULT_MEMORY_LIMIT_MB}]" in text


@pytest.mark.slow
@pytest.mark.parametrize("sig", ["SIGTERM", "SIGINT"])
def test_a_signal_stops_the_step_conversion_at_once(tmp_path, sig) -> None:
    """SIGTERM/SIGINT during a long tessellation: exit at once, the child process gone."""
    import signal
    import subprocess
    import sys
    import time

    step = CORPUS / "synthetic_scale_spread" / "scale_spread.step"
    # 1e-6 of the model: the 1 m disc to 0.0005 mm, tens of seconds of meshing.
    command = [sys.executable, "-m", "hyperarc", "import", str(step), "--out",
               str(tmp_path / "a.yaml"), "--no-cache", "--deflection", "1e-6"]  # fmt: skip
    run = subprocess.Popen(command, stderr=subprocess.PIPE, stdout=subprocess.PIPE)
    children: list[int] = []
    deadline = time.monotonic() + 60
    while not children and time.monotonic() < deadline:  # wait for the child to start
        time.sleep(0.2)
        found = subprocess.run(["pgrep", "-P", str(run.pid)], capture_output=True, text=True)
        children = [int(p) for p in found.stdout.split()]
    assert children, "the conversion child never started"
    time.sleep(1.0)
    sent = time.monotonic()
    run.send_signal(getattr(signal, sig))
    _, err = run.communicate(timeout=30)
    assert time.monotonic() - sent < 5
    assert run.returncode == (143 if sig == "SIGTERM" else 130)
    assert "Traceback" not in err.decode() and len(err.decode().strip().splitlines()) == 1
    time.sleep(0.5)
    for pid in children:
        assert not Path(f"/proc/{pid}").exists() or "zombie" in _state(pid)
    _only(tmp_path)


@pytest.mark.slow
def test_sigterm_early_in_an_import_stops_it_whatever_the_moment(tmp_path) -> None:
    """QA 03:02: a SIGTERM ~2 s into an import (while trimesh loads, before the conversion
    child exists) was swallowed by trimesh's ``except BaseException`` guards and the import
    ran on, exit 0, file written (and, once re-raised, cascadio's half-loaded module crashed
    the process at exit: SIGSEGV). At every early moment: exit 143, one line, no file, no
    child left. The moments span loading the commands, reading and the conversion's start."""
    import signal
    import subprocess
    import sys
    import time

    step = CORPUS / "box_sides" / "box_sides.STEP"
    tested: list[float] = []
    for delay in (0.15, 0.3, 0.8, 1.5, 2.0, 2.2, 2.5):
        out = tmp_path / f"at_{delay}"
        out.mkdir()
        command = [sys.executable, "-m", "hyperarc", "import", str(step), "--out",
                   str(out / "t.yaml"), "--no-cache"]  # fmt: skip
        run = subprocess.Popen(command, stderr=subprocess.PIPE, stdout=subprocess.PIPE)
        time.sleep(delay)
        found = subprocess.run(["pgrep", "-P", str(run.pid)], capture_output=True, text=True)
        children = [int(p) for p in found.stdout.split()]
        if run.poll() is not None:  # a fast machine finished first: no moment to test here
            run.communicate()
            continue
        tested.append(delay)
        run.send_signal(signal.SIGTERM)
        _, err = run.communicate(timeout=60)
        text = err.decode()
        assert run.returncode == 143, f"SIGTERM at {delay} s: exit {run.returncode}\n{text}"
        assert text.strip().splitlines()[-1:] == ["hyperarc: error: terminated"], (delay, text)
        assert "Traceback" not in text and len(text.strip().splitlines()) == 1, (delay, text)
        time.sleep(0.3)
        for pid in children:
            assert not Path(f"/proc/{pid}").exists() or "zombie" in _state(pid), delay
        _only(out)
    assert tested[:4] == [0.15, 0.3, 0.8, 1.5]


def _state(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/status").read_text().lower()
    except OSError:
        return "zombie"
