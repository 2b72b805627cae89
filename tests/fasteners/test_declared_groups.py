"""A group the user declares (--group) is kept when an automatic trapped group would overlap
it: trapped groups are formed from the other parts, and a user name like an automatic one
keeps it (QA round, session 5)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from hyperarc.cad.fasteners import fasten_import, trapped_groups
from hyperarc.readwrite import assembly_from_document

from .test_groups import bearing

BEARING = Path(__file__).parents[1] / "cad" / "corpus" / "bearing_20x37x9" / "bearing_20x37x9.stp"


def _fastened(groups: dict[str, list[str]]):
    return fasten_import([], bearing(), size=1.0, fasteners="off", groups=groups)


def test_a_declared_group_is_kept_and_never_absorbed() -> None:
    done = _fastened({"balls": ["ball_*"]})
    # Without the balls the rings come apart (the cover lifts off, the outer ring follows),
    # so nothing else is trapped: the user's unit stays as given.
    assert done.groups == {"balls": ["ball_*"]}
    assert done.trapped == ()
    assert assembly_from_document(done.document).group_members["balls"] == (
        "ball_1",
        "ball_2",
        "ball_3",
    )


def test_a_trapped_group_forms_around_a_declared_one_and_takes_another_name() -> None:
    done = _fastened({"trapped_1": ["ball_1", "ball_2"]})
    assert done.groups == {
        "trapped_1": ["ball_1", "ball_2"],
        "trapped_2": ["outer", "ball_3", "inner"],
    }
    assert done.trapped == ("trapped_2",)
    read = assembly_from_document(done.document)
    assert read.group_members["trapped_1"] == ("ball_1", "ball_2")


def test_trapped_groups_skip_declared_groups() -> None:
    grouped = assembly_from_document(bearing(groups={"balls": ["ball_1", "ball_2"]}))
    assert trapped_groups(grouped) == {"trapped_1": ["outer", "ball_3", "inner"]}


@pytest.mark.slow
def test_the_bearing_keeps_the_users_balls(tmp_path) -> None:
    out = tmp_path / "b.yaml"
    done = subprocess.run(
        [sys.executable, "-m", "hyperarc", "import", str(BEARING), "--out", str(out),
         "--group", "balls=Ball#*"],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    groups = yaml.safe_load(out.read_text())["groups"]
    assert groups == {"balls": ["Ball#*"]}
    assert "  groups          balls (declared)\n" in done.stdout
