"""Issue 24.3: the fuzz suite's mesh-file class. Hypothesis writes STL (binary and ASCII),
OBJ and OFF files from two unit cubes and damages them the ways hostile round 3 did: NaN,
infinite and huge coordinates (O3, T2), truncation and header claims that do not match the
bytes (M1: a binary STL claiming 2^32 - 1 triangles; M2: an OFF claiming two billion
vertices), face indices out of range or negative (M2), degenerate (zero-area) triangles and
random bytes.

The contract: `read_bodies` returns two or more bodies whose vertices are all finite, or
raises `InputError`, one line naming the file — never another exception (a numpy
`MemoryError` from a header believed would be one: run the suite under
``prlimit --as=4000000000`` so that such a regression fails instead of swapping). A few
examples go through ``hyperarc import`` to check the command's side too: exit 0 or one
error line, and no file but the asked-for output.
"""

from __future__ import annotations

import math
import os
import struct
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hyperarc.errors import InputError

pytest.importorskip("trimesh", reason="the cad extra is not installed")

from hyperarc.cad.bodies import read_bodies

from .test_fuzz import assert_contract, no_leftovers, scratch

EXAMPLES = int(os.environ.get("HYPERARC_FUZZ_EXAMPLES", "40"))
FUZZ = settings(
    max_examples=EXAMPLES,
    deadline=None,
    derandomize=not os.environ.get("HYPERARC_FUZZ_RANDOM"),
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)

# The 12 triangles of a unit cube (outward winding), as vertex indices of its 8 corners.
_CUBE_FACES = [
    (a, b, c)
    for a, b, c, d in [
        (0, 1, 3, 2),
        (4, 6, 7, 5),
        (0, 4, 5, 1),
        (2, 3, 7, 6),
        (0, 2, 6, 4),
        (1, 5, 7, 3),
    ]
    for a, b, c in ((a, b, c), (a, c, d))
]


def _corners(x0: float) -> list[list[float]]:
    return [[x0 + a, b, c] for a in (0, 1) for b in (0, 1) for c in (0, 1)]


def two_cubes() -> tuple[list[list[float]], list[tuple[int, int, int]]]:
    """Vertices and faces (0-based) of two unit cubes with a gap of one between them."""
    vertices = _corners(0.0) + _corners(2.0)
    faces = _CUBE_FACES + [(a + 8, b + 8, c + 8) for a, b, c in _CUBE_FACES]
    return vertices, faces


HOSTILE_NUMBERS = [math.nan, math.inf, -math.inf, 1e38, -1e38, 3.4e38, 1e-45, 0.0, 1e12]


@st.composite
def damaged_geometry(draw: st.DrawFn) -> tuple[list[list[float]], list[tuple[int, ...]]]:
    """Two cubes with some coordinates hostile, some faces degenerate or out of range."""
    vertices, faces = two_cubes()
    vertices = [list(v) for v in vertices]
    faces = [tuple(f) for f in faces]
    for _ in range(draw(st.integers(0, 3))):
        what = draw(st.sampled_from(["coordinate", "degenerate", "index", "drop"]))
        if what == "coordinate":
            v, axis = draw(st.integers(0, len(vertices) - 1)), draw(st.integers(0, 2))
            vertices[v][axis] = draw(st.sampled_from(HOSTILE_NUMBERS))
        elif what == "degenerate":
            k, v = draw(st.integers(0, len(faces) - 1)), draw(st.integers(0, len(vertices) - 1))
            faces[k] = (v, v, faces[k][2])
        elif what == "index":
            k = draw(st.integers(0, len(faces) - 1))
            faces[k] = (draw(st.sampled_from([-5, -1, 16, 17, 10**6, 2**31])), *faces[k][1:])
        elif faces:
            del faces[draw(st.integers(0, len(faces) - 1))]
    return vertices, faces


def _triangles(vertices: list[list[float]], faces: list[tuple[int, ...]]) -> list[list[float]]:
    """The corner coordinates of each face whose indices exist (an STL has no indices)."""
    n = len(vertices)
    return [
        [c for i in face for c in vertices[i]] for face in faces if all(0 <= i < n for i in face)
    ]


def binary_stl(vertices, faces, *, claim: str = "true", header: bytes = bytes(80)) -> bytes:
    """A binary STL of the faces; `claim` is the triangle count its header states."""
    triangles = _triangles(vertices, faces)
    count = {
        "true": len(triangles),
        "zero": 0,
        "more": len(triangles) + 3,
        "fewer": max(0, len(triangles) - 2),
        "huge": 2**32 - 1,
    }[claim]
    body = b"".join(
        struct.pack("<3f", 0, 0, 0) + struct.pack("<9f", *t) + b"\0\0" for t in triangles
    )
    return header + struct.pack("<I", count) + body


