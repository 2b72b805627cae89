"""Configuration-map pictures keep every band visible whatever the figure size."""

from __future__ import annotations

import io
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg
import matplotlib.pyplot as plt
import numpy as np
import pytest

from hyperarc.configmap.discrete import Grid, GridMap
from hyperarc.drawing.configmap import _show_map


def _dark_rows(gm: GridMap, inches: float) -> np.ndarray:
    """Render the map alone in a square axes of `inches` at 100 dpi; rows (top to bottom)
    holding a dark band pixel."""
    fig = plt.figure(figsize=(inches, inches), dpi=100)
    ax = fig.add_axes((0, 0, 1, 1))
    _show_map(ax, gm, "")
    ax.set_axis_off()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=100)
    plt.close(fig)
    buffer.seek(0)
    rgb = mpimg.imread(buffer)[:, :, :3]
    dark = rgb.sum(axis=2) < 1.2  # the band outline colour, far darker than the fill
    return np.flatnonzero(dark.any(axis=1))


@pytest.mark.parametrize("inches", [1.5, 3.0, 6.0])
def test_one_cell_bands_survive_any_figure_size(inches):
    """720 cells drawn into 150-600 pixels: each one-cell band still shows, at its height."""
    cells = 720
    grid = Grid(0.0, 2 * math.pi, cells, periodic=True)
    relation = np.zeros((cells, cells), dtype=bool)
    bands = {160: (16, 286), 340: (286, 430), 610: (430, 720)}  # output cell: input cells
    for out, (lo, hi) in bands.items():
        relation[lo:hi, out] = True
    rows = _dark_rows(GridMap(grid, grid, relation), inches)
    height = round(inches * 100)
    for out in bands:
        row = height - 1 - int(out / cells * height)  # image rows run top to bottom
        assert np.any(np.abs(rows - row) <= 2), (inches, out)
