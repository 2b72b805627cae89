"""The docs' console blocks run as a reader would run them, and print what the pages show.

A ```` ```console ```` block in a page of `docs/` is a session: ``$ COMMAND`` lines, each
followed by what it prints. Each block runs in a sandbox laid out like a clone (``examples``,
``out/``, ``.venv/bin/hyperarc`` running this checkout's code, ``../shared`` beside it when
the data are there), its commands one after another in one shell, from the sandbox's root. A
command must exit as the page implies (2 when it shows ``hyperarc: error:``, else 0, or 1 for
a search that found nothing), print no traceback, write every file it says it ``wrote``, and
print the lines the page shows, in order: a line ``...`` on the page stands for any number of
lines, and run times (``0.076 s``) are not compared. A command shown without output is only
run. Blocks of the satellite that draw nothing are quick; the others (real products, pictures,
feeders, Monte Carlo) are in the slow tier.
"""

from __future__ import annotations

import os
import re
import stat
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared"
DOCS = ROOT / "docs"
# The pages whose console blocks were checked by hand until session 10, and must stay covered.
CHECKED = ("plans.md", "repair.md", "feeders.md", "scheduling.md")
BLOCK = re.compile(r"^```console\n(?P<body>.*?)^```$", flags=re.S | re.M)
TIME = re.compile(r"\b\d+\.\d+ s\b")


@dataclass(frozen=True)
class Command:
    """One ``$`` line of a block (continuation lines joined) and the lines shown after it."""

    line: str
    shown: tuple[str, ...]


@dataclass(frozen=True)
class Block:
    """One console block: its page, the line it starts on, its commands."""

    page: str
    start: int
    commands: tuple[Command, ...]

    @property
    def quick(self) -> bool:
        """Only satellite commands that draw nothing (about 0.5 s of CPU each, mostly the
        start-up); other hyperarc commands are slow."""
        return all(
            not c.line.startswith(".venv")
            or ("examples/satellite.yaml" in c.line and "--draw" not in c.line)
            for c in self.commands
        )

    @property
    def needs_shared(self) -> bool:
        return any("../shared" in c.line for c in self.commands)


def parse(text: str, page: str) -> list[Block]:
    """The console blocks of a page's text."""
    blocks = []
    for match in BLOCK.finditer(text):
        commands: list[tuple[str, list[str]]] = []
        lines = iter(match["body"].splitlines())
        for line in lines:
            if line.startswith("$ "):
                command = line[2:]
                while command.endswith("\\"):
                    command = command[:-1] + "\n" + next(lines)
                commands.append((command, []))
            elif commands:
                commands[-1][1].append(line)
            else:
                raise AssertionError(f"{page}: console block opens with {line!r}, not a $ line")
        start = text.count("\n", 0, match.start()) + 1
        blocks.append(Block(page, start, tuple(Command(c, tuple(shown)) for c, shown in commands)))
    return blocks


def matches(shown: tuple[str, ...], printed: list[str]) -> bool:
    """Whether `printed` holds the `shown` lines in order, ``...`` standing for any lines
    (nothing shown: anything printed)."""
    if not shown:
        return True
    pattern = "".join(
        r"(?:.*\n)*?" if line == "..." else re.escape(_stable(line)) + r"\n" for line in shown
    )
    text = "".join(_stable(line) + "\n" for line in printed)
    return re.fullmatch(pattern + (r"(?:.*\n)*" if shown[-1] == "..." else ""), text) is not None


def _stable(line: str) -> str:
    return TIME.sub("<time> s", line.rstrip())


def _blocks() -> list[Block]:
    return [
        block
        for page in sorted(DOCS.glob("*.md"))
        for block in parse(page.read_text(encoding="utf-8"), page.name)
    ]