def ascii_stl(vertices, faces, *, spoil: tuple[int, str] | None = None) -> bytes:
    """An ASCII STL of the faces; `spoil` (line, word) writes `word` for a 0 in that line."""
    lines = ["solid cubes"]
    for t in _triangles(vertices, faces):
        lines += ["facet normal 0 0 0", "outer loop"]
        lines += [f"vertex {t[3 * k]!r} {t[3 * k + 1]!r} {t[3 * k + 2]!r}" for k in range(3)]
        lines += ["endloop", "endfacet"]
    if spoil is not None:
        k = spoil[0] % len(lines)
        lines[k] = lines[k].replace("0", spoil[1], 1)
    lines.append("endsolid cubes")
    return ("\n".join(lines) + "\n").encode()


def obj(vertices, faces) -> bytes:
    """An OBJ of the vertices and faces (1-based indices, as the format has them)."""
    lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in vertices]
    lines += ["f " + " ".join(str(i + 1) for i in face) for face in faces]
    return ("\n".join(lines) + "\n").encode()


def off(vertices, faces, *, claim: str = "true") -> bytes:
    """An OFF file; `claim` is what its header says it holds."""
    nv, nf = len(vertices), len(faces)
    if claim == "huge":
        nv, nf = 2_000_000_000, 2_000_000_000
    elif claim == "more":
        nv, nf = nv + 5, nf + 5
    lines = ["OFF", f"{nv} {nf} 0"]
    lines += [f"{x!r} {y!r} {z!r}" for x, y, z in vertices]
    lines += ["3 " + " ".join(str(i) for i in face) for face in faces]
    return ("\n".join(lines) + "\n").encode()


WRITERS = {".stl": binary_stl, ".ascii.stl": ascii_stl, ".obj": obj, ".off": off}


@st.composite
def mesh_files(draw: st.DrawFn) -> tuple[bytes, str]:
    """(bytes, suffix) of one hostile mesh file."""
    vertices, faces = draw(damaged_geometry())
    kind = draw(st.sampled_from(sorted(WRITERS)))
    if kind == ".stl":
        claims = st.sampled_from(["true", "true", "zero", "more", "fewer", "huge"])
        headers = st.sampled_from([bytes(80), b"solid cubes".ljust(80, b" ")])
        data = binary_stl(vertices, faces, claim=draw(claims), header=draw(headers))
    elif kind == ".ascii.stl":
        words = st.sampled_from(["nan", "inf", "-inf", "1e999", "abc", "1,5", ""])
        spoil = draw(st.none() | st.tuples(st.integers(0, 10**4), words))
        data = ascii_stl(vertices, faces, spoil=spoil)
    elif kind == ".off":
        data = off(vertices, faces, claim=draw(st.sampled_from(["true", "true", "huge", "more"])))
    else:
        data = obj(vertices, faces)
    damage = draw(st.sampled_from(["none", "none", "truncate", "bytes", "random"]))
    if damage == "truncate" and data:
        data = data[: draw(st.integers(0, len(data) - 1))]
    elif damage == "bytes":
        at = draw(st.integers(0, len(data)))
        data = data[:at] + draw(st.binary(min_size=1, max_size=6)) + data[at:]
    elif damage == "random":
        data = draw(st.binary(max_size=300))
    return data, ".stl" if kind.endswith(".stl") else kind


def _check_read(file: Path) -> None:
    try:
        bodies = read_bodies(file, split="auto")
    except InputError as error:
        message = str(error)
        assert "\n" not in message and file.name in message, message
        return
    assert len(bodies) >= 2
    for body in bodies:
        assert np.isfinite(np.asarray(body.mesh.vertices, dtype=float)).all(), body.name


@FUZZ
@given(content=mesh_files())
def test_fuzz_mesh_files_read_or_one_error(content) -> None:
    data, suffix = content
    with scratch() as folder:
        file = folder / f"model{suffix}"
        file.write_bytes(data)
        _check_read(file)
        no_leftovers(folder, {file.name})


@settings(FUZZ, max_examples=max(1, EXAMPLES // 5))
@given(content=mesh_files())
def test_fuzz_mesh_files_through_import(cli, content) -> None:
    data, suffix = content
    with scratch() as folder:
        file = folder / f"model{suffix}"
        file.write_bytes(data)
        run = cli("import", file, "--out", folder / "a.yaml", "--no-cache")
        assert_contract(run)
        no_leftovers(folder, {file.name, "a.yaml"} if run.code == 0 else {file.name})


def test_the_undamaged_files_read_as_two_cubes(tmp_path) -> None:
    # The strategies start from valid files: each writer's output, undamaged, reads as the
    # two cubes (so the damage, not the writer, is what the fuzz tests exercise).
    vertices, faces = two_cubes()
    for kind, writer in WRITERS.items():
        file = tmp_path / f"cubes{'.stl' if kind.endswith('.stl') else kind}"
        file.write_bytes(writer(vertices, faces))
        bodies = read_bodies(file, split="auto")
        assert len(bodies) == 2, kind
        lows = sorted(float(np.asarray(b.mesh.vertices)[:, 0].min()) for b in bodies)
        assert lows == [0.0, 2.0], kind
