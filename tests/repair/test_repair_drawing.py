"""The repair trees' pictures name subassemblies as the repair's text does (qa 10:40)."""

from __future__ import annotations

import re

import pytest

import hyperarc
from hyperarc.drawing.repair import tree_diagram
from hyperarc.plans.labels import subassembly_names
from hyperarc.readwrite.assembly_file import assembly_from_document
from hyperarc.repair import best_sequence, repair_problem


def _long_named_chain(n: int):
    """`chain(n)`'s discs named ``disc_0``, ``disc_1``, ...: 11 of them join to 77 characters,
    past the short-name limit, while the repair search (exponential in the parts) stays
    cheap; 14 of chain's own short names cost a few seconds for the same drawing."""
    parts = [f"disc_{k}" for k in range(n)]
    return assembly_from_document(
        {
            "name": f"long-names-{n}",
            "parts": parts,
            "contacts": [[parts[k], parts[k + 1]] for k in range(n - 1)],
            "blocking": {"+x": {parts[k]: parts[k + 1 :] for k in range(n - 1)}},
        }
    )


@pytest.fixture(scope="module")
def long_named():
    # 11 discs: symbols 1-11, two of them two digits long, so subassemblies are ranges.
    graph = hyperarc.generate(_long_named_chain(11))
    problem = repair_problem(graph, "disc_6")
    return problem, best_sequence(problem)[0]


def _names(source: str) -> list[str]:
    """The boxes' labels and the tasks' ``base|moving`` (each label's first line; the
    second is a direction such as ``+x``)."""
    labels = re.findall(r'(?<![a-z])label="([^"]*)"', source) + re.findall(
        r'xlabel="([^"]*)"', source
    )
    return [label.split("\n")[0] for label in labels]


@pytest.mark.parametrize("phase", ["disassembly", "reassembly"])
def test_long_names_drawn_in_the_texts_symbols_with_a_legend(long_named, phase):
    problem, sequence = long_named
    source = tree_diagram(problem, sequence, phase).source
    names = subassembly_names(problem.assembly)
    assert names.short
    assert names.name(problem.assembly.product) == "1-11"
    # Boxes and task labels: no joined part names, the root is the text's '1-11'.
    shown = _names(source)
    assert "7" in shown or "new 7" in shown  # disc_6, the target
    assert not any("+" in name for name in shown)
    assert f'n{problem.assembly.product} [label="1-11"' in source
    assert "disc_0+disc_1" not in source
    # The legend maps every symbol to its part.
    for symbol, part in names.labels.legend():
        assert f'<td align="right">{symbol}</td><td align="left">{part}</td>' in source


def test_full_names_draws_joined_names_without_legend(long_named):
    problem, sequence = long_named
    source = tree_diagram(problem, sequence, "disassembly", full_names=True).source
    whole = "+".join(problem.assembly.parts)
    assert f'label="{whole}"' in source
    assert "<table" not in source


def test_short_product_keeps_its_names():
    satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    problem = repair_problem(hyperarc.generate(satellite), "M")
    sequence = best_sequence(problem)[0]
    source = tree_diagram(problem, sequence, "disassembly").source
    assert "<table" not in source
    assert "(discard)" in source and 'label="M\n(discard)"' in source


def test_full_names_must_be_a_bool(long_named):
    problem, sequence = long_named
    with pytest.raises(TypeError, match="full_names"):
        tree_diagram(problem, sequence, "disassembly", full_names="yes")
