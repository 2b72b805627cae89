"""Two-dimensional peg insertion as configuration maps (seed section V, Figs. 8 and 9).

`motion`  the setup (``PegSetup``), a compliant move (``CompliantMove``), the generalized-damper
          execution of one velocity direction (``simulate_direction``) and the forward projection
          of a start under the velocity cone (``final_positions``).
`maps`    the rectangularised map of one move (``peg_map``), of a later move (``sequel_map``),
          their product (``sequence_product``) and the discretised map (``grid_map``); a
          ``PegMap`` is a `configmap.symbolic.SymbolicMap` (``ends`` reads a band's interval).
`plans`   band structure over parameters (``sweep``, ``structure_change``) and the search for
          insertion strategies (``plan_insertion``).
"""

from hyperarc.manipulation.peg.maps import (
    PegMap,
    ends,
    grid_map,
    peg_map,
    position_grid,
    sequel_map,
    sequence_product,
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
    PegState,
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
    "CompliantMove",
    "FinalSet",
    "InsertionPlan",
    "PegMap",
    "PegSetup",
    "PegState",
    "Rest",
    "band_counts",
    "candidate_moves",
    "critical_directions",
    "ends",
    "final_positions",
    "grid_map",
    "inserted_range",
    "peg_map",
    "plan_insertion",
    "position_grid",
    "sequel_map",
    "sequence_map",
    "sequence_product",
    "short_structure",
    "simulate_direction",
    "structure_change",
    "sweep",
]
