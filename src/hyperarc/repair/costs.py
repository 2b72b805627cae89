"""Cost models for repair sequences: a per-operation cost and a direction-change weight.

Seed section II proposes weights on hyperarcs (operation complexity) and a search such as AO*
for the best plan. A `CostModel` here has two parts:

* a per-operation cost: one of the shared costs of `hyperarc.plans.costs` (default
  `operations`: fewest operations; `attachments` counts the fasteners each operation undoes
  or redoes; `complexity`, `freedom`, `entropy`, a weights file) or a function
  ``f(hyperarc, phase)``, additive over the operations of both trees;
* a `direction_change` weight charged each time two consecutive motions of the step list use
  different removal directions (a reassembly step inserts along the opposite of the removal
  direction, so lifting M along +z and inserting the new M along -z is no change). Steps run
  in a fixed order: disassembly in pre-order (an operation, then its base side, then its
  moving side), reassembly in post-order (base side, moving side, then the operation that
  joins them) — the order of `hyperarc.repair.steps`. Where an operation has several
  directions, the cheapest choice is made.

The searches for the best sequence under a model are in `hyperarc.repair.best`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from hyperarc.andor.graph import AndOrGraph, Hyperarc
from hyperarc.errors import check_number
from hyperarc.feasibility.checkers import SplitBatch
from hyperarc.plans.costs import COSTS, MAX_WEIGHT, Operations, PlanCost

OperationCost = Callable[[Hyperarc, str], float]
"""A user's per-operation cost: ``cost(hyperarc, phase)`` with phase "disassembly" or
"reassembly" (one Python call per hyperarc; the costs of `hyperarc.plans.costs` are vectorised)."""


#: The largest weight per change of direction: the shared costs' bound (`MAX_WEIGHT`, sequences
#: have far fewer than 10**9 steps, so totals stay exact enough to rank).
MAX_DIRECTION_CHANGE = MAX_WEIGHT


@dataclass(frozen=True)
class CostModel:
    """Per-operation cost plus a weight per change of direction between consecutive steps.

    `operation` is a cost of the shared model (`hyperarc.plans.costs`, weights computed for
    all hyperarcs at once) or a per-hyperarc function. `from_cost` takes the direction-change
    weight from the cost itself.

    Parameters
    ----------
    operation : PlanCost or callable, optional
        Each operation's cost (default: 1 per operation).
    direction_change : float, optional
        Added for each change of direction between consecutive steps.
    name : str, optional
        The model's name in outputs.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.repair import repair_problem
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> problem = repair_problem(graph, "M")  # replace the electrical box
    >>> from hyperarc.repair import best_sequence
    >>> turns = CostModel(direction_change=1.0)  # one more per change of direction
    >>> best_sequence(problem, CostModel())[1], best_sequence(problem, turns)[1]
    (6.0, 10.0)
    """

    operation: PlanCost | OperationCost = field(default_factory=Operations)
    direction_change: float = 0.0
    name: str = "operations"

    def __post_init__(self) -> None:
        # Bounded so sums of weights stay finite and exact enough to rank (no inf ties).
        check_number(self.direction_change, "direction_change", low=0.0, high=MAX_DIRECTION_CHANGE)

    @classmethod
    def from_cost(cls, cost: PlanCost, extra_direction_change: float = 0.0) -> CostModel:
        return cls(cost, cost.direction_change + extra_direction_change, cost.name)

    @property
    def tracks_directions(self) -> bool:
        return self.direction_change != 0.0

    @property
    def monotone(self) -> bool:
        """Whether a reassembly never costs less than the disassembly before it (see
        `best_sequence_best_first`); costs declare it with ``repair_monotone``."""
        if not isinstance(self.operation, PlanCost):  # a user's function declares nothing
            return False
        return self.operation.repair_monotone and self.direction_change >= 0

    def operation_weight(self, graph: AndOrGraph, arc: int, phase: str) -> float:
        """The weight of one operation, computed on its own (for checks and small uses)."""
        if isinstance(self.operation, PlanCost):
            one = slice(arc, arc + 1)
            m = graph.node_masks
            batch = SplitBatch(
                m[graph.arc_parent[one]],
                m[graph.arc_base[one]],
                m[graph.arc_moving[one]],
                graph.arc_directions[one],
            )
            return float(self.operation.split_weights(graph.assembly, batch)[0])
        return float(self.operation(graph.hyperarc(arc), phase))


FEWEST_OPERATIONS = CostModel()
COST_MODELS = COSTS
"""The cost names repair accepts: the shared registry of `hyperarc.plans.costs`."""


__all__ = [
    "COST_MODELS",
    "FEWEST_OPERATIONS",
    "MAX_DIRECTION_CHANGE",
    "CostModel",
    "OperationCost",
]
