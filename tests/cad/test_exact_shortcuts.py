"""The import's shortcuts decide exactly as the computations they replace (issue 21.3).

* `geometry._reaches` (an erosion by the few grid offsets within reach) says what the
  maximum of the distance transform compared with the tolerance said;
* a pair's refined and small grids cast only the rays `_ahead` reads (i's nearest hit, j's
  farthest where i was hit), and find the blocking of casting all four per line;
* `directions._pushing_each` (one product for all candidates) says what one product per
  candidate said, also for dot products at the slack itself.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from hyperarc.cad import directions, geometry
from hyperarc.cad.contacts import NORMAL_SLACK, pushing_directions
from hyperarc.cad.geometry import _ahead, _reaches, blocking, model_size
from hyperarc.model.directions import make_direction_set

from .shapes import clamp_and_block, peg_in_ring
from .test_tiled_casting import a_plate_under_small_blocks, balls_in_a_ring


def _regions(count: int, seed: int):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        shape = tuple(int(n) for n in rng.integers(1, 28, size=2))
        region = rng.random(shape) < rng.uniform(0.4, 1.0)
        if rng.random() < 0.5:  # blobs, as the ahead lines of a wall are
            region = ndimage.binary_closing(region, iterations=int(rng.integers(1, 3)))
        yield rng, region


@pytest.mark.parametrize(
    ("count", "seed"),
    [
        (600, 11),  # the quick tier's draw
        # The full suite's: 3,000 regions cost ~8 s CPU (an erosion per offset each).
        pytest.param(3000, 7, marks=pytest.mark.slow),
    ],
)
def test_reaches_decides_as_the_distance_transform(count: int, seed: int):
    checked = 0
    for rng, region in _regions(count, seed):
        pitch = float(rng.uniform(0.05, 2.0))
        # Thresholds at an exact grid distance (sqrt of an integer) as well as between.
        lines = float(np.sqrt(rng.integers(0, 50))) if rng.random() < 0.5 else rng.uniform(0, 9)
        length = pitch * lines
        radius = ndimage.distance_transform_edt(np.pad(region, 1)).max()
        fine = _reaches(region, lambda r, p=pitch, t=length: r * p > t)
        assert fine == bool(radius * pitch > length)
        coarse = _reaches(region, lambda r, p=pitch, t=length: (r - 1.0) * p >= t)
        assert coarse == bool((radius - 1.0) * pitch >= length)
        checked += 1
    assert checked == count


def test_reaches_beyond_its_offsets_takes_the_transform(monkeypatch):
    # A 30 x 30 block reaches 15 lines in: past MAX_REACH_LINES, the transform decides.
    region = np.ones((30, 30), dtype=bool)
    assert _reaches(region, lambda r: r > 14.5)
    assert not _reaches(region, lambda r: r > 15.5)
    region[15, 15] = False  # a hole in the middle
    radius = ndimage.distance_transform_edt(np.pad(region, 1)).max()
    for lines in (2.0, 8.5, 9.0, 10.0, 14.5):
        assert _reaches(region, lambda r, lines=lines: r > lines) == bool(radius > lines)
    monkeypatch.setattr(geometry, "MAX_REACH_LINES", 0)  # always the transform
    assert _reaches(region, lambda r: r > 8.5) == bool(radius > 8.5)


def _four_ray_ahead(self, i, j, u, v, tol, slide):
    near_i, far_i = self.cast_lines(i, u, v)
    near_j, far_j = self.cast_lines(j, u, v)
    return _ahead(near_i, far_i, near_j, far_j, tol, slide)


@pytest.mark.parametrize(
    ("bodies", "refined"),
    [
        (balls_in_a_ring(), False),
        (a_plate_under_small_blocks(), False),
        (peg_in_ring(), True),  # the slivers' fine grids
        (clamp_and_block(), False),
    ],
    ids=["balls", "plate", "peg", "clamp"],
)
def test_a_pair_casting_only_the_rays_it_reads_finds_the_same_blocking(
    bodies, refined, monkeypatch
):
    family = make_direction_set(
        {"d1": [1.0, 1.0, 0.2], "d2": [0.3, -1.0, 1.0], "d3": [0.2, 0.1, -1.0]}
    )
    length = 5e-4 * model_size(bodies)
    fewer, fewer_rays = blocking(bodies, family, length)
    monkeypatch.setattr(geometry._Envelopes, "ahead_lines", _four_ray_ahead)
    every, every_rays = blocking(bodies, family, length)
    assert fewer and fewer == every
    # Only refined regions and small pairs' grids cast per pair; the coarse grid is shared.
    assert fewer_rays < every_rays if refined else fewer_rays == every_rays


def _per_row(normals: np.ndarray, vectors: np.ndarray) -> tuple[list[bool], list[bool]]:
    forward = [bool(pushing_directions(normals, v[None, :]).all()) for v in vectors]
    backward = [bool(pushing_directions(normals, -v[None, :]).all()) for v in vectors]
    return forward, backward


def test_one_product_for_all_candidates_decides_as_one_per_candidate(monkeypatch):
    rng = np.random.default_rng(3)
    for trial in range(40):
        normals = rng.normal(size=(int(rng.integers(1, 300)), 3))
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        vectors = rng.normal(size=(int(rng.integers(1, 200)), 3))
        vectors /= np.linalg.norm(vectors, axis=1, keepdims=True)
        if trial % 2:
            # Vectors whose product with a normal is the slack itself, up to rounding.
            n = normals[0]
            side = np.cross(n, [0.6, 0.8, 0.0])
            side /= np.linalg.norm(side)
            angle = np.arccos(NORMAL_SLACK)
            edge = np.cos(angle) * n + np.sin(angle) * side
            vectors = np.vstack([vectors, edge, -edge, np.nextafter(edge, 2.0)])
        if trial % 3 == 0:
            monkeypatch.setattr(directions, "_CHUNK", 64)  # several products per call
        got = directions._pushing_each(normals, vectors)
        want = _per_row(normals, vectors)
        assert [bool(x) for x in got[0]] == want[0]
        assert [bool(x) for x in got[1]] == want[1]
        monkeypatch.undo()


def test_no_candidates_or_no_normals_push_nothing():
    forward, backward = directions._pushing_each(np.zeros((0, 3)), np.eye(3))
    assert not forward.any() and not backward.any() and len(forward) == 3
    forward, backward = directions._pushing_each(np.eye(3), np.zeros((0, 3)))
    assert len(forward) == len(backward) == 0
