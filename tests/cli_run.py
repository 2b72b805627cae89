"""Running the CLI in-process from a test: its exit status and what it printed."""

from __future__ import annotations

import contextlib
import io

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
