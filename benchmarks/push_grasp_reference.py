"""Push-grasp plans on random star-shaped polygons: planner, Goldberg, mechanics, hull centroid.

Run: ``.venv/bin/python benchmarks/push_grasp_reference.py [COUNT] [EXHAUSTIVE]`` (defaults 300
polygons, the exhaustive search on the first 60; a few minutes on 2 cores).

Polygons: 3 to 9 vertices at sorted random angles and radii in [0.3, 1] (seed 0), the centre of
mass their area centroid. Per polygon it compares the push-grasp plan length of the search
(`orienting_plan`), of Goldberg's algorithm (`goldberg_plan`), of an exhaustive search of plans
through the mechanics alone (`shortest_plan_by_simulation`, 720 rotations per period), and of
the planner run on a model whose centre of mass is the centroid of the convex hull; where the
last differs, its plan is run through the mechanics of the real part from 720 orientations.
"""

from __future__ import annotations

import math
import sys

import numpy as np
import shapely

from hyperarc.errors import InputError
from hyperarc.manipulation import grasp
from hyperarc.manipulation.geometry import part_from_vertices

DENSE = np.linspace(0.0, 2 * math.pi, 720, endpoint=False) + 1.234e-4


def random_star(rng: np.random.Generator, n: int) -> list[list[float]]:
    angles = np.sort(rng.uniform(0, 2 * math.pi, n))
    radii = rng.uniform(0.3, 1.0, n)
    return np.c_[radii * np.cos(angles), radii * np.sin(angles)].tolist()


def main(count: int, exhaustive: int) -> None:
    rng = np.random.default_rng(0)
    planned = skipped = goldberg_equal = searched = search_equal = 0
    shorter = longer = failing = 0
    for k in range(count):
        vertices = random_star(rng, int(rng.integers(3, 10)))
        try:
            part = part_from_vertices(vertices)
            plan = grasp.orienting_plan(part, "push-grasp")
            centre = shapely.MultiPoint(vertices).convex_hull.centroid
            hull_model = part_from_vertices(vertices, [centre.x, centre.y])
            hull_plan = grasp.orienting_plan(hull_model, "push-grasp")
        except (ValueError, InputError):
            skipped += 1
            continue
        planned += 1
        reference = grasp.goldberg_plan(grasp.action_function(part, "push-grasp"))
        goldberg_equal += reference is not None and reference.length == plan.length
        if searched < exhaustive:
            searched += 1
            found = grasp.shortest_plan_by_simulation(part, "push-grasp", plan.period)
            search_equal += found == plan.length
            if found != plan.length:
                print(f"polygon {k}: planner {plan.length}, exhaustive search {found}")
        if hull_plan.length != plan.length:
            shorter += hull_plan.length < plan.length
            longer += hull_plan.length > plan.length
            final = grasp.simulate_plan(part, hull_plan, DENSE)
            spread = grasp.orientation_error(final, final[0], plan.period).max()
            failing += spread > 1e-6
            print(
                f"polygon {k}: planner {plan.length}, hull-centroid model {hull_plan.length}; "
                f"its plan on the real part leaves orientations {spread:.3g} rad apart"
            )
    print()
    print(f"{'random star-shaped polygons (3-9 vertices)':<58}{count:>6}")
    print(f"{'  refused (degenerate or fragile plan)':<58}{skipped:>6}")
    print(f"{'push-grasp plans':<58}{planned:>6}")
    print(f"{'  same length as Goldberg':<58}{goldberg_equal:>6}")
    print(f"{'  exhaustive search through the mechanics: polygons':<58}{searched:>6}")
    print(f"{'    same shortest length as the planner':<58}{search_equal:>6}")
    print(f"{'  hull-centroid model: different length':<58}{shorter + longer:>6}")
    print(f"{'    shorter / longer':<58}{f'{shorter} / {longer}':>6}")
    print(f"{'    its plan fails on the real part':<58}{failing:>6}")


if __name__ == "__main__":
    main(
        int(sys.argv[1]) if len(sys.argv) > 1 else 300,
        int(sys.argv[2]) if len(sys.argv) > 2 else 60,
    )
