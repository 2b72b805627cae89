"""Feeder design time against polygon vertices and candidate push angles (issue 4).

Run: ``.venv/bin/python benchmarks/feeder_bench.py`` (add ``--quick`` for a smaller table).
Parts are star-shaped random polygons (seeded) with the given number of vertices, plus the
example ``irregular20.yaml``; every design uses finite fences of 10 part radii unless the row
says ideal. Times are the best of three runs of `design_feeder` (including building the
rotation-bound tables), in seconds; "fences" is the design's length and "nodes" the search tree.
Target: a 20-vertex part with 180 candidate angles in under 1 s on a 2-core machine.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np

from hyperarc.manipulation.fences.feeder import NoDesign, design_feeder
from hyperarc.manipulation.geometry import part_from_vertices
from hyperarc.readwrite.part_file import load_part

ROOT = Path(__file__).resolve().parents[1]


def star_polygon(vertices: int, seed: int):
    rng = np.random.default_rng(seed)
    angles = np.linspace(0, 2 * math.pi, vertices, endpoint=False)
    angles += rng.uniform(-0.3, 0.3, vertices) * (2 * math.pi / vertices)
    radii = rng.uniform(12, 30, vertices)
    pts = [
        [float(r * math.cos(a)), float(r * math.sin(a))] for r, a in zip(radii, angles, strict=True)
    ]
    return part_from_vertices(pts, name=f"star{vertices}")


def timed(part, angles: int, ideal: bool) -> tuple[float, str, str]:
    best = math.inf
    fences = nodes = "-"
    for _ in range(3):
        t = time.perf_counter()
        try:
            d = design_feeder(part, fence_length=None if ideal else 10 * part.radius, angles=angles)
            fences, nodes = str(len(d.fences)), str(len(d.search.nodes))
        except NoDesign:
            fences, nodes = "none", "-"
        best = min(best, time.perf_counter() - t)
    return best, fences, nodes


def main() -> None:
    quick = "--quick" in sys.argv
    vertex_counts = [6, 12, 20] if quick else [6, 12, 20, 40]
    angle_counts = [36, 180] if quick else [36, 90, 180, 360]
    parts = [(n, star_polygon(n, seed=n)) for n in vertex_counts]
    parts.append((20, load_part(ROOT / "examples" / "parts" / "irregular20.yaml")))
    print(
        f"{'part':>12} {'vertices':>8} {'hull':>5} {'angles':>6} {'fences':>7} {'mode':>6} "
        f"{'nodes':>6} {'seconds':>8}"
    )
    for n, part in parts:
        for angles in angle_counts:
            for ideal in (False, True):
                seconds, fences, nodes = timed(part, angles, ideal)
                mode = "ideal" if ideal else "finite"
                print(
                    f"{part.name:>12} {n:>8} {len(part.hull):>5} {angles:>6} {fences:>7} {mode:>6} "
                    f"{nodes:>6} {seconds:>8.3f}"
                )


if __name__ == "__main__":
    main()
