"""One library call for a repair request: counts, listed or best sequences, with the policy.

The policy that used to live in the CLI: the exact count may outgrow the memory guard on big
products (the listing is lazy and still works, so the count is reported as unknown); the best
sequence is searched exactly first and, when the exact programme outgrows `max_states`, by
trying disassembly trees cheapest first (proven optimal for monotone costs, see
`best_sequence_best_first`). With a fixed disassembly tree only its reassemblies are searched.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass

from hyperarc.errors import LimitExceeded
from hyperarc.plans.trees import SolutionTree
from hyperarc.progress import StepProgress
from hyperarc.repair.best import (
    best_sequence,
    best_sequence_among,
    best_sequence_best_first,
    sequence_cost,
)
from hyperarc.repair.costs import FEWEST_OPERATIONS, CostModel
from hyperarc.repair.replace import (
    DEFAULT_MAX_STATES,
    ReassemblyCase,
    RepairProblem,
    RepairSequence,
    count_trees_with_terminals,
    reassembly_cases,
    replace_part,
    why_no_repair,
)

BEST_SAMPLE = 500
"""Disassembly trees the best-first fallback tries when the exact programme is too big."""


@dataclass(frozen=True)
class RepairReport:
    """What a repair request found.

    `cases` groups the complete sequences by kept tips (None when the count outgrew the
    guard; `count_limit` is then the guard's error); `sequences` are the listed (or the best)
    sequences with their costs; `best_exact` tells, for a best search, whether the answer is
    proven optimal (None when no best search was asked for) and `best_note` how it was found
    otherwise. `no_sequence` says why, when the request found no complete sequence at all
    (a failed search; see `why_no_repair`).
    """

    problem: RepairProblem
    model: CostModel
    fixed: SolutionTree | None
    cases: tuple[ReassemblyCase, ...] | None
    count_limit: LimitExceeded | None
    sequences: tuple[tuple[RepairSequence, float], ...]
    best_exact: bool | None
    best_note: str | None
    no_sequence: str | None = None

    @property
    def count(self) -> int | None:
        return None if self.cases is None else sum(case.sequences for case in self.cases)


def _fixed_cases(problem: RepairProblem, fixed: SolutionTree) -> tuple[ReassemblyCase, ...]:
    kept = problem.kept_tips(fixed)
    terminals = problem.reassembly_terminals(kept)
    after = count_trees_with_terminals(problem.graph, terminals)
    return (
        ReassemblyCase(
            tuple(problem.in_graph_order(kept)),
            tuple(problem.in_graph_order(terminals)),
            1,
            after,
        ),
    )


@dataclass(frozen=True)
class BestRepair:
    """The cheapest repair sequence and its total (None: there is none), whether it is the
    exact optimum, and a note saying what it is the cheapest of when it is not."""

    found: tuple[RepairSequence, float] | None
    exact: bool
    note: str | None = None


def best_repair(
    problem: RepairProblem,
    model: CostModel = FEWEST_OPERATIONS,
    *,
    fixed: SolutionTree | None = None,
    max_states: int = DEFAULT_MAX_STATES,
    sample: int = BEST_SAMPLE,
    progress: StepProgress | None = None,
) -> BestRepair:
    """The cheapest repair, decided once for `repair --best` and the report: the exact
    programme (`best_sequence`) within `max_states`, else best-first over the `sample`
    cheapest disassembly trees (exact when that search finishes); after a `fixed` tree,
    every reassembly is searched exactly.

    >>> from hyperarc.andor import generate
    >>> from hyperarc.repair import repair_problem
    >>> from hyperarc.synthetic import chain
    >>> chosen = best_repair(repair_problem(generate(chain(3)), "d1"))
    >>> chosen.exact, chosen.found[1]
    (True, 4.0)
    """
    if fixed is not None:
        sampled = best_sequence_among(problem, model, 1, fixed)
        return BestRepair(None if sampled is None else sampled[:2], True)
    try:
        return BestRepair(best_sequence(problem, model, max_states), True)
    except LimitExceeded:
        pass
    sampled = best_sequence_best_first(problem, model, sample, progress=progress)
    exact = bool(sampled and sampled[2])
    note = None if exact else (
        f"cheapest over the {sample} cheapest disassembly trees, each with its best "
        "reassembly; the exact search exceeded max_states"
    )
    return BestRepair(None if sampled is None else sampled[:2], exact, note)


def plan_repair(
    problem: RepairProblem,
    model: CostModel = FEWEST_OPERATIONS,
    *,
    best: bool = False,
    limit: int = 10,
    fixed: SolutionTree | None = None,
    max_states: int = DEFAULT_MAX_STATES,
    sample: int = BEST_SAMPLE,
    progress: StepProgress | None = None,
) -> RepairReport:
    """Count the complete repair sequences and list `limit` of them, or find the cheapest.

    `fixed` (a checked disassembly tree) restricts everything to the reassemblies after it.
    `max_states` guards the exact count and the exact best search; `sample` bounds the
    best-first fallback, whose trees tried `progress` hears.
    """
    cases: tuple[ReassemblyCase, ...] | None
    count_limit = None
    if fixed is not None:
        cases = _fixed_cases(problem, fixed)
    else:
        try:
            cases = tuple(reassembly_cases(problem, max_states))
        except LimitExceeded as exc:
            cases, count_limit = None, exc
    listed: list[tuple[RepairSequence, float]] = []
    best_exact: bool | None = None
    best_note: str | None = None
    if best:
        chosen = best_repair(
            problem, model, fixed=fixed, max_states=max_states, sample=sample, progress=progress
        )
        best_exact, best_note = chosen.exact, chosen.note
        if chosen.found is not None:
            listed.append(chosen.found)
    else:
        # A limit past a machine word means 'all' (islice takes at most sys.maxsize).
        for sequence in replace_part(problem, min(limit, sys.maxsize), fixed):
            total, costed = sequence_cost(problem, sequence, model)
            listed.append((costed, total))
    count = None if cases is None else sum(case.sequences for case in cases)
    asked = best or limit > 0
    failed = count == 0 or (count is None and asked and not listed)
    return RepairReport(
        problem,
        model,
        fixed,
        cases,
        count_limit,
        tuple(listed),
        best_exact,
        best_note,
        why_no_repair(problem) if failed else None,
    )


__all__ = ["BEST_SAMPLE", "BestRepair", "RepairReport", "best_repair", "plan_repair"]
