"""Rays with a reach find the same nearer hits as rays without one (issue 21.3).

The contacts cast short rays (a sample's own thickness, the rays beside its face, a gap up
to the widest fit) with a reach, which Embree takes as the rays' end and so searches less.
The answer must not change: a hit within the reach has the same distance and face as
without it, a farther one is none (inf, -1).
"""

from __future__ import annotations

import numpy as np
import pytest

trimesh = pytest.importorskip("trimesh")

from hyperarc.cad.geometry import ScenePool  # noqa: E402


def _rays(count, seed):
    rng = np.random.default_rng(seed)
    origins = rng.normal(size=(count, 3)) * rng.choice([0.3, 2.0], size=(count, 1))
    rays = rng.normal(size=(count, 3))
    return origins, rays / np.linalg.norm(rays, axis=1, keepdims=True)


def _mesh():
    # Nested shells: rays from inside meet several surfaces at several distances.
    outer = trimesh.creation.icosphere(subdivisions=4, radius=1.5)
    inner = trimesh.creation.box(extents=(1, 0.6, 0.8)).apply_translation((0.1, 0.0, 0.2))
    return trimesh.util.concatenate([outer, inner])


def _check(hits, reach, origins, rays):
    full_t, full_face = hits.first_hits(origins, rays)
    t, face = hits.first_hits(origins, rays, reach)
    within = full_t <= reach
    assert within.any() and (~within & (full_face >= 0)).any()  # both kinds occur
    assert np.array_equal(t[within], full_t[within])
    assert np.array_equal(face[within], full_face[within])
    assert np.isinf(t[~within]).all() and (face[~within] == -1).all()


@pytest.mark.parametrize("seed", range(4))
def test_a_reach_keeps_the_nearer_hits_exactly(seed):
    origins, rays = _rays(5000, seed)
    hits = ScenePool([_mesh()])(0)
    _check(hits, 0.7, origins, rays)
    # One reach per ray, some of them zero or negative (nothing counts there).
    reach = np.random.default_rng(seed + 10).uniform(-0.2, 2.5, size=len(origins))
    _check(hits, reach, origins, rays)
