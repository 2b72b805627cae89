"""CPU time of repair's counting programme (`kept_tip_table`) here and in a reference tree.

Run: ``PYTHONPATH=src .venv/bin/python benchmarks/kept_tip_bench.py --reference DIR``, where
DIR is a worktree of another revision (``git worktree add --detach /tmp/ref 1dd8841``). Each
row runs in a fresh interpreter per tree (PYTHONPATH=TREE/src), one after the other in the
same command, so the ratio compares two runs under the same load. Times are CPU seconds of
the call alone (graph generation excluded), the best of ``--repeat`` calls. "same" compares
the two tables entry by entry in order (or the two limit messages). The last row is the whole
``hyperarc repair`` command, the CPU time of the child process.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import reference_runs as runs
from reference_runs import APLAN, AS1, ROOT

# (label, product, part to replace, max_states)
CASES = [
    ("satellite M", ROOT / "examples" / "satellite.yaml", "M", 200_000),
    ("pen complex ink", APLAN / "002_bourjault_pen_complex", "ink_001", 200_000),
    ("AS1 nut_3#1", AS1, "nut_3#1", 200_000),
    ("AS1 nut_3#1 no guard", AS1, "nut_3#1", None),
    ("pump 12_001", APLAN / "005_centrifugal_pump", "12_001", 200_000),
    ("pump 12_001 2M guard", APLAN / "005_centrifugal_pump", "12_001", 2_000_000),
    ("mold 14_001", APLAN / "004_shear_mold", "14_001", 200_000),
]

CHILD = """
import hashlib, json, sys, time
from hyperarc.andor import generate
from hyperarc.errors import LimitExceeded
from hyperarc.readwrite import read_product
from hyperarc.repair import kept_tip_table, repair_problem
path, part, limit, repeat = sys.argv[1], sys.argv[2], json.loads(sys.argv[3]), int(sys.argv[4])
problem = repair_problem(generate(read_product(path)), part)
best = float("inf")
for _ in range(repeat):
    start = time.process_time()
    try:
        table = kept_tip_table(problem, limit)
        answer = repr([(sorted(k), v) for k, v in table.items()])
        size = str(len(table))
    except LimitExceeded as stopped:
        answer, size = str(stopped), "guard"
    best = min(best, time.process_time() - start)
print(json.dumps([best, size, hashlib.sha256(answer.encode()).hexdigest()]))
"""


def call(tree: Path, path: Path, part: str, limit: int | None, repeat: int) -> list:  # type: ignore[type-arg]
    args = [str(path), part, json.dumps(limit), str(repeat)]
    return runs.child_json(tree, CHILD, args)


def main() -> None:
    options = runs.parse_options(__doc__, repeat=3)
    header = ["case", "kept sets", "ref CPU s", "now CPU s", "ratio", "same"]
    rows = [header]
    started = time.monotonic()
    for label, path, part, limit in CASES:
        if not runs.wanted(label, options.only):
            continue
        if not path.exists():
            rows.append([label, "missing", "-", "-", "-", "-"])
            continue
        ref = call(options.reference, path, part, limit, options.repeat)
        now = call(ROOT, path, part, limit, options.repeat)
        same = "yes" if ref[1:] == now[1:] else "NO"
        rows.append(
            [label, now[1], f"{ref[0]:.3f}", f"{now[0]:.3f}", f"{ref[0] / now[0]:.1f}x", same]
        )
    if not options.only or any(word in "repair AS1" for word in options.only):
        args = ["repair", str(AS1), "--replace", "nut_3#1", "--limit", "1", "--json"]
        ref_s, now_s, ratio, same = runs.command_cells(options.reference, args, options.repeat)
        rows.append(["repair AS1 command", "-", ref_s, now_s, ratio, same])
    runs.print_table(rows, started)


if __name__ == "__main__":
    main()
