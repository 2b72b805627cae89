"""Hostile round 3 (issue 24), YAML: M3 (YAML 1.1 numbers read as text), M9 (YAML 1.1 booleans
and pydantic's wording), H6 (the reader slow within its own cap); and issue 21 item 4 (the C
loader keeps every check of the reader). Reproducers of `../shared/qa/hostile-round3.md`."""

from __future__ import annotations

import json
import random
import time
import tracemalloc
from pathlib import Path

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from hyperarc.errors import InputError
from hyperarc.fileio import reader
from hyperarc.fileio.reader import parse_document

SATELLITE = Path(__file__).resolve().parents[2] / "examples/satellite.yaml"


def test_the_c_loader_is_used_where_pyyaml_has_libyaml() -> None:
    if not yaml.__with_libyaml__:
        pytest.skip("PyYAML was built without libyaml")
    assert reader.YAML_LOADER.__name__ == "_FastLoader"


@pytest.mark.parametrize("loader", reader._LOADERS, ids=lambda c: c.__name__)
@pytest.mark.parametrize(
    "text, fragment",
    [
        ("a: &x 1\nb: *x\n", r"YAML aliases \(\*x\) are not allowed"),
        ("<<: *x\n", "aliases"),
        ("a: &x [1, *x]\n", "aliases"),
        ("a: 1\na: 2\n", "key 'a' appears twice"),
        ("a: {? [1, 2] : 3}\n", "unhashable key"),
        ("a: " + "9" * 31 + "\n", "31-digit integer"),
        ("a: " + "[" * 200 + "]" * 200 + "\n", "nested too deeply"),
        ("a: !!python/object:os.system x\n", "python/object"),
    ],
)
def test_both_loaders_keep_the_checks(loader, text, fragment) -> None:
    with pytest.raises(InputError, match=fragment) as caught:
        reader._parse_yaml(text, "d.yaml", loader)
    assert "\n" not in str(caught.value)


@pytest.mark.parametrize("loader", reader._LOADERS, ids=lambda c: c.__name__)
def test_core_schema_scalars(loader) -> None:
    text = (
        "a: [1e1, 1e11, 1e300, -2.5E-3, .inf, 010, 0x1F, 0o17, 7, true, False, ~, null, '']\n"
        "b: [yes, no, on, off, y, n, 1:30, 2024-01-31, '1e1', \"true\"]\n"
    )
    document = reader._parse_yaml(text, "d.yaml", loader)
    assert document["a"][:10] == [10.0, 1e11, 1e300, -2.5e-3, float("inf"), 10, 31, 15, 7, True]
    assert document["a"][10:] == [False, None, None, ""]
    assert document["b"][:9] == ["yes", "no", "on", "off", "y", "n", "1:30", "2024-01-31", "1e1"]
    assert document["b"][9:] == ["true"]


def test_m3_a_vertex_written_1e1_is_a_number(cli, tmp_path) -> None:
    """printf 'name: t\\nvertices: [[0,0],[1e1,0],[0,10]]\\n' > t.yaml && hyperarc feeder t.yaml"""
    part = tmp_path / "t.yaml"
    part.write_text("name: t\nvertices: [[0,0],[1e1,0],[0,10]]\n")
    same = tmp_path / "same.yaml"
    same.write_text("name: t\nvertices: [[0,0],[10.0,0],[0,10]]\n")
    run, reference = cli("feeder", part, "--json"), cli("feeder", same, "--json")
    assert run.code == 0, run.err

    def design(out: str) -> object:
        document = json.loads(out)
        return {k: v for k, v in document.items() if "second" not in k}

    assert design(run.out) == design(reference.out)


def test_m3_a_weight_written_1e300_is_refused_as_a_number_not_as_text(cli, tmp_path) -> None:
    weights = tmp_path / "w.yaml"
    weights.write_text("F: 1e300\n")
    run = cli("best", SATELLITE, "--cost", weights)
    assert run.code == 2 and "Traceback" not in run.err
    assert "got '1e300'" not in run.err  # not "expected a number, got '1e300'" (text)


