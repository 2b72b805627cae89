"""The cache of derived models: in the user's cache folder, never beside the input, keyed by
the content and the options; read like any input (a damaged file is said and rebuilt)."""

from __future__ import annotations

import json
import warnings

import pytest

from hyperarc.cad import CadWarning, ImportOptions, import_cad
from hyperarc.cad.cache import CACHE_VERSION, cache_folder, cache_path

from .shapes import stack, write_scene


@pytest.fixture(scope="module")
def derived(tmp_path_factory):
    """A scene derived once: its bytes, its cache file's name and the good cache text."""
    folder = tmp_path_factory.mktemp("derived")
    scene = write_scene(stack(), folder / "stack.glb")
    model = import_cad(scene)
    target = cache_path(scene, ImportOptions().checked().key())
    assert target.is_file() and not model.cached and target.parent == cache_folder()
    assert sorted(p.name for p in folder.iterdir()) == ["stack.glb"]  # nothing beside it
    return scene.read_bytes(), target.name, target.read_text(encoding="utf-8"), model


@pytest.fixture
def scene(tmp_path, derived):
    data, _, _, _ = derived
    path = tmp_path / "stack.glb"
    path.write_bytes(data)
    return path


def _derive_once(scene, derived):
    """The scene beside its good cache file: (model, cache file, cache text)."""
    _, name, good, model = derived
    target = cache_folder() / name
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_text(good, encoding="utf-8")
    assert import_cad(scene).cached  # the copied cache is the scene's
    return model, target, good


@pytest.mark.parametrize(
    ("damage", "reason"),
    [
        (b"\x00\xff not json", "not UTF-8"),
        (b'{"cache_version": 4, "parts": ', "line 1"),
        (b"[1, 2, 3]", "expected a JSON object"),
        (b'{"cache_version": 4, "source": "x"}', "not a derived model"),
        (b'{"cache_version": 4, "a": NaN}', "NaN"),
    ],
)
def test_a_damaged_cache_is_said_once_and_derived_again(scene, derived, damage, reason) -> None:
    assert CACHE_VERSION == 4  # the damaged texts claim this version
    first, target, good = _derive_once(scene, derived)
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


def test_a_cache_whose_model_does_not_read_is_derived_again(scene, derived) -> None:
    first, target, good = _derive_once(scene, derived)
    data = json.loads(good)
    data["parts"] = ["base", "base", "cube"]  # valid JSON, not a valid assembly
    target.write_text(json.dumps(data), encoding="utf-8")
    with pytest.warns(CadWarning, match="not a derived model"):
        again = import_cad(scene)
    assert not again.cached and again.parts == first.parts


def test_another_version_is_ignored_without_a_warning(scene, derived) -> None:
    _, target, good = _derive_once(scene, derived)
    data = json.loads(good)
    data["cache_version"] = CACHE_VERSION - 1
    target.write_text(json.dumps(data), encoding="utf-8")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert not import_cad(scene).cached


def test_the_cli_prints_one_warning_line_and_goes_on(cli, scene, derived, tmp_path) -> None:
    _, name, _, _ = derived
    cache_folder().mkdir(parents=True, exist_ok=True)
    (cache_folder() / name).write_text("{", encoding="utf-8")
    run = cli("import", scene, "--out", tmp_path / "a.yaml")
    assert run.code == 0 and "derived in" in run.out
    lines = run.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("hyperarc: warning: damaged cache file")
    assert name in lines[0] and "Traceback" not in run.err
    written = json.loads((cache_folder() / name).read_text(encoding="utf-8"))
    assert written["cache_version"] == CACHE_VERSION


def test_the_key_holds_the_content_and_the_options(scene, tmp_path) -> None:
    key = ImportOptions().checked().key()
    copy = tmp_path / "copy" / "stack.glb"
    copy.parent.mkdir()
    copy.write_bytes(scene.read_bytes())
    assert cache_path(copy, key) == cache_path(scene, key)  # same bytes, same name: same model
    other = ImportOptions(deflection=0.02).checked().key()
    assert cache_path(scene, other) != cache_path(scene, key)
    copy.write_bytes(scene.read_bytes() + b"\0")
    assert cache_path(copy, key) != cache_path(scene, key)


def test_no_cache_writes_nothing(scene) -> None:
    before = set(cache_folder().iterdir()) if cache_folder().is_dir() else set()
    import_cad(scene, use_cache=False)
    after = set(cache_folder().iterdir()) if cache_folder().is_dir() else set()
    assert after == before
