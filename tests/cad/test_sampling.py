"""The import's surface sampler draws trimesh's points bit for bit (issue 21.3).

`hyperarc.cad.sampling` replaces ``trimesh.sample.sample_surface`` in the contacts and the
fastener recognition for speed; every contact, depth and fastener verdict depends on those
points, so they must be the same numbers, sign of zero included, on meshes with large and
tiny faces, far from the origin, with degenerate faces, and for counts from 1 to many.
"""

from __future__ import annotations

import numpy as np
import pytest

trimesh = pytest.importorskip("trimesh")

from hyperarc.cad.sampling import sample_surface, sample_surface_sorted  # noqa: E402


def _meshes():
    yield "box", trimesh.creation.box(extents=(1, 2, 3))
    yield "cylinder", trimesh.creation.cylinder(radius=0.3, height=5, sections=48)
    yield (
        "sphere far away",
        trimesh.creation.icosphere(subdivisions=3).apply_translation((1e4, -3e3, 7.5)),
    )
    yield "annulus", trimesh.creation.annulus(r_min=0.2, r_max=0.25, height=0.01)
    rng = np.random.default_rng(7)
    # Random triangle soup: faces of very different areas, one of zero area, negative
    # coordinates, and coordinates straddling zero (signs of zero in the sums).
    vertices = rng.normal(size=(60, 3)) * rng.choice([1e-3, 1.0, 50.0], size=(60, 1))
    faces = rng.integers(0, 60, size=(90, 3))
    faces[0] = (5, 5, 9)
    yield "soup", trimesh.Trimesh(vertices, faces, process=False)
    flat = trimesh.creation.box(extents=(2, 2, 2))
    flat.vertices[:, 0] = np.where(flat.vertices[:, 0] > 0, 0.0, -0.0)  # x all ±0: ties
    yield "flat with signed zeros", trimesh.Trimesh(flat.vertices, flat.faces, process=False)


@pytest.mark.parametrize(
    "name,mesh", list(_meshes()), ids=lambda v: v if isinstance(v, str) else ""
)
@pytest.mark.parametrize("count,seed", [(1, 0), (2, 5), (200, 1), (4001, 12), (40_000, 34)])
def test_points_and_faces_are_trimeshs(name, mesh, count, seed):
    theirs, their_faces = trimesh.sample.sample_surface(mesh, count, seed=seed)
    theirs = np.asarray(theirs)
    points, faces = sample_surface(mesh, count, seed)
    assert points.shape == (count, 3) and points.dtype == np.float64
    assert np.array_equal(faces, their_faces)
    assert np.array_equal(points, theirs)
    assert np.array_equal(np.signbit(points), np.signbit(theirs))


@pytest.mark.parametrize(
    "name,mesh", list(_meshes()), ids=lambda v: v if isinstance(v, str) else ""
)
@pytest.mark.parametrize("count,seed", [(1, 3), (300, 2), (25_000, 8)])
def test_sorted_samples_are_trimeshs_stably_sorted_by_x(name, mesh, count, seed):
    theirs, their_faces = trimesh.sample.sample_surface(mesh, count, seed=seed)
    order = np.argsort(np.asarray(theirs)[:, 0], kind="stable")
    points, faces = sample_surface_sorted(mesh, count, seed)
    assert np.array_equal(faces, their_faces[order])
    assert np.array_equal(points, np.asarray(theirs)[order])
    assert np.array_equal(np.signbit(points), np.signbit(np.asarray(theirs)[order]))
    assert (np.diff(points[:, 0]) >= 0).all()
