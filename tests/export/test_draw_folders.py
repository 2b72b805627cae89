"""``--draw DIR``: the folder is made when its parent exists, refused (one line) when not —
the rule output files follow (`fileio.output.check_output_target`)."""

from __future__ import annotations

from pathlib import Path

import pytest
from tests.cli_run import run

from hyperarc.errors import OutputError
from hyperarc.fileio.output import ensure_directory

ROOT = Path(__file__).resolve().parents[2]


def test_a_draw_folder_under_a_missing_folder_is_refused(tmp_path: Path) -> None:
    assert ensure_directory(tmp_path / "pictures") == tmp_path / "pictures"
    assert (tmp_path / "pictures").is_dir()
    with pytest.raises(OutputError, match=r"nodir/typo: output folder '.+ does not exist"):
        ensure_directory(tmp_path / "nodir" / "typo")
    assert not (tmp_path / "nodir").exists()


def test_repair_draw_into_a_mistyped_path_writes_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    target = tmp_path / "nodir" / "typo"
    argv = ["repair", str(ROOT / "examples" / "satellite.yaml"), "--replace", "M"]
    code, _, err = run([*argv, "--draw", str(target)], capsys)
    assert code == 2 and err.count("\n") == 1
    assert err.startswith(f"hyperarc: error: {target}: output folder '")
    assert err.strip().endswith("does not exist")
    assert not (tmp_path / "nodir").exists()
