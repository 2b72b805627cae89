"""`plans --limit N`: when the first plan appears, the peak memory, and whether the output is
the same as the reference's (session 6: the listing is written as it is made).

Each case runs ``python -m hyperarc plans ...`` with stdout on a pipe this script reads. A
finished case gives its wall time, its peak resident memory (``VmHWM``, read from
/proc/PID/status while the process lives, just before it exits: wait4's figure inherits
this script's high-water mark) and a digest of its output; a case still running after
``--seconds`` (``--limit 1000000000`` on the shear mold: billions of lines) is stopped there,
its memory read before the kill. With ``--reference REV`` every case also runs with the
source of git revision REV (``git archive REV src`` into a temporary folder) in the same
command: ratios are reference / this tree (above 1: better now); the machine may be shared,
so compare rows of one run.

    .venv/bin/python benchmarks/listing_bench.py --reference c89f117
    .venv/bin/python benchmarks/listing_bench.py --reference c89f117 --seconds 30
"""

from __future__ import annotations

import argparse
import hashlib
import os
import selectors
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SOURCE = ROOT / "src"
MOLD = ROOT.parent / "shared/data/aplan-benchmark/004_shear_mold"
PUMP = ROOT.parent / "shared/data/aplan-benchmark/005_centrifugal_pump"


def cases() -> list[tuple[str, list[str]]]:
    mold, pump = str(MOLD), str(PUMP)
    return [
        ("pump --limit 10", ["plans", pump]),
        ("pump --limit 2000 --json", ["plans", pump, "--limit", "2000", "--json"]),
        ("mold --limit 20000", ["plans", mold, "--limit", "20000"]),
        ("mold --limit 20000 --json", ["plans", mold, "--limit", "20000", "--json"]),
        ("mold --limit 1000000000", ["plans", mold, "--limit", "1000000000"]),
    ]


@dataclass(frozen=True)
class Run:
    code: int | None  # None: stopped at the time limit
    first: float | None  # seconds to the first plan line (None: none came)
    seconds: float
    peak_mb: float
    digest: str  # of the whole output (finished runs)


def _peak_mb(pid: int) -> float:
    try:
        with open(f"/proc/{pid}/status") as status:
            kb = next(line.split()[1] for line in status if line.startswith("VmHWM:"))
        return int(kb) / 1024
    except (OSError, StopIteration):
        return float("nan")


def run(args: list[str], source: Path, limit: float) -> Run:
    start = time.perf_counter()
    proc = subprocess.Popen(
        [sys.executable, "-m", "hyperarc", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        env={**os.environ, "PYTHONPATH": str(source)},
    )
    assert proc.stdout is not None
    os.set_blocking(proc.stdout.fileno(), False)
    chooser = selectors.DefaultSelector()
    chooser.register(proc.stdout, selectors.EVENT_READ)
    digest, first, peak, tail = hashlib.sha256(), None, 0.0, b""
    while True:
        elapsed = time.perf_counter() - start
        peak = max(peak, _peak_mb(proc.pid))
        if elapsed > limit:
            proc.kill()
            proc.wait()
            return Run(None, first, elapsed, peak, "")
        if not chooser.select(timeout=0.2):
            continue
        chunk = proc.stdout.read()
        if not chunk:  # end of output: the process is exiting
            break
        digest.update(chunk)
        if first is None:
            tail += chunk
            # the header is line 1; the first plan is line 2 (or the JSON's first tree)
            if tail.count(b"\n") >= 2 and (b"\n1. " in tail or b'"tree"' in tail):
                first = time.perf_counter() - start
    code = proc.wait()
    return Run(code, first, time.perf_counter() - start, peak, digest.hexdigest()[:12])


def reference_source(revision: str, folder: Path) -> Path:
    archive = subprocess.run(
        ["git", "-C", str(ROOT), "archive", revision, "src"], capture_output=True, check=True
    ).stdout
    subprocess.run(["tar", "-x", "-C", str(folder)], input=archive, check=True)
    return folder / "src"


def _seconds(value: float | None) -> str:
    return "   none" if value is None else f"{value:7.2f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", metavar="REV", help="git revision to compare against")
    parser.add_argument("--seconds", type=float, default=20.0, help="stop a case after this")
    parser.add_argument("--only", action="append", default=[], help="cases whose label has this")
    options = parser.parse_args()
    chosen = [
        (label, args)
        for label, args in cases()
        if not options.only or any(text in label for text in options.only)
    ]
    with tempfile.TemporaryDirectory(prefix="hyperarc-listing-") as tmp:
        reference = reference_source(options.reference, Path(tmp)) if options.reference else None
        rows = []
        for label, args in chosen:
            now = run(args, SOURCE, options.seconds)
            before = run(args, reference, options.seconds) if reference else None
            rows.append((label, now, before))
    stop = f"stopped at {options.seconds:g} s"
    if reference is None:
        print(f"{'case':28} {'first plan s':>12} {'seconds':>8} {'peak MB':>8}  exit")
        for label, now, _ in rows:
            code = stop if now.code is None else now.code
            first = _seconds(now.first)
            print(f"{label:28} {first:>12} {now.seconds:8.2f} {now.peak_mb:8.0f}  {code}")
        return
    print(f"reference: {options.reference}; ratio = reference / this tree (above 1: better now)")
    print(
        f"{'case':28} | {'first plan s':>12} {'ref':>7} | {'peak MB':>7} {'ref':>7} {'ratio':>6} "
        f"| {'seconds':>7} {'ref':>7} | same output"
    )
    for label, now, before in rows:
        assert before is not None
        same = (
            ("yes" if now.digest == before.digest else "NO")
            if now.code is not None and before.code is not None
            else stop
        )
        print(
            f"{label:28} | {_seconds(now.first):>12} {_seconds(before.first)} | "
            f"{now.peak_mb:7.0f} {before.peak_mb:7.0f} {before.peak_mb / now.peak_mb:5.1f}x | "
            f"{now.seconds:7.2f} {before.seconds:7.2f} | {same}"
        )


if __name__ == "__main__":
    main()