def test_m9_yes_is_a_part_name_not_true(cli, tmp_path) -> None:
    """printf 'name: t\\nparts: [A, B, yes]\\n' > y.yaml && hyperarc graph y.yaml"""
    (tmp_path / "y.yaml").write_text("name: t\nparts: [A, B, yes]\n")
    run = cli("graph", tmp_path / "y.yaml", "--json")
    assert run.code == 0, run.err
    assert "yes" in run.out


@pytest.mark.parametrize(
    "line, place, given",
    [
        ('all_in_contact: "false"', "all_in_contact", "'false'"),
        ("all_in_contact: yes", "all_in_contact", "'yes'"),
        (
            'attachments: [{parts: [A, B], kind: bolt, releasable: "no"}]',
            "attachments[0].releasable",
            "'no'",
        ),
    ],
)
def test_m9_booleans_are_true_or_false_only(cli, clean_error, tmp_path, line, place, given):
    (tmp_path / "b.yaml").write_text(f"name: t\nparts: [A, B]\n{line}\n")
    run = cli("graph", tmp_path / "b.yaml")
    clean_error(run, "b.yaml", place, f"expected true or false, got {given}")


@pytest.mark.slow
def test_h6_floats_under_an_unknown_key_are_refused_quickly(cli, clean_error, tmp_path) -> None:
    """The H6 shape at a tenth of its size (80,000 floats, 1.6 MB); the C loader reads the
    whole 16 MB file in seconds (benchmarks/yaml_bench.py has the ratio)."""
    rng = random.Random(0)
    values = ", ".join(str(rng.random()) for _ in range(80_000))
    (tmp_path / "big.yaml").write_text(f"name: t\nparts: [A, B]\nx: [{values}]\n")
    start = time.monotonic()
    run = cli("graph", tmp_path / "big.yaml")
    clean_error(run, "big.yaml", "x")
    if yaml.__with_libyaml__:
        assert time.monotonic() - start < 10  # pure Python: 15 s on the loaded 2-core machine


def test_h6_the_alias_bomb_is_refused_in_milliseconds() -> None:
    names = ", ".join(f"n{k}" for k in range(1000))
    aliases = ", ".join(["*x"] * 10000)
    text = f"parts: [A, B]\nunstable: [&x [{names}], {aliases}]\n"
    start = time.monotonic()
    with pytest.raises(InputError, match="aliases"):
        parse_document(text, "bomb.yaml")
    assert time.monotonic() - start < 2


# Plain data a YAML or JSON writer can write out: text keys, lists, text, integers, finite
# floats, booleans and None. Text of letters only, so a YAML 1.1 writer (PyYAML's) quotes
# exactly the words that are special in YAML 1.2 too (true, null, ...).
_WORDS = st.text("abcdefghijklmnopqrstuvwxyzTFN_", min_size=0, max_size=8)
_SCALARS = (
    st.none()
    | st.booleans()
    | st.integers(-(10**20), 10**20)
    | st.floats(allow_nan=False, allow_infinity=False)
    | _WORDS
)
_DATA = st.recursive(
    _SCALARS,
    lambda inner: st.lists(inner, max_size=5) | st.dictionaries(_WORDS, inner, max_size=5),
    max_leaves=30,
)


@pytest.mark.parametrize("loader", reader._LOADERS, ids=lambda c: c.__name__)
@settings(max_examples=60, deadline=None, derandomize=True, database=None)
@given(data=_DATA)
def test_documents_read_back_as_written(loader, data) -> None:
    # H6: the document is built from the parser's events, not from a node tree; JSON text
    # (YAML 1.2 flow style) and PyYAML's block style must both read back as the data.
    for text in (json.dumps(data), yaml.safe_dump(data, default_flow_style=False)):
        assert reader._parse_yaml(text, "d.yaml", loader) == data


def test_h6_reading_holds_the_data_not_a_node_tree() -> None:
    # 50,000 floats: the data is a list of floats (about 32 bytes each); the node tree that
    # was composed first held a node and two marks per scalar (about 600 bytes each).
    rng = random.Random(1)
    text = "x: [" + ", ".join(str(rng.random()) for _ in range(50_000)) + "]\n"
    tracemalloc.start()
    try:
        document = parse_document(text, "big.yaml")
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert len(document["x"]) == 50_000
    assert peak < 50_000 * 100, f"{peak / 2**20:.1f} MB traced while reading"


