"""Options that would exhaust the machine or overflow get a one-line error or a safe meaning."""

from __future__ import annotations

import importlib
import subprocess
import typing
from pathlib import Path

import pytest

from hyperarc.limits import LIMITS, UNBOUNDED, Bound

ROOT = Path(__file__).resolve().parents[2]


def run(*args: str) -> subprocess.CompletedProcess:
    """``hyperarc ARGS`` in-process (`tests.cli_run.completed`): the tests read the status and
    the error line, not the process."""
    from tests.cli_run import completed

    return completed(*args)


@pytest.mark.parametrize("command", ["feeder", "simulate"])
def test_too_many_candidate_angles_is_refused(command: str) -> None:
    result = run(command, str(ROOT / "examples/parts/rectangle.yaml"), "--angles", "100000")
    assert result.returncode == 2
    assert result.stderr.strip() == (
        "hyperarc: error: --angles: expected at most 3600 (one per 0.1 deg), got 100000"
    )


def test_repair_takes_the_graph_options_of_graph() -> None:
    pump = ROOT.parent / "shared/data/aplan-benchmark/005_centrifugal_pump"
    result = run("repair", str(pump), "--replace", "9_001", "--max-nodes", "10")
    assert result.returncode == 2
    assert "more than 10 nodes" in result.stderr and "Traceback" not in result.stderr


# ------------------------------------------------ the Limits page against hyperarc.limits


def _page() -> str:
    return " ".join((ROOT / "docs" / "limits.md").read_text("utf-8").split())


def _constant(path: str) -> object:
    module, _, name = path.rpartition(".")
    return getattr(importlib.import_module(module), name)


@pytest.mark.parametrize("bound", LIMITS, ids=lambda b: b.options[0])
def test_every_bound_is_on_the_limits_page_with_its_value(bound: Bound) -> None:
    rows = [
        line
        for line in (ROOT / "docs" / "limits.md").read_text("utf-8").splitlines()
        if line.strip().startswith("|")
    ]
    row = next((r for r in rows if f"`{bound.options[0]}`" in r), None)
    assert row is not None, f"docs/limits.md has no row for {bound.options[0]}"
    for option in bound.options:
        assert f"`{option}`" in row, (option, row)
    assert f"**{bound.value}**" in row, (bound.value, row)
    assert bound.constant.rpartition(".")[2] in row, (bound.constant, row)
    # The table's value is the code's: the constant it names holds it.
    value = _constant(bound.constant)
    if isinstance(value, tuple):  # a (low, high) range
        value = value[1]
    if bound.value[0].isdigit():
        assert f"{value:,.0f}" == bound.value, (bound.constant, value)


@pytest.mark.parametrize("option, reason", UNBOUNDED, ids=[o for o, _ in UNBOUNDED])
def test_every_unbounded_count_says_why_on_the_page(option: str, reason: str) -> None:
    assert f"`{option}` ({reason})" in _page()


def _count_options() -> set[str]:
    """'command --option' for every integer option of the command line."""
    from hyperarc.cli import app

    def commands(group):
        yield from group.registered_commands
        for sub in group.registered_groups:
            yield from commands(sub.typer_instance)

    found = set()
    for command in commands(app):
        hints = typing.get_type_hints(command.callback, include_extras=True)
        for name, hint in hints.items():
            if typing.get_origin(hint) is typing.Annotated:
                hint = typing.get_args(hint)[0]
            if hint is int or hint == int | None:
                found.add(f"{command.name or command.callback.__name__} --{name.replace('_', '-')}")
    return found


def test_every_integer_option_has_a_bound_or_a_reason() -> None:
    bounded = {option for bound in LIMITS for option in bound.options}
    exempt = {option for option, _ in UNBOUNDED}
    options = _count_options()
    assert "best --k" in options and "schedule --fixture-slots" in options  # the walk works
    missing = sorted(
        option
        for option in options
        if option not in bounded
        and option not in exempt
        and f"--{option.split('--')[1]}" not in exempt
    )
    assert missing == [], f"count options with no documented bound: {missing}"


@pytest.mark.parametrize(
    "args, message",
    [
        (
            ("repair", "--replace", "M", "--max-states", "10000001"),
            "--max-states: expected at most 10,000,000, got 10,000,001",
        ),
    ],
)
def test_repair_states_are_bounded(cli, clean_error, args, message) -> None:
    command, *rest = args
    clean_error(cli(command, ROOT / "examples/satellite.yaml", *rest), message)
