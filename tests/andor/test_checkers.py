"""User checkers plug into the generator's slot and can only narrow what is feasible."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hyperarc.andor import generate
from hyperarc.feasibility import (
    PredicateChecker,
    PruningChecker,
    SplitChecker,
    StabilityCheck,
    default_checkers,
)
from hyperarc.plans.counting import count_solution_trees
from hyperarc.readwrite import read_product
from hyperarc.synthetic import chain

SATELLITE = Path(__file__).resolve().parents[2] / "examples" / "satellite.yaml"


def test_a_user_predicate_narrows_the_graph() -> None:
    assembly = read_product(SATELLITE)
    calls = []

    def no_motion_along_minus_x(assembly, base, moving, direction) -> bool:
        calls.append((base, moving, direction))
        return direction != "-x"

    graph = generate(assembly, checkers=[PredicateChecker(no_motion_along_minus_x)])
    assert calls, "the predicate was never asked"
    assert all(isinstance(b, frozenset) and isinstance(m, frozenset) for b, m, _ in calls)
    names = {graph.node_name(i) for i in range(graph.n_nodes)}
    # B leaves only along -x, so it can never come off: FPMA and FPM... are unreachable.
    assert "FPMA" not in names and "FPMB" in names
    assert count_solution_trees(graph) == 0
    assert "FPMB" in {graph.node_name(int(i)) for i in graph.dead_ends}


def test_without_checkers_only_separability_remains() -> None:
    assembly = chain(5)  # discs in a row: only runs of discs are connected
    loose = generate(assembly, checkers=[], replace_defaults=True)
    strict = generate(assembly)
    assert strict.hyperarc_set() < loose.hyperarc_set()
    # Without the stability checker, any set of discs may lift off sideways.
    assert loose.n_nodes == 2**5 - 1


def test_user_checkers_add_to_the_defaults() -> None:
    # chain(5): the default stability check keeps only runs of discs; a permissive predicate
    # added to it must not bring the disconnected subsets back.
    assembly = chain(5)
    anything = PredicateChecker(lambda assembly, base, moving, direction: True)
    assert (
        generate(assembly, checkers=[anything]).hyperarc_set() == generate(assembly).hyperarc_set()
    )
    alone = generate(assembly, checkers=[anything], replace_defaults=True)
    assert (
        alone.hyperarc_set()
        == generate(assembly, checkers=[], replace_defaults=True).hyperarc_set()
    )
    explicit = generate(assembly, checkers=default_checkers(assembly), replace_defaults=True)
    assert explicit.hyperarc_set() == generate(assembly).hyperarc_set()


def test_a_checker_must_follow_the_protocol() -> None:
    import pytest

    with pytest.raises(TypeError, match="not a SplitChecker"):
        generate(chain(3), checkers=[lambda *args: True])  # a bare function is not a checker
    assert isinstance(StabilityCheck(), SplitChecker) and isinstance(
        StabilityCheck(), PruningChecker
    )
    assert not isinstance(PredicateChecker(lambda *a: True), PruningChecker)


def test_a_chain_of_three_rejecting_checkers_sees_only_live_splits() -> None:
    """Each checker in turn rejects some splits; later ones get the survivors only."""
    from hyperarc.feasibility import CheckerChain, SplitBatch

    assembly = chain(4)
    seen: list[int] = []

    def drop(moving_part: int):  # rejects the splits whose moving side is that one part
        def admit(assembly, batch):  # type: ignore[no-untyped-def]
            seen.append(len(batch))
            return np.where(batch.moving == (1 << moving_part), np.uint64(0), batch.directions)

        return type("Drop", (), {"name": f"drop {moving_part}", "admit": staticmethod(admit)})()

    moving = np.array([1, 2, 4, 8, 3], dtype=np.uint64)
    parent = np.full(5, 15, dtype=np.uint64)
    batch = SplitBatch(parent, parent ^ moving, moving, np.full(5, 3, dtype=np.uint64))
    out = CheckerChain((drop(0), drop(1), drop(2))).admit(assembly, batch)
    assert out.tolist() == [0, 0, 0, 3, 3]
    assert seen == [5, 4, 3]
