"""Why a written node names no subassembly: the reason errors quote (`Assembly.name_problem`)."""

from __future__ import annotations

import pytest

import hyperarc
from hyperarc.model.assembly import Assembly
from hyperarc.readwrite.assembly_file import assembly_from_document

SATELLITE = hyperarc.load(hyperarc.example("satellite.yaml"))


def _long_names() -> Assembly:
    document = {"parts": ["base", "lid", "pin"], "contacts": [["base", "lid"], ["lid", "pin"]]}
    return assembly_from_document(document, "long_names")


@pytest.mark.parametrize(
    ("text", "why"),
    [
        ("F+Q", "no part 'Q'"),
        ("FQ", "no part 'Q'"),
        ("FPF", "part 'F' named twice"),
        ("FP+P", "part 'P' named twice"),
        ("F+", "an empty name"),
        ("FP+M", ""),
        ("FPM", ""),
    ],
)
def test_one_letter_parts_name_the_first_wrong_name(text: str, why: str) -> None:
    assert SATELLITE.name_problem(text) == why


def test_longer_names_are_read_whole_between_plus_signs() -> None:
    product = _long_names()
    assert product.name_problem("base+lod") == "no part 'lod'"
    assert product.name_problem("base+lid") == ""
    assert product.name_problem("lid+lid") == "part 'lid' named twice"


def test_a_name_it_accepts_is_one_parse_node_reads() -> None:
    for text in ("FPM", "A", "FPMAB"):
        assert SATELLITE.name_problem(text) == ""
        SATELLITE.parse_node(text)  # no KeyError
