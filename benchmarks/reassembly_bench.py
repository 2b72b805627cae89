"""CPU time of repair's case count (`reassembly_cases`) here and in a reference tree (issue 21.5).

Run: ``PYTHONPATH=src .venv/bin/python benchmarks/reassembly_bench.py --reference DIR``, where
DIR is a checkout of another revision with its own ``src`` (e.g. ``/tmp/ref9``). Each row runs
in a fresh interpreter per tree (PYTHONPATH=TREE/src), the reference first, in the same
command, so the ratio compares two runs under the same load. Times are CPU seconds of
`reassembly_cases` alone (graph generation excluded): its kept-tip programme, then one
reassembly count per distinct kept-tip set ("cases"); "reassembly s" is the second part,
the whole less a separate `kept_tip_table` call. Each is the best of ``--repeat`` calls.
"same" compares the two trees' case lists entry by entry. The last row is the whole
``hyperarc repair ... --json`` command of the audit (AS1, rod_1), the child's CPU time.
"""

from __future__ import annotations

import time
from pathlib import Path

import reference_runs as runs
from reference_runs import APLAN, AS1, ROOT

# (label, product, part to replace)
CASES = [
    ("satellite M", ROOT / "examples" / "satellite.yaml", "M"),
    ("pen complex ink", APLAN / "002_bourjault_pen_complex", "ink_001"),
    ("AS1 rod_1", AS1, "rod_1"),
]

CHILD = """
import hashlib, json, sys, time
from hyperarc.andor import generate
from hyperarc.readwrite import read_product
from hyperarc.repair import kept_tip_table, reassembly_cases, repair_problem
path, part, repeat = sys.argv[1], sys.argv[2], int(sys.argv[3])
problem = repair_problem(generate(read_product(path)), part)
whole = kept = float("inf")
for _ in range(repeat):
    start = time.process_time()
    cases = reassembly_cases(problem)
    whole = min(whole, time.process_time() - start)
    start = time.process_time()
    kept_tip_table(problem)
    kept = min(kept, time.process_time() - start)
answer = repr([(c.kept, c.reassembly_terminals, c.disassembly_trees, c.reassembly_trees)
               for c in cases])
print(json.dumps([whole, max(whole - kept, 0.0), len(cases),
                  hashlib.sha256(answer.encode()).hexdigest()]))
"""


def call(tree: Path, path: Path, part: str, repeat: int) -> list:  # type: ignore[type-arg]
    return runs.child_json(tree, CHILD, [str(path), part, str(repeat)])


def main() -> None:
    options = runs.parse_options(__doc__, repeat=2)
    header = ["case", "cases", "ref s", "now s", "ref reassembly s", "now reassembly s"]
    header += ["ratio", "same"]
    rows = [header]
    started = time.monotonic()
    for label, path, part in CASES:
        if not runs.wanted(label, options.only):
            continue
        if not path.exists():
            rows.append([label, "missing", *["-"] * (len(header) - 2)])
            continue
        ref = call(options.reference, path, part, options.repeat)
        now = call(ROOT, path, part, options.repeat)
        same = "yes" if ref[2:] == now[2:] else "NO"
        times = [f"{ref[0]:.3f}", f"{now[0]:.3f}", f"{ref[1]:.3f}", f"{now[1]:.3f}"]
        rows.append([label, str(now[2]), *times, f"{ref[0] / now[0]:.1f}x", same])
    if not options.only or any(word in "repair AS1 command" for word in options.only):
        args = ["repair", str(AS1), "--replace", "rod_1", "--limit", "1", "--json"]
        ref_s, now_s, ratio, same = runs.command_cells(options.reference, args, options.repeat)
        rows.append(["repair AS1 rod_1 command", "-", ref_s, now_s, "-", "-", ratio, same])
    runs.print_table(rows, started)


if __name__ == "__main__":
    main()
