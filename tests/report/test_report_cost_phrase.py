"""The report names the cost as best does, with its device accuracy (QA, session 6)."""

from __future__ import annotations

import hyperarc
from hyperarc.plans.costs import resolve_cost
from hyperarc.report import assembly_report


def test_the_plans_note_names_the_accuracy_of_an_entropy_cost() -> None:
    satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    graph = hyperarc.generate(satellite)
    report = assembly_report(graph, cost=resolve_cost("entropy", satellite, accuracy=0.2))
    assert "under the cost 'entropy' (accuracy 0.2), cheapest first" in report.plans_note
    plain = assembly_report(graph, cost="operations")
    assert "under the cost 'operations', cheapest first" in plain.plans_note