def _sandbox(tmp_path: Path) -> Path:
    """A clone-like folder: the examples, an empty ``out/``, ``.venv/bin`` running this
    checkout's code, and ``../shared`` when the data are there."""
    root = tmp_path / "hyperarc"
    (root / ".venv" / "bin").mkdir(parents=True)
    (root / "out").mkdir()
    (root / "examples").symlink_to(ROOT / "examples")
    hyperarc = root / ".venv" / "bin" / "hyperarc"
    hyperarc.write_text(f'#!/bin/sh\nexec "{sys.executable}" -m hyperarc "$@"\n')
    hyperarc.chmod(hyperarc.stat().st_mode | stat.S_IXUSR)
    (root / ".venv" / "bin" / "python").symlink_to(sys.executable)
    if SHARED.is_dir():
        (tmp_path / "shared").symlink_to(SHARED)
    return root


def _param(block: Block):
    return pytest.param(
        block, id=f"{block.page}:{block.start}", marks=[] if block.quick else [pytest.mark.slow]
    )


@pytest.mark.parametrize("block", [_param(b) for b in _blocks()])
def test_a_console_block_runs_and_prints_what_its_page_shows(block: Block, tmp_path) -> None:
    if block.needs_shared and not SHARED.is_dir():
        pytest.skip(f"needs the data folder {SHARED}")
    root = _sandbox(tmp_path)
    env = dict(
        os.environ,
        PYTHONPATH=str(ROOT / "src"),
        COLUMNS="100",
        NO_COLOR="1",
        XDG_CACHE_HOME=str(tmp_path / "cache"),  # a CAD import's cache: not the user's
    )
    for command in block.commands:
        where = f"{block.page}:{block.start}: `{command.line}`"
        result = subprocess.run(
            # The status of hyperarc, the pipeline's first command (`head` may end the rest).
            ["bash", "-c", f"{{ {command.line}\nstatus=${{PIPESTATUS[0]}}\n}} 2>&1\nexit $status"],
            cwd=root,
            capture_output=True,
            text=True,
            env=env,
            timeout=600,
            check=False,
        )
        printed = result.stdout.splitlines()
        assert "Traceback" not in result.stdout, f"{where} printed a traceback:\n{result.stdout}"
        error = any(line.startswith("hyperarc: error:") for line in command.shown)
        expected = {2} if error else {0, 1}
        assert result.returncode in expected, (
            f"{where} exited {result.returncode}:\n{result.stdout[-2000:]}"
        )
        assert matches(command.shown, printed), (
            f"{where} printed what the page no longer shows:\n"
            + "\n".join(printed[: len(command.shown) + 20])
        )
        for line in printed:
            wrote = re.match(r"wrote (\S+?):?(?: |$)", line)
            if wrote:
                written = root / wrote[1]
                assert written.is_file() and written.stat().st_size > 0, f"{where}: {line}"
                if written.suffix == ".png":
                    assert written.read_bytes()[:4] == b"\x89PNG", f"{where}: {line}"


def test_the_hand_checked_pages_have_console_blocks_that_are_run() -> None:
    pages = {block.page for block in _blocks() if block.commands}
    assert set(CHECKED) <= pages, set(CHECKED) - pages


def test_a_block_is_read_into_commands_and_their_lines() -> None:
    text = (
        "x\n```console\n$ hyperarc a \\\n    --b 1\none\n\n$ hyperarc c\n```\n"
        "```text\n$ not a console block\n```\n"
    )
    [block] = parse(text, "page.md")
    assert block.start == 2
    assert block.commands == (
        Command("hyperarc a \n    --b 1", ("one", "")),
        Command("hyperarc c", ()),
    )


def test_shown_lines_match_in_order_with_elisions_and_any_run_time() -> None:
    printed = ["head", "search: 44 nodes, 0.150 s", "middle", "tail"]
    assert matches(("head", "search: 44 nodes, 0.076 s", "..."), printed)
    assert matches(("head", "...", "tail"), printed)
    assert matches((), printed)
    assert not matches(("head", "search: 45 nodes, 0.150 s", "..."), printed)
    assert not matches(("head", "tail"), printed)  # lines left out need a ...
    assert not matches(("head", "...", "middle"), printed)  # and the end is compared
