"""Issue 10 reproducers: time and peak memory until hyperarc answers (one line, exit 2).

Each case runs ``python -m hyperarc ...`` in a fresh process and reads its peak resident
memory from ``wait4``; the table is what a user waits and spends before the one-line error
(or the result). The machine may be shared: compare rows of one run, not runs.

    .venv/bin/python benchmarks/hostile_bench.py            # 2,000-part case
    .venv/bin/python benchmarks/hostile_bench.py --parts 10000
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PUMP = ROOT.parent / "shared/data/aplan-benchmark/005_centrifugal_pump"


def alias_bomb(levels: int, width: int = 9) -> str:
    lines = [f"l0: &l0 [{', '.join(['1'] * width)}]"]
    for k in range(1, levels + 1):
        lines.append(f"l{k}: &l{k} [{', '.join([f'*l{k - 1}'] * width)}]")
    return "\n  ".join(lines)


def cases(folder: Path, parts: int) -> list[tuple[str, list[str]]]:
    big = "1" * 5000
    files = {
        "digits.yaml": f"parts: [A, B]\ndirections: {{d1: [{big}, 0, 0]}}\n",
        "bomb.yaml": "parts: [A, B]\nunstable: [&x ["
        + ", ".join(["A", "B"] * 25000)
        + "], "
        + ", ".join(["*x"] * 10000)
        + "]\n",
        "part_bomb.yaml": "vertices: [[0, 0], [2, 0], [0, 1]]\nx:\n  "
        + alias_bomb(8)
        + "\ncenter_of_mass: *l8\n",
        "many.yaml": "parts: [" + ", ".join(f"p{k}" for k in range(parts)) + "]\n",
        "all24.yaml": "parts: ["
        + ", ".join(f"p{k}" for k in range(24))
        + "]\nall_in_contact: true\n",
    }
    for name, text in files.items():
        (folder / name).write_text(text)
    return [
        ("defect 1: 5000-digit number", ["graph", str(folder / "digits.yaml")]),
        ("defect 2: 230 KB alias bomb", ["graph", str(folder / "bomb.yaml")]),
        ("defect 3: 1 KB alias bomb, part", ["orient", str(folder / "part_bomb.yaml")]),
        ("defect 4: graph /dev/zero", ["graph", "/dev/zero"]),
        ("defect 4: feeder /dev/zero", ["feeder", "/dev/zero"]),
        (
            "defect 13: 24 parts all in contact",
            ["graph", str(folder / "all24.yaml"), "--max-nodes", "10"],
        ),
        (
            f"defect 14: {parts} parts, no contacts",
            ["graph", str(folder / "many.yaml"), "--max-nodes", "10"],
        ),
        ("reference: pump graph --json", ["graph", str(PUMP), "--json"]),
    ]


def run(args: list[str]) -> tuple[int, float, float, str]:
    start = time.perf_counter()
    proc = subprocess.Popen(
        [sys.executable, "-m", "hyperarc", *args],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert proc.stderr is not None
    err = proc.stderr.read()
    _, status, usage = os.wait4(proc.pid, 0)
    seconds = time.perf_counter() - start
    proc.returncode = os.waitstatus_to_exitcode(status)
    lines = err.strip().splitlines()
    first = lines[0] if lines else ""
    return proc.returncode, seconds, usage.ru_maxrss / 1024, f"{len(lines)} line(s): {first[:70]}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--parts", type=int, default=2000, help="parts of the defect-14 case")
    options = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="hyperarc-hostile-") as tmp:
        rows = [(label, *run(args)) for label, args in cases(Path(tmp), options.parts)]
    print(f"{'case':38} {'exit':>4} {'seconds':>8} {'peak MB':>8}  stderr")
    for label, code, seconds, mb, err in rows:
        print(f"{label:38} {code:>4} {seconds:8.2f} {mb:8.0f}  {err}")


if __name__ == "__main__":
    main()
