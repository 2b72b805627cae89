"""Blocking by ray envelopes against swept volumes built with manifold3d (hypothesis).

An independent reference: for a convex body A, the volume A sweeps translating by L along d
is the convex hull of A and A + L d, which manifold3d builds exactly; A hits B along d when
that sweep's intersection with B has volume. Random convex bodies (hulls of random points)
that do not overlap are compared over the six axis directions; cases whose intersection is a
sliver (volume below 1e-2 of the unit cell, where the tolerance rules decide) are skipped.
"""

from __future__ import annotations

import numpy as np
import trimesh
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from manifold3d import Manifold

from hyperarc.cad.bodies import Body
from hyperarc.cad.geometry import blocking, model_size
from hyperarc.model.directions import AXES

SLIVER = 1e-2


def _body(points: np.ndarray) -> Manifold:
    return Manifold.hull_points(points)


def _trimesh(solid: Manifold) -> trimesh.Trimesh:
    mesh = solid.to_mesh()
    return trimesh.Trimesh(np.asarray(mesh.vert_properties)[:, :3], np.asarray(mesh.tri_verts))


@st.composite
def convex_scenes(draw):
    seed = draw(st.integers(0, 2**31 - 1))
    rng = np.random.default_rng(seed)
    clouds = []
    for _ in range(3):
        corner = rng.uniform(0, 6, 3)
        clouds.append(corner + rng.uniform(0, 3, (12, 3)))
    return clouds


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(convex_scenes())
def test_ray_envelopes_agree_with_manifold_sweeps(clouds):
    solids = [_body(c) for c in clouds]
    for a in range(3):
        for b in range(a + 1, 3):
            assume((solids[a] ^ solids[b]).volume() == 0.0)  # disjoint bodies only
    bodies = [Body(f"c{k}", _trimesh(s)) for k, s in enumerate(solids)]
    length = 5e-4 * model_size(bodies)
    found, _ = blocking(bodies, AXES, length)
    checked = 0
    for d, direction in enumerate(AXES):
        shift = 30.0 * np.asarray(direction.vector)
        for i in range(3):
            sweep = Manifold.hull_points(np.vstack([clouds[i], clouds[i] + shift]))
            for j in range(3):
                if i == j:
                    continue
                volume = (sweep ^ solids[j]).volume()
                if 0.0 < volume < SLIVER:
                    continue  # a sliver: the tolerance rules decide, not the reference
                assert ((d, i, j) in found) == (volume > 0.0), (direction.name, i, j, volume)
                checked += 1
    assert checked > 0
