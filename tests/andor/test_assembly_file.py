"""The native assembly file: completion of blocking, defaults, and one-line errors."""

from __future__ import annotations

import pytest

from hyperarc.andor import generate
from hyperarc.errors import InputError
from hyperarc.plans.counting import count_solution_trees
from hyperarc.readwrite import assembly_from_document, read_assembly

BASE = {"parts": ["F", "P", "M", "A", "B"]}


def test_issue_example_form_is_accepted() -> None:
    assembly = assembly_from_document(
        {
            "parts": ["F", "P", "M", "A", "B"],
            "contacts": [{"parts": ["P", "F"], "free": ["+z"]}, ["A", "M"]],
            "attachments": [{"parts": ["P", "F"], "kind": "bolt", "releasable": True}],
            "blocking": {"+z": {"A": ["F"]}},
        }
    )
    d = assembly.directions
    F, P, A = (assembly.part_index[n] for n in "FPA")
    # P leaves F only along +z: P hits F along every other direction...
    for name in d.names:
        assert bool(assembly.hits[d.index(name)][P] >> F & 1) == (name != "+z")
    # ...and F hits P along the opposite of every other direction.
    for name in d.names:
        assert bool(assembly.hits[d.index(name)][F] >> P & 1) == (name != "-z")
    # Declared blocking is completed by symmetry: A hits F along +z => F hits A along -z.
    assert assembly.hits[d.index("+z")][A] >> F & 1
    assert assembly.hits[d.index("-z")][F] >> A & 1
    assert not assembly.hits[d.index("-z")][A] >> F & 1


def test_blocking_along_a_locally_free_direction_restricts_it_further() -> None:
    """A part in a C-shaped clamp: free upward at its contact, blocked by the upper arm.

    Seed section II checks separability in two stages, local then global; the file states
    both and the planner applies both.
    """
    trapped = assembly_from_document(
        {
            "parts": ["A", "B"],
            "contacts": [{"parts": ["A", "B"], "free": ["+z"]}],
            "blocking": {"+z": {"A": ["B"]}},
        },
        source="clamp.yaml",
    )
    graph = generate(trapped)
    assert graph.n_hyperarcs == 0  # +z was the only local way out and the arm blocks it
    assert count_solution_trees(graph) == 0
    # With a side opening as well, the plan slides A out along +x only.
    open_side = assembly_from_document(
        {
            "parts": ["A", "B"],
            "contacts": [{"parts": ["A", "B"], "free": ["+z", "+x"]}],
            "blocking": {"+z": {"A": ["B"]}},
        }
    )
    graph = generate(open_side)
    assert count_solution_trees(graph) == 1
    (arc,) = graph.hyperarcs()
    # base holds A (the lowest part); B moves, along the opposite of A's way out.
    assert open_side.names(arc.base) == frozenset({"A"})
    assert arc.directions == ("-x",)


def test_declared_directions_are_closed_under_negation() -> None:
    assembly = assembly_from_document({**BASE, "directions": {"+d": [1, 1, 0]}})
    names = assembly.directions.names
    assert "+d" in names and "-d" in names
    k = names.index("+d")
    assert names[assembly.directions.opposite[k]] == "-d"
    assert len(names) == 8


def test_a_named_direction_is_also_written_with_a_sign() -> None:
    """Directions come in pairs +d <-> -d: a direction declared as d1 is also +d1."""

    def document(free: str, block: str) -> dict:
        return {
            "parts": ["A", "B", "C"],
            "directions": {"d1": [1, 1, 0]},
            "contacts": [{"parts": ["A", "B"], "free": [free, "+z"]}, ["B", "C"]],
            "blocking": {block: {"C": ["B"]}},
        }

    plain = assembly_from_document(document("d1", "d1"))
    signed = assembly_from_document(document("+d1", "+d1"))
    assert plain.directions.names == signed.directions.names  # the declared name is kept
    assert "d1" in plain.directions.names and "-d1" in plain.directions.names
    assert plain.hits == signed.hits
    assert generate(plain).hyperarc_set() == generate(signed).hyperarc_set()
    d = plain.directions
    assert d.index("+d1") == d.index("d1") and d.names[d.opposite[d.index("+d1")]] == "-d1"
    with pytest.raises(InputError, match="unknown direction '\\+d2'"):
        assembly_from_document(document("+d2", "d1"), source="x.yaml")


def test_attachment_defaults_by_kind() -> None:
    assembly = assembly_from_document(
        {
            **BASE,
            "attachments": [
                {"parts": ["F", "P"], "kind": "weld"},
                {"parts": ["P", "M"], "kind": "bolt"},
            ],
        }
    )
    assert [a.releasable for a in assembly.attachments] == [False, True]


@pytest.mark.parametrize(
    ("document", "place", "words"),
    [
        ({"parts": ["A", "A"]}, "parts[1]", "duplicate part name 'A'"),
        ({**BASE, "contacts": [["F", "Q"]]}, "contacts[0].parts[1]", "unknown part 'Q'"),
        ({**BASE, "contacts": [["F", "F"]]}, "contacts[0]", "in contact with itself"),
        ({**BASE, "contacts": [["F", "P"], ["P", "F"]]}, "contacts[1]", "already listed"),
        ({**BASE, "directions": {"d": [0, 0, 0]}}, "directions.d", "non-zero"),
        ({**BASE, "directions": {"d": [1, float("nan"), 0]}}, "directions.d", "finite"),
        ({**BASE, "directions": {"d": [2, 0, 0]}}, "directions.d", "same vector as direction '+x'"),
        ({**BASE, "blocking": {"+q": {"F": ["P"]}}}, "blocking.+q", "unknown direction"),
        ({**BASE, "blocking": {"+x": {"F": ["F"]}}}, "blocking.+x.F[0]", "cannot hit itself"),
        (
            {**BASE, "attachments": [{"parts": ["F", "P"], "kind": "tape"}]},
            "attachments[0].releasable",
            "no default",
        ),
        ({**BASE, "stability": "glued"}, "stability", "Input should be"),
        ({"parts": ["a b"]}, "parts", "expected a name"),
        ({"contacts": []}, "parts", "Field required"),
        ([1, 2], "document", "expected a mapping"),
    ],
)
def test_bad_documents_name_the_place(document, place: str, words: str) -> None:
    with pytest.raises(InputError) as caught:
        assembly_from_document(document, source="x.yaml")
    message = str(caught.value)
    assert message.startswith(f"x.yaml: {place}: "), message
    assert words in message
    assert "\n" not in message


def test_malformed_yaml_names_the_line(tmp_path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("parts: [A, B\ncontacts: []\n")
    with pytest.raises(InputError) as caught:
        read_assembly(path)
    assert str(caught.value).startswith(f"{path}: line ")
    assert "malformed YAML" in str(caught.value)


def test_malformed_json_names_the_line(tmp_path) -> None:
    path = tmp_path / "bad.json"
    path.write_text('{"parts": ["A",]}')
    with pytest.raises(InputError) as caught:
        read_assembly(path)
    assert "line 1 column" in str(caught.value) and "malformed JSON" in str(caught.value)
