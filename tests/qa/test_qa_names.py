"""Issue 10, defects 7-9 and node ids: one name rule, enforced where names enter."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from hyperarc.errors import InputError, ParameterError
from hyperarc.model import Assembly, Attachment, Contact, make_direction_set
from hyperarc.model.names import MAX_NAME_LENGTH, check_name, name_problem, part_name_problem

BASE = "parts: [A, B]\ncontacts: [[A, B]]\n"


def write(tmp_path: Path, text: str, name: str = "a.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


BAD_CHARACTERS = ["\\x01", "\\x0b", "\\x1b", "\\x00", "\\ud800", "\\u200b", "\\n", "\\u2028"]


def documents(char: str) -> dict[str, str]:
    """An assembly document with `char` (a YAML escape) in each kind of name."""
    return {
        "name": f'{BASE}name: "X{char}Y"\n',
        "kind": f'{BASE}attachments: [{{parts: [A, B], kind: "bo{char}lt", releasable: true}}]\n',
        "attachment name": (
            f'{BASE}attachments: [{{parts: [A, B], kind: bolt, name: "n{char}"}}]\n'
        ),
        "direction": f'{BASE}directions: {{"d{char}": [1, 1, 0]}}\n',
        "part": f'parts: ["A{char}", B]\n',
    }


@pytest.mark.parametrize("char", BAD_CHARACTERS)
@pytest.mark.parametrize("where", ["name", "kind", "attachment name", "direction", "part"])
def test_defects_7_and_8_bad_characters_are_refused_where_names_enter(
    cli, clean_error, tmp_path, char, where
) -> None:
    path = write(tmp_path, documents(char)[where])
    out = tmp_path / "g.graphml"
    for args in (("graph", path, "--out", out), ("graph", path, "--json")):
        run = cli(*args)
        clean_error(run, "a.yaml")
        # The line itself is terminal-safe: no raw escape or control character.
        assert run.err.strip().isprintable(), repr(run.err)
        assert not out.exists()


def test_defect_8_unicode_names_that_are_printable_still_work(cli, tmp_path) -> None:
    path = write(
        tmp_path,
        f"{BASE}name: Pumpe für Wasser ✓\n"
        "attachments: [{parts: [A, B], kind: Schraube, releasable: true, name: M6 Schraube}]\n",
    )
    for suffix in (".json", ".graphml", ".dot"):
        out = tmp_path / f"g{suffix}"
        run = cli("graph", path, "--out", out)
        assert run.code == 0, run.err
        assert "Pumpe für Wasser" in out.read_text(encoding="utf-8")
    json.loads((tmp_path / "g.json").read_text(encoding="utf-8"))


@pytest.mark.parametrize("parts", ['["A\\n", "A"]', '["A\\n", "B"]', '["A ", "B"]'])
def test_defect_9_trailing_newline_is_not_a_part_name(cli, clean_error, tmp_path, parts) -> None:
    path = write(tmp_path, f"parts: {parts}\n")
    clean_error(cli("graph", path), "a.yaml", "parts")


@pytest.mark.parametrize("node", ["null", "NaN", "true", "false", "1.5", "[1]", '"A\\u0000"'])
def test_blocking_graph_node_ids_must_be_text_or_integers(cli, clean_error, tmp_path, node) -> None:
    for axis in "XYZ":
        (tmp_path / f"GeomConstraints_POS_{axis}.json").write_text(
            f'{{"nodes": [{{"id": {node}}}, {{"id": "B"}}], "links": []}}'
        )
    run = cli("graph", tmp_path)
    clean_error(run, "GeomConstraints_POS_X.json", "NaN" if node == "NaN" else "nodes[0]")
    assert "None" not in run.out and "True" not in run.out


@pytest.mark.parametrize("link", ["null", "true", "1.0"])
def test_blocking_graph_link_ends_must_be_text_or_integers(
    cli, clean_error, tmp_path, link
) -> None:
    for axis in "XYZ":
        (tmp_path / f"GeomConstraints_POS_{axis}.json").write_text(
            '{"nodes": [{"id": 1}, {"id": "True"}, {"id": "None"}], '
            f'"links": [{{"source": 1, "target": {link}}}]}}'
        )
    clean_error(cli("graph", tmp_path), "GeomConstraints_POS_X.json", "links[0].target")


def test_integer_node_ids_are_part_names(cli, tmp_path) -> None:
    for axis in "XYZ":
        (tmp_path / f"GeomConstraints_POS_{axis}.json").write_text(
            '{"nodes": [{"id": 1}, {"id": 2}], "links": [{"source": 1, "target": 2}]}'
        )
    run = cli("graph", tmp_path, "--json")
    assert run.code == 0, run.err


def test_contacts_file_pairs_must_be_names(cli, clean_error, tmp_path) -> None:
    for axis in "XYZ":
        (tmp_path / f"GeomConstraints_POS_{axis}.json").write_text(
            '{"nodes": [{"id": "A"}, {"id": "B"}], "links": []}'
        )
    contacts = write(tmp_path, "[[A, null]]\n", "c.yaml")
    clean_error(cli("graph", tmp_path, "--contacts", contacts), "c.yaml", "contacts[0][1]")


def test_part_file_name_follows_the_rule(cli, clean_error, tmp_path) -> None:
    path = write(tmp_path, 'name: "L\\x1b[31m"\nvertices: [[0, 0], [2, 0], [2, 1], [0, 1]]\n')
    clean_error(cli("orient", path), "a.yaml", "name")


# ----------------------------------------------------------------- the rule in the API


def test_the_rule() -> None:
    assert name_problem("Pumpe für Wasser") is None
    assert name_problem("") is not None and name_problem("", allow_empty=True) is None
    assert "surrogate" in name_problem("X\ud800Y")
    assert "U+001B" in name_problem("a\x1bb")
    assert "space" in name_problem(" a")
    assert "characters long" in name_problem("x" * (MAX_NAME_LENGTH + 1))
    assert part_name_problem("A\n") is not None
    assert part_name_problem("a+b") is not None
    assert part_name_problem("9_001") is None
    with pytest.raises(ValueError, match="kind"):
        check_name("\x00", "kind")


@pytest.mark.parametrize(
    "build, parameter",
    [
        (lambda: Assembly(("A", "A\n")), "parts"),
        (lambda: Assembly(("A", "A")), "parts"),
        (lambda: Assembly(()), "parts"),
        (lambda: Assembly(("A", "B"), name="x\x1b"), "name"),
        (lambda: Assembly(("A", "B"), stability="maybe"), "stability"),
        (lambda: Assembly(("A", "B"), contacts=(Contact(0, 5),)), "contacts"),
        (lambda: Contact(1, 1), "second"),
        (lambda: Contact(-1, 1), "first"),
        (lambda: Attachment((0,), "bolt", True), "parts"),
        (lambda: Attachment((0, 1), "bo\x00lt", True), "kind"),
        (lambda: Attachment((0, 0), "bolt", True), "parts"),
    ],
)
def test_model_constructors_check_their_values(build, parameter) -> None:
    with pytest.raises(ParameterError) as caught:
        build()
    assert isinstance(caught.value, ValueError)
    assert str(caught.value).startswith(parameter)


def test_direction_names_are_checked_in_the_api() -> None:
    with pytest.raises(InputError, match=r"direction 'd\\x01'"):
        make_direction_set({"d\x01": (1.0, 1.0, 0.0)})