@pytest.mark.parametrize("loader", reader._LOADERS, ids=lambda c: c.__name__)
@pytest.mark.parametrize(
    "first, fragment",
    [("a: *x", "aliases"), ("a: 1\na: 2", "appears twice"), ("a: " + "[" * 70, "too deeply")],
)
def test_h6_a_refusal_comes_before_the_rest_is_read(loader, first, fragment) -> None:
    # The rest of the document is unreadable (an unclosed list): the refusal at the first
    # lines shows the reader stopped there instead of parsing the whole file first.
    text = first + "\nb: [" + ", ".join(["1.5"] * 10_000) + "\n"
    with pytest.raises(InputError, match=fragment):
        reader._parse_yaml(text, "d.yaml", loader)


@pytest.mark.parametrize("loader", reader._LOADERS, ids=lambda c: c.__name__)
def test_h6_an_unknown_top_level_key_is_refused_before_its_value_is_read(loader) -> None:
    # The value after `x:` is unreadable (an unclosed list): the refusal names `x`, so the
    # reader stopped at the key instead of parsing its value.
    text = "name: t\nparts: [A, B]\nx: [" + ", ".join(["1.5"] * 10_000) + "\n"
    with pytest.raises(InputError, match=r"d.yaml: x: unknown key \(expected one of a, name"):
        reader._parse_yaml(text, "d.yaml", loader, keys=frozenset({"name", "parts", "a"}))
    # Without keys the same text is a syntax error; nested keys are never checked.
    with pytest.raises(InputError, match="malformed YAML"):
        reader._parse_yaml(text, "d.yaml", loader)
    nested = "name: t\nparts: {x: 1}\n"
    assert reader._parse_yaml(nested, "d.yaml", loader, keys=frozenset({"name", "parts"})) == {
        "name": "t",
        "parts": {"x": 1},
    }


def test_h6_json_and_merged_keys_are_checked_after_parsing() -> None:
    keys = frozenset({"name", "parts"})
    with pytest.raises(InputError, match=r"d\.json: x: unknown key"):
        parse_document('{"name": "t", "x": 1}', "d.json", json_only=True, keys=keys)
    with pytest.raises(InputError, match=r"d\.yaml: x: unknown key"):
        parse_document("name: t\n<<: {x: 1}\n", "d.yaml", keys=keys)


def test_h6_the_16_mb_file_is_refused_at_its_unknown_key(cli, clean_error, tmp_path) -> None:
    """The reproducer's shape (floats under an unknown key, here 200,000 of them): the
    assembly reader names the key; tracemalloc shows nothing of the list was built."""
    rng = random.Random(0)
    values = ", ".join(str(rng.random()) for _ in range(200_000))
    (tmp_path / "big.yaml").write_text(f"name: t\nparts: [A, B]\nx: [{values}]\n")
    run = cli("graph", tmp_path / "big.yaml")
    clean_error(run, "big.yaml", "x: unknown key (expected one of all_in_contact")
    from hyperarc.readwrite.assembly_file import read_assembly

    tracemalloc.start()
    try:
        with pytest.raises(InputError, match="unknown key"):
            read_assembly(tmp_path / "big.yaml")
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    # The bytes and the decoded text (2 x 4 MB); the 200,000 floats would add 6.4 MB more.
    assert peak < 2.5 * len(values)


def test_m7_a_huge_input_limit_says_how_many_digits(cli, clean_error, monkeypatch) -> None:
    """HYPERARC_MAX_INPUT_BYTES=99999999999999999999999999999 hyperarc graph satellite.yaml"""
    monkeypatch.setenv("HYPERARC_MAX_INPUT_BYTES", "9" * 29)
    run = cli("graph", SATELLITE)
    clean_error(run, "HYPERARC_MAX_INPUT_BYTES", "at most 18 digits")
    assert "positive" not in run.err
