"""The manipulation commands against a reference source tree: time and the same output.

Run: ``.venv/bin/python benchmarks/sensorless_bench.py --reference SRC [--repeat 2]`` where
SRC is the ``src`` folder of the tree to compare with (e.g. ``git archive`` of an older
main); the candidate is the ``src`` beside this script. Each row runs ``python -m hyperarc
COMMAND ...`` in a fresh process with either tree on PYTHONPATH (times include start-up),
prints the best CPU seconds (user + system, from ``os.wait4``) of `--repeat` runs, the ratio
reference / candidate, and whether the two printed the same (stdout, the search's time
masked: it differs run to run).
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
from pathlib import Path

CANDIDATE = Path(__file__).resolve().parents[1] / "src"
PARTS = Path(__file__).resolve().parents[1] / "examples" / "parts"

ROWS: list[list[str]] = [
    ["feeder", str(PARTS / "l_bracket.yaml")],
    ["feeder", str(PARTS / "irregular20.yaml"), "--json"],
    ["configmap", str(PARTS / "l_bracket.yaml"), "--push-angle", "125", "--json"],
    ["simulate", str(PARTS / "l_bracket.yaml"), "--samples", "1000", "--seed", "0"],
    ["simulate", str(PARTS / "rectangle.yaml"), "--friction-angle", "15", "--json"],
    ["orient", str(PARTS / "squeeze_house.yaml"), "--by", "push-grasp", "--json"],
    ["orient", str(PARTS / "l_bracket.yaml"), "--by", "fence"],
    ["peg", "--plan", "--json"],
]
# The feeder search's time: the only figure that differs between two runs of one tree.
_SECONDS = re.compile(r'("seconds": )[0-9.e-]+|(expanded, )[0-9.]+ s')


def _timed(src: Path, argv: list[str]) -> tuple[float, str]:
    """CPU seconds of one run (the children's resource usage) and its stdout, the search's
    time masked."""
    import resource

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    env = {**os.environ, "PYTHONPATH": str(src)}
    done = subprocess.run(
        [sys.executable, "-m", "hyperarc", *argv],
        capture_output=True,
        env=env,
        text=True,
        check=False,
    )
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, _SECONDS.sub(lambda m: (m.group(1) or m.group(2)) + "T", done.stdout)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", type=Path, required=True, help="src folder to compare with")
    parser.add_argument("--repeat", type=int, default=2, help="runs per tree (best is shown)")
    args = parser.parse_args()
    print(f"{'command':<58} {'ref CPU s':>9} {'CPU s':>7} {'ratio':>6}  same output")
    for argv in ROWS:
        ref = [_timed(args.reference, argv) for _ in range(args.repeat)]
        new = [_timed(CANDIDATE, argv) for _ in range(args.repeat)]
        ref_cpu, new_cpu = min(c for c, _ in ref), min(c for c, _ in new)
        same = "yes" if ref[0][1] == new[0][1] else "NO"
        shown = " ".join(a if not a.startswith("/") else Path(a).name for a in argv)
        print(f"{shown:<58} {ref_cpu:>9.2f} {new_cpu:>7.2f} {ref_cpu / new_cpu:>6.2f}  {same}")


if __name__ == "__main__":
    main()
