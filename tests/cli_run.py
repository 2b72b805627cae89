"""Running the CLI in-process from a test: its exit status and what it printed."""

from __future__ import annotations

import contextlib
import io
import os
import pty
import select
import subprocess
import sys
from pathlib import Path

import pytest

from hyperarc.cli import main


def run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    """(exit status, stdout, stderr) of ``hyperarc ARGV``."""
    try:
        main(argv)
        code = 0
    except SystemExit as exit_:
        code = int(exit_.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


def run_redirected(argv: list[str]) -> tuple[int, str, str]:
    """(exit status, stdout, stderr) of ``hyperarc ARGV`` without pytest's capture, for
    helpers that run several commands in one test; a non-integer exit status counts as 1."""
    out, err = io.StringIO(), io.StringIO()
    code = 0
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            main(argv)
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    return code, out.getvalue(), err.getvalue()


def completed(*args: str) -> subprocess.CompletedProcess[str]:
    """`run_redirected` as a `subprocess.CompletedProcess` (returncode, stdout, stderr): for
    tests written against ``python -m hyperarc`` whose subject is the command's output, not
    the process; a start-up costs about half a second of CPU per command."""
    code, out, err = run_redirected(list(args))
    return subprocess.CompletedProcess(list(args), code, out, err)


def stderr_on_a_terminal(
    *args: str, cwd: Path | None = None, columns: int = 120
) -> tuple[int, str]:
    """(exit status, what stderr showed) of ``hyperarc ARGS`` run with stdout and stderr on
    terminals of their own: progress is drawn only when both are (`hyperarc.terminal.watched`);
    stdout's terminal is read and dropped."""
    err_leader, err_follower = pty.openpty()
    out_leader, out_follower = pty.openpty()
    proc = subprocess.Popen(
        [sys.executable, "-m", "hyperarc", *args],
        stdout=out_follower,
        stderr=err_follower,
        cwd=cwd,
        env={**os.environ, "COLUMNS": str(columns)},
    )
    os.close(err_follower)
    os.close(out_follower)
    chunks, open_leaders = [], {err_leader, out_leader}
    while open_leaders:
        ready, _, _ = select.select(list(open_leaders), [], [])
        for leader in ready:
            try:
                data = os.read(leader, 4096)
            except OSError:  # the child closed the terminal
                data = b""
            if not data:
                open_leaders.discard(leader)
            elif leader == err_leader:
                chunks.append(data)
    os.close(err_leader)
    os.close(out_leader)
    return proc.wait(), b"".join(chunks).decode("utf-8", "replace")
