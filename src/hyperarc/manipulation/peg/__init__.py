"""Two-dimensional peg insertion as configuration maps (seed section V, Figs. 8 and 9).

`motion`  the setup (``PegSetup``), a compliant move (``CompliantMove``), the generalized-damper
          execution of one velocity direction (``simulate_direction``) and the forward projection
          of a start under the velocity cone (``final_positions``).
`maps`    the rectangularised map of one move (``peg_map``), of a later move (``sequel_map``),
          their product, the discretised map (``grid_map``) and the `SymbolicMap` view.
`plans`   band structure over parameters (``sweep``, ``structure_change``) and the search for
          insertion strategies (``plan_insertion``).
"""

from hyperarc.manipulation.peg.maps import (
    Band,
    InputBand,
    PegMap,
    grid_map,
    peg_map,
    position_grid,
    rectangular_product,
    sequel_map,
    to_symbolic,
)
from hyperarc.manipulation.peg.motion import (
    INSERTED,
    LABELS,
    MISSED_LEFT,
    MISSED_RIGHT,
    CompliantMove,
    FinalSet,
    PegSetup,
    Rest,
    critical_directions,
    final_positions,
    simulate_direction,
)
from hyperarc.manipulation.peg.plans import (
    DEFAULT_STRUCTURE,
    InsertionPlan,
    band_counts,
    candidate_moves,
    inserted_range,
    plan_insertion,
    sequence_map,
    short_structure,
    structure_change,
    sweep,
)

__all__ = [
    "DEFAULT_STRUCTURE",
    "INSERTED",
    "LABELS",
    "MISSED_LEFT",
    "MISSED_RIGHT",
    "Band",
    "CompliantMove",
    "FinalSet",
    "InputBand",
    "InsertionPlan",
    "PegMap",
    "PegSetup",
    "Rest",
    "band_counts",
    "candidate_moves",
    "critical_directions",
    "final_positions",
    "grid_map",
    "inserted_range",
    "peg_map",
    "plan_insertion",
    "position_grid",
    "rectangular_product",
    "sequel_map",
    "sequence_map",
    "short_structure",
    "simulate_direction",
    "structure_change",
    "sweep",
    "to_symbolic",
]
