"""What the benchmarks that time this tree against a reference tree share.

A reference tree is a checkout of another revision with its own ``src`` (``--reference
DIR``). Every timing runs in a fresh interpreter per tree (``PYTHONPATH=TREE/src``), the
reference first, in the same command, so a ratio compares two runs under the same load.
Not a benchmark itself: ``reassembly_bench.py`` and ``kept_tip_bench.py`` import it (run as
scripts, their folder is on ``sys.path``).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
APLAN = ROOT.parent / "shared" / "data" / "aplan-benchmark"
AS1 = ROOT / "examples" / "as1_bolted" / "as1.yaml"


def parse_options(doc: str, repeat: int) -> argparse.Namespace:
    """The command line of such a benchmark: ``--reference DIR`` (required), ``--repeat N``
    (default `repeat`) and ``--only WORD`` (repeatable); `doc`'s first line describes it."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--reference", type=Path, required=True, help="the other tree")
    parser.add_argument("--repeat", type=int, default=repeat)
    parser.add_argument("--only", action="append", default=[], help="rows whose label has it")
    return parser.parse_args()


def wanted(label: str, only: Sequence[str]) -> bool:
    """Whether a row runs: every row without ``--only``, else those whose label has a word."""
    return not only or any(word in label for word in only)


def child_json(tree: Path, code: str, args: Sequence[str]) -> Any:
    """The JSON that `code` prints, run with `args` in a fresh interpreter on `tree`'s src."""
    env = {**os.environ, "PYTHONPATH": str(tree / "src")}
    done = subprocess.run(
        [sys.executable, "-c", code, *args], env=env, capture_output=True, text=True, check=True
    )
    return json.loads(done.stdout)


def command_cpu(tree: Path, args: list[str]) -> tuple[float, str]:
    """CPU seconds (user + system) and stdout of one ``hyperarc`` child run from `tree`."""
    env = {**os.environ, "PYTHONPATH": str(tree / "src")}
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    done = subprocess.run(
        [sys.executable, "-m", "hyperarc", *args], env=env, capture_output=True, text=True
    )
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime), done.stdout


def command_cells(reference: Path, args: list[str], repeat: int) -> tuple[str, str, str, str]:
    """The whole ``hyperarc ARGS`` command timed in both trees, `repeat` runs each (reference
    first): the best CPU seconds of each, their ratio, and whether every run printed the same."""
    ref_runs = [command_cpu(reference, args) for _ in range(repeat)]
    now_runs = [command_cpu(ROOT, args) for _ in range(repeat)]
    ref_s, now_s = min(t for t, _ in ref_runs), min(t for t, _ in now_runs)
    same = "yes" if {out for _, out in ref_runs} == {out for _, out in now_runs} else "NO"
    return f"{ref_s:.3f}", f"{now_s:.3f}", f"{ref_s / now_s:.1f}x", same


def print_table(rows: list[list[str]], started: float) -> None:
    """`rows` (the header first) in right-aligned columns, then the wall time since
    `started` (``time.monotonic``) and the load, which say how noisy the machine was."""
    widths = [max(len(r[k]) for r in rows) for k in range(len(rows[0]))]
    for r in rows:
        print("  ".join(cell.rjust(w) for cell, w in zip(r, widths, strict=True)))
    print(f"({time.monotonic() - started:.0f} s wall, load {os.getloadavg()[0]:.1f})")
