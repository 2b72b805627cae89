"""`contacts.normal_clusters` gives what its definition gives, bit for bit (issue 21.3).

The bins' sums are computed with `numpy.bincount` and their extents with a grouped
min/max instead of `ufunc.at` (faster); the contacts' normals written to the YAML come
from these sums, so they must be the same numbers: each bin's sum taken in sample order,
as a running sum is. The reference below is that definition, one sample at a time.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hyperarc.cad.contacts import CLUSTER_BINS, MIN_CONTACT_SAMPLES, normal_clusters


def _reference(normals, weights, points, tol):
    """The definition: bins of round(n * CLUSTER_BINS), ascending by their code; per bin
    the running sum of n * w, the sum of w, the count and the box of the points."""
    side = 2 * CLUSTER_BINS + 1
    bins: dict[int, list] = {}
    for n, w, p in zip(normals, weights, points, strict=True):
        k = [int(np.round(c * CLUSTER_BINS)) + CLUSTER_BINS for c in n]
        code = (k[0] * side + k[1]) * side + k[2]
        entry = bins.setdefault(code, [np.zeros(3), 0.0, 0, p.copy(), p.copy()])
        entry[0] = entry[0] + n * w
        entry[1] += w
        entry[2] += 1
        entry[3] = np.minimum(entry[3], p)
        entry[4] = np.maximum(entry[4], p)
    means, areas = [], []
    for code in sorted(bins):
        total, area, count, low, high = bins[code]
        if count >= MIN_CONTACT_SAMPLES and area >= tol * float(np.linalg.norm(high - low)):
            means.append(total / np.linalg.norm(total))
            areas.append(area)
    return np.array(means).reshape(-1, 3), np.array(areas)


def _cloud(seed, count, spread):
    rng = np.random.default_rng(seed)
    # A few dominant directions with noise (bins with many samples), and stray ones.
    axes = rng.normal(size=(4, 3))
    picks = rng.integers(0, 4, size=count)
    normals = axes[picks] + spread * rng.normal(size=(count, 3))
    normals[: count // 10] = rng.normal(size=(count // 10, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    weights = rng.choice([1e-6, 2.5e-5, 0.3], size=count) * rng.uniform(0.5, 1.5, size=count)
    points = rng.normal(size=(count, 3)) * rng.choice([1e-3, 1.0], size=(count, 1))
    return normals, weights, points


@pytest.mark.parametrize("seed", range(8))
@pytest.mark.parametrize("count,spread", [(1, 0.0), (7, 0.01), (400, 0.02), (3000, 0.005)])
def test_clusters_equal_the_definition(seed, count, spread):
    normals, weights, points = _cloud(seed, count, spread)
    for tol in (0.0, 1e-4, 1e-2):
        mean, areas = normal_clusters(normals, weights, points, tol)
        want_mean, want_areas = _reference(normals, weights, points, tol)
        assert mean.shape == want_mean.shape
        assert np.array_equal(mean, want_mean)
        assert np.array_equal(areas, want_areas)


def test_the_extent_rule_drops_a_narrow_strip():
    # Twenty samples of one normal along a 1-long line: area 20 * 1e-3 = 0.02 over extent 1.
    normals = np.tile([0.0, 0.0, 1.0], (20, 1))
    points = np.column_stack([np.linspace(0, 1, 20), np.zeros(20), np.zeros(20)])
    weights = np.full(20, 1e-3)
    assert len(normal_clusters(normals, weights, points, 0.01)[0]) == 1
    assert len(normal_clusters(normals, weights, points, 0.03)[0]) == 0
    assert math.isclose(normal_clusters(normals, weights, points, 0.01)[1][0], 0.02)
