"""Hostile-input reproducers (issue 10, issue 24 H5, H6, H8): time and peak memory until
hyperarc answers (one line, exit 2, or the result).

Each case runs ``python -m hyperarc ...`` in a fresh process, which writes its own peak
resident memory (``VmHWM`` of /proc/self/status) to a file as it exits; ``wait4``'s figure
is not used where /proc exists, since on Linux a child started by vfork/exec inherits its
parent's high-water mark (this script holds the 16 MB H6 text). The table is what a user waits
and spends before the answer. With ``--reference REV`` every case also runs with the source
of git revision REV (``git archive REV src`` into a temporary folder, on PYTHONPATH) in the
same command, and the table gives the ratios reference / this tree: the machine may be
shared, so compare rows of one run, not runs.

    .venv/bin/python benchmarks/hostile_bench.py                      # 2,000-part case
    .venv/bin/python benchmarks/hostile_bench.py --parts 10000 --reference c151c3f
    .venv/bin/python benchmarks/hostile_bench.py --only H6 --reference c151c3f
"""

from __future__ import annotations

import argparse
import os
import random
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SOURCE = ROOT / "src"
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
        # H6 of ../shared/qa/hostile-round3.md: 16 MB, 800,000 floats under an unknown key.
        "big.yaml": "name: t\nparts: [A, B]\nx: ["
        + ", ".join(str(random.Random(6).random()) for _ in range(800_000))
        + "]\n",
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
            "H5: 24 parts all in contact, max 10",
            ["graph", str(folder / "all24.yaml"), "--max-nodes", "10"],
        ),
        ("H5: 24 parts all in contact", ["graph", str(folder / "all24.yaml")]),
        ("H6: 16 MB YAML, unknown key", ["graph", str(folder / "big.yaml")]),
        (
            f"H8: {parts} parts, no contacts, max 10",
            ["graph", str(folder / "many.yaml"), "--max-nodes", "10"],
        ),
        ("reference: pump graph --json", ["graph", str(PUMP), "--json"]),
    ]


# `python -c PEAK FILE ARGS...` runs `python -m hyperarc ARGS...` and writes its peak RSS in
# KiB to FILE at exit (atexit runs on SystemExit too).
PEAK = """
import atexit, runpy, sys
peak_file = sys.argv.pop(1)
def _peak():
    with open("/proc/self/status") as status:
        kb = next(line.split()[1] for line in status if line.startswith("VmHWM:"))
    with open(peak_file, "w") as out:
        out.write(kb)
atexit.register(_peak)
sys.argv[0] = "hyperarc"
runpy.run_module("hyperarc", run_name="__main__", alter_sys=True)
"""


def run(args: list[str], source: Path) -> tuple[int, float, float, str]:
    with tempfile.NamedTemporaryFile(prefix="hyperarc-peak-", delete=False) as handle:
        peak_file = Path(handle.name)
    proc_fs = Path("/proc/self/status").exists()
    command = ["-c", PEAK, str(peak_file)] if proc_fs else ["-m", "hyperarc"]
    start = time.perf_counter()
    proc = subprocess.Popen(
        [sys.executable, *command, *args],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, "PYTHONPATH": str(source)},
    )
    assert proc.stderr is not None
    err = proc.stderr.read()
    _, status, usage = os.wait4(proc.pid, 0)
    seconds = time.perf_counter() - start
    proc.returncode = os.waitstatus_to_exitcode(status)
    written = peak_file.read_text().strip() if proc_fs else ""
    peak_file.unlink()
    peak_mb = int(written) / 1024 if written else usage.ru_maxrss / 1024
    lines = err.strip().splitlines()
    first = lines[0] if lines else ""
    return proc.returncode, seconds, peak_mb, f"{len(lines)} line(s): {first[:60]}"


def reference_source(revision: str, folder: Path) -> Path:
    """The `src` folder of git revision `revision`, unpacked into `folder`."""
    archive = subprocess.run(
        ["git", "-C", str(ROOT), "archive", revision, "src"], capture_output=True, check=True
    ).stdout
    subprocess.run(["tar", "-x", "-C", str(folder)], input=archive, check=True)
    return folder / "src"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--parts", type=int, default=2000, help="parts of the H8 case")
    parser.add_argument("--reference", metavar="REV", help="git revision to compare against")
    parser.add_argument("--only", action="append", default=[], help="cases whose label has this")
    options = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="hyperarc-hostile-") as tmp:
        folder = Path(tmp)
        chosen = [
            (label, args)
            for label, args in cases(folder, options.parts)
            if not options.only or any(text in label for text in options.only)
        ]
        reference = None
        if options.reference:
            (folder / "ref").mkdir()
            reference = reference_source(options.reference, folder / "ref")
        rows = []
        for label, args in chosen:
            now = run(args, SOURCE)
            before = run(args, reference) if reference is not None else None
            rows.append((label, now, before))
    if reference is None:
        print(f"{'case':38} {'exit':>4} {'seconds':>8} {'peak MB':>8}  stderr")
        for label, (code, seconds, mb, err), _ in rows:
            print(f"{label:38} {code:>4} {seconds:8.2f} {mb:8.0f}  {err}")
        return
    print(f"reference: {options.reference}; ratio = reference / this tree (above 1: better now)")
    print(
        f"{'case':38} | {'ref s':>7} {'ref MB':>7} | {'now s':>7} {'now MB':>7} | "
        f"{'time':>6} {'memory':>6} | exit ref/now  stderr now"
    )
    for label, (code, seconds, mb, err), before in rows:
        assert before is not None
        ref_code, ref_seconds, ref_mb, _ = before
        print(
            f"{label:38} | {ref_seconds:7.2f} {ref_mb:7.0f} | {seconds:7.2f} {mb:7.0f} | "
            f"{ref_seconds / seconds:5.1f}x {ref_mb / mb:5.1f}x | {ref_code:>4}/{code:<4} {err}"
        )


if __name__ == "__main__":
    main()
