"""Replaying a plan on the geometry: each operation's moving side swept against its base.

The plan is a solution tree of the AND/OR graph (seed section II; list syntax of
`plans.trees.format_tree`). Its operations are taken in disassembly order (pre-order: the
whole product's split first). For each, the moving side is translated as one rigid body
along every direction the operation allows, to infinity, and checked against the parts of
the base side with the import's tolerance rules (`geometry.sweep_check`). This sweeps the
actual meshes of the two sides; it does not read the blocking table, so a hand-edited file or
a plan given as text is checked against the CAD model itself.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from hyperarc.andor import AndOrGraph
from hyperarc.cad.bodies import Body
from hyperarc.cad.geometry import SweepCheck, sweep_check
from hyperarc.cad.model import CadModel
from hyperarc.errors import InputError
from hyperarc.model.assembly import bits
from hyperarc.plans.trees import SolutionTree, task_name


@dataclass(frozen=True)
class StepCheck:
    """One operation of the plan and the sweep of its moving side along each direction."""

    step: int
    task: str
    moving: tuple[str, ...]
    base: tuple[str, ...]
    checks: tuple[SweepCheck, ...]

    @property
    def clear(self) -> bool:
        """The step can be done: along at least one of its directions nothing is hit."""
        return any(c.clear for c in self.checks)

    @property
    def direction(self) -> str | None:
        """The first collision-free direction, the one a replay moves along."""
        return next((c.direction for c in self.checks if c.clear), None)


@dataclass(frozen=True)
class Replay:
    steps: tuple[StepCheck, ...]

    @property
    def clear(self) -> bool:
        return all(s.clear for s in self.steps)


def replay_plan(
    bodies: Sequence[Body], model: CadModel, graph: AndOrGraph, tree: SolutionTree
) -> Replay:
    """Check every operation of `tree` on the meshes `bodies` (named as `model`'s parts)."""
    by_name = {b.name: b for b in bodies}
    missing = [p for p in model.parts if p not in by_name]
    if missing:
        raise InputError(model.source, None, f"the geometry has no body '{missing[0]}'")
    assembly = graph.assembly
    directions = assembly.directions
    steps = []
    for step, arc in enumerate(tree.arcs(), 1):
        hyperarc = graph.hyperarc(arc)
        moving = [assembly.parts[i] for i in bits(hyperarc.moving)]
        base = [assembly.parts[i] for i in bits(hyperarc.base)]
        checks = tuple(
            sweep_check(
                [by_name[n] for n in moving],
                [by_name[n] for n in base],
                directions,
                directions.index(name),
                model.length,
                resolution=model.options.resolution,
            )
            for name in hyperarc.directions
        )
        steps.append(StepCheck(step, task_name(graph, arc), tuple(moving), tuple(base), checks))
    return Replay(tuple(steps))
