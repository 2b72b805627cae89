"""A plan object carries its product's part names, and is refused by another product's graph.

Plans are trees of part masks; read against another product with as many parts, the masks
name other parts. QA (session 6) found a satellite plan replayed on a five-part CAD model.
"""

from __future__ import annotations

import pytest

import hyperarc
from hyperarc.errors import InputError
from hyperarc.model.assembly import Assembly
from hyperarc.plans.best import plan_tree
from hyperarc.plans.select import select_plans


def _satellite() -> Assembly:
    return hyperarc.load(hyperarc.example("satellite.yaml"))


def _renamed(assembly: Assembly) -> Assembly:
    """The same product with other part names: the same masks, another product."""
    import dataclasses

    return dataclasses.replace(assembly, parts=tuple(f"x{p}" for p in assembly.parts))


@pytest.mark.parametrize("search", ["dp", "aostar"])
def test_a_plan_knows_the_parts_of_its_product(search: str) -> None:
    satellite = _satellite()
    plan = select_plans(satellite, "operations", search=search).plans[0]
    assert plan.parts == satellite.parts


def test_a_plan_of_the_product_is_read_back_as_its_tree() -> None:
    satellite = _satellite()
    graph = hyperarc.generate(satellite)
    plan = select_plans(graph, "operations").plans[0]
    tree = plan_tree(graph, plan)
    assert hyperarc.format_tree(graph, tree).startswith("(FPMAB ")


def test_a_plan_of_another_product_with_as_many_parts_is_refused_by_name() -> None:
    satellite = _satellite()
    other = _renamed(satellite)
    plan = select_plans(satellite, "operations").plans[0]
    graph = hyperarc.generate(other)
    with pytest.raises(InputError, match=r"plan: a plan of other parts \(F, P, M, A, B\)"):
        plan_tree(graph, plan, source="plan")
