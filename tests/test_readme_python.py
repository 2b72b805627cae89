"""The README's "From Python" block runs and prints what the README shows under it."""

from __future__ import annotations

import contextlib
import io
import os
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_the_from_python_section_prints_what_it_says() -> None:
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme.split("\n## From Python\n", 1)[1].split("\n## ", 1)[0]
    code, shown = re.findall(r"```(?:python|text)\n(.*?)```", section, flags=re.S)[:2]
    out = io.StringIO()
    cwd = os.getcwd()
    os.chdir(ROOT)  # the block names files relative to the checkout
    try:
        with contextlib.redirect_stdout(out):
            exec(compile(code, "README.md: From Python", "exec"), {})
    finally:
        os.chdir(cwd)
    assert out.getvalue() == shown
