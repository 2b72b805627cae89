"""The cache of derived models is read like any input: a damaged file is said and rebuilt."""

from __future__ import annotations

import json
import warnings

import pytest

from hyperarc.cad import CadWarning, ImportOptions, import_cad
from hyperarc.cad.cache import CACHE_VERSION, cache_path

from .shapes import stack, write_scene


@pytest.fixture
def scene(tmp_path):
    return write_scene(stack(), tmp_path / "stack.glb")


def _derive_once(scene):
    """Import, return (model, its cache file, the cache text)."""
    model = import_cad(scene)
    target = cache_path(scene, ImportOptions().checked().key())
    assert target.is_file() and not model.cached
    return model, target, target.read_text(encoding="utf-8")


@pytest.mark.parametrize(
    ("damage", "reason"),
    [
        (b"\x00\xff not json", "not UTF-8"),
        (b'{"cache_version": 2, "parts": ', "line 1"),
        (b"[1, 2, 3]", "expected a JSON object"),
        (b'{"cache_version": 2, "source": "x"}', "not a derived model"),
        (b'{"cache_version": 2, "a": NaN}', "NaN"),
    ],
)
def test_a_damaged_cache_is_said_once_and_derived_again(scene, damage, reason) -> None:
    assert CACHE_VERSION == 2  # the damaged texts claim this version
    first, target, good = _derive_once(scene)
    target.write_bytes(damage)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        again = import_cad(scene)
    said = [str(w.message) for w in caught if issubclass(w.category, CadWarning)]
    assert len(said) == 1 and "damaged cache file, derived again" in said[0]
    assert str(target) in said[0] and reason in said[0] and "\n" not in said[0]
    assert not again.cached and again.assembly().parts == first.assembly().parts
    assert json.loads(target.read_text(encoding="utf-8"))["parts"] == json.loads(good)["parts"]
    assert import_cad(scene).cached  # replaced by a good one


def test_a_cache_whose_model_does_not_read_is_derived_again(scene) -> None:
    first, target, good = _derive_once(scene)
    data = json.loads(good)
    data["parts"] = ["base", "base", "cube"]  # valid JSON, not a valid assembly
    target.write_text(json.dumps(data), encoding="utf-8")
    with pytest.warns(CadWarning, match="not a derived model"):
        again = import_cad(scene)
    assert not again.cached and again.parts == first.parts


def test_another_version_is_ignored_without_a_warning(scene) -> None:
    _, target, good = _derive_once(scene)
    data = json.loads(good)
    data["cache_version"] = CACHE_VERSION - 1
    target.write_text(json.dumps(data), encoding="utf-8")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert not import_cad(scene).cached


def test_the_cli_prints_one_warning_line_and_goes_on(cli, scene, tmp_path) -> None:
    out = tmp_path / "a.yaml"
    assert cli("import", scene, "--out", out).code == 0
    (target,) = tmp_path.glob(".stack.glb.hyperarc-*.json")
    target.write_text("{", encoding="utf-8")
    run = cli("import", scene, "--out", out)
    assert run.code == 0 and "derived in" in run.out
    lines = run.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("hyperarc: warning: damaged cache file")
    assert "Traceback" not in run.err
