"""AO*'s rounds under the expander's memory budget: a round's batch is the search's own
choice, so a chunk the budget refuses is expanded in halves, and the plan is the same; a
single node refused still stops the search with the budget's message."""

from __future__ import annotations

from unittest import mock

import pytest

from hyperarc.andor import Expander, generate
from hyperarc.errors import LimitExceeded
from hyperarc.plans.aostar import ao_star
from hyperarc.plans.best import best_plan
from hyperarc.plans.costs import resolve_cost
from hyperarc.synthetic import row_on_base

REFUSED = "generation stopped: splitting many nodes needs more than the memory budget"


def _refusing(most: int, calls: list[int]):
    """An `Expander.__call__` that refuses batches of more than `most` nodes (before any
    work, as the budget does) and records the size of every batch it is given."""
    real = Expander.__call__

    def call(self, nodes):
        calls.append(len(nodes))
        if len(nodes) > most:
            raise LimitExceeded(REFUSED)
        return real(self, nodes)

    return call


@pytest.mark.parametrize("name", ["complexity", "freedom"])
def test_a_refused_round_chunk_is_expanded_in_halves_to_the_same_plan(name: str) -> None:
    assembly = row_on_base(12)  # rounds of up to 64 nodes (its lookahead) with dp_limit 0
    cost = resolve_cost(name, assembly)
    calls: list[int] = []
    with mock.patch.object(Expander, "__call__", _refusing(5, calls)):
        result = ao_star(assembly, cost, dp_limit=0)
    assert any(size > 5 for size in calls)  # some chunk was refused ...
    assert result.plan is not None
    optimum = best_plan(generate(assembly), cost)
    assert optimum is not None
    assert result.plan.cost == pytest.approx(optimum.cost, rel=1e-12)  # ... and nothing lost
    assert result.expanded == ao_star(assembly, cost, dp_limit=0).expanded


def test_a_single_node_refused_stops_the_search_with_the_budget_s_message() -> None:
    assembly = row_on_base(12)
    calls: list[int] = []
    refuse = mock.patch.object(Expander, "__call__", _refusing(0, calls))
    with refuse, pytest.raises(LimitExceeded, match="memory budget"):
        ao_star(assembly, resolve_cost("complexity", assembly), dp_limit=0)
    assert calls == [1]  # the product alone, refused: no halving below one node
