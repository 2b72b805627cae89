"""Issue 22 item 3: on a product with long part names the text printers use the drawings'
short symbols with a legend, no line passes 200 characters, and --full-names is the old form."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml
from tests.cli_run import completed

from hyperarc.plans.labels import MAX_LINE

PARTS = [f"cement_mixer_truck_part_{k}" for k in range(1, 31)]
FULL_PRODUCT = "+".join(PARTS)  # 788 characters: the product's full name


@pytest.fixture(scope="module")
def product(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """30 discs in a tube with long names (`hyperarc.synthetic.chain` renamed): few splits."""
    n = len(PARTS)
    document = {
        "name": "long-names",
        "parts": PARTS,
        "contacts": [[PARTS[k], PARTS[k + 1]] for k in range(n - 1)],
        "blocking": {"+x": {PARTS[k]: PARTS[k + 1 :] for k in range(n - 1)}},
    }
    path = tmp_path_factory.mktemp("long") / "long.yaml"
    path.write_text(yaml.safe_dump(document))
    return path


COMMANDS = {
    "plans": ["plans", "{f}", "--limit", "2", "--sequences", "1"],
    "explain": ["explain", "{f}", "--limit", "5"],
    "best": ["best", "{f}"],
    "repair": ["repair", "{f}", "--replace", "cement_mixer_truck_part_15", "--limit", "1"],
    "schedule": ["schedule", "{f}", "--runs", "20", "--max-states", "0"],
    "graph": ["graph", "{f}"],
}


def run(product: Path, command: str, *extra: str) -> str:
    args = [a.format(f=product) for a in COMMANDS[command]]
    for option in extra[::2]:  # an option given again replaces the table's (no repeats)
        if option.startswith("--") and option in args:
            at = args.index(option)
            del args[at : at + 2]
    # In-process: the tests read the text printed, not the process (a start-up per command
    # was most of this file's time).
    result = completed(*args, *extra)
    assert result.returncode == 0, result.stderr
    return result.stdout


def legend(text: str) -> dict[str, str]:
    """The ``symbols: 1 name, 2 name, ...`` lines (wrapped) read back as symbol -> name."""
    lines = text.splitlines()
    start = next(k for k, line in enumerate(lines) if line.startswith("symbols: "))
    body = " ".join(line.strip() for line in lines[start:])[len("symbols: ") :]
    return dict(pair.split(" ", 1) for pair in body.split(", "))


@pytest.mark.parametrize("command", list(COMMANDS))
def test_short_by_default_with_a_legend(product: Path, command: str) -> None:
    text = run(product, command)
    longest = max(len(line) for line in text.splitlines())
    assert longest <= MAX_LINE, f"{command}: a line of {longest} characters"
    assert FULL_PRODUCT not in re.sub(r"\s", "", text)
    if command == "graph":  # no subassembly named (no dead end): no legend either
        assert "symbols: " not in text
        return
    # The legend maps each symbol back to its part, once, in part order.
    assert legend(text) == {str(k + 1): name for k, name in enumerate(PARTS)}
    assert text.count("symbols: ") == 1


@pytest.mark.parametrize("command", ["plans", "best", "schedule"])
def test_full_names_is_the_old_form(product: Path, command: str) -> None:
    text = run(product, command, "--full-names")
    assert "symbols: " not in text
    # The whole product's name is printed (the plan's root), wrapped across lines.
    assert FULL_PRODUCT in re.sub(r"\s", "", text)


def test_plans_symbols_stand_for_the_tree(product: Path) -> None:
    """The short tree is the full tree with each subassembly renamed (first plan: the
    chain taken apart from the last disc)."""
    short = run(product, "plans", "--limit", "1").splitlines()[1]
    assert short.startswith("1. (1-30 1-29|30 (1-29 1-28|29 ")


def test_explain_table_stays_aligned(product: Path) -> None:
    rows = [line for line in run(product, "explain", "--limit", "5").splitlines()[2:7]]
    assert all(row.startswith("  ") for row in rows)
    # The reason column starts at the same place in every row.
    starts = {re.match(r"  \S+\s+\S+\s+", row).end() for row in rows}  # type: ignore[union-attr]
    assert len(starts) == 1, rows
    assert "2-30 leaves 1 along" in "\n".join(rows)
