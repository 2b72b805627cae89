"""Fence feeders on a conveyor belt (seed V, Figs. 10-12): mechanics, maps, design, simulation.

Modules, bottom-up (each imports only `hyperarc.manipulation.geometry`, `hyperarc.configmap` and
the modules above it in this list):

`conveyor`   the belt and its fences: ``Conveyor``, ``Fence`` (``Side``), ``fence_delta`` (the
             belt-angle formula), push-distance bounds, ``feeder_layout``.
`pushing`    ideal push function (``push_function``) and Peshkin & Sanderson rotation-rate
             bounds (``rotation_rate_bounds``, ``RotationBounds``).
`fence_map`  one fence's configuration map (``FenceMap``, ``FenceFamily``, ``single_fence_map``,
             ``symbolic_fence_map``).
`feeder`     ``design_feeder``: the shortest alternating fence sequence by map search.
`supports`   support distributions of a part on the belt (the simulator's input).
`twists`     the minimum-power twist at one fence contact (the simulator's kernel).
`push`       ``push_parts``: integration of a push over a fence; ``simulate_feeder_paths``.
`verify`     Monte Carlo checks of maps and designs against the simulator.

The names below are the ones a user needs; each module documents the rest.
"""

from hyperarc.manipulation.fences.conveyor import (
    SIDES,
    Conveyor,
    Fence,
    Segment,
    Side,
    feeder_layout,
    fence_delta,
    fence_lean,
    fence_normal,
    fence_tangent,
    push_distance_bounds,
    shortest_useful_length,
)
from hyperarc.manipulation.fences.fence_map import (
    FenceFamily,
    FenceMap,
    fence_family,
    single_fence_map,
    symbolic_fence_map,
)

__all__ = [
    "SIDES",
    "Conveyor",
    "Fence",
    "FenceFamily",
    "FenceMap",
    "Segment",
    "Side",
    "feeder_layout",
    "fence_delta",
    "fence_family",
    "fence_lean",
    "fence_normal",
    "fence_tangent",
    "push_distance_bounds",
    "shortest_useful_length",
    "single_fence_map",
    "symbolic_fence_map",
]
