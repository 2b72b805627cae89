"""Generation time where frontier states dominate (issue 24 H8), against a reference tree.

The connectivity states of `hyperarc.andor.frontier` are built per part and swept per part
in the reverse order; on 10,000 loose parts (``graph --max-nodes 10``, the H8 reproducer of
``../shared/qa/hostile-round3.md``) that was seconds of Python per part. Each case runs
``generate`` in a fresh child process, on this tree and on ``--reference DIR`` (a worktree or
source tree of another revision, e.g. ``git worktree add --detach /tmp/ref ab60a7f``) in the
same command; a time is the least of ``--repeats`` runs (the product is read before the clock
starts). ``same`` compares a digest of the graphs' arrays (nodes, hyperarcs, directions; or
the error line) between the two trees.

    .venv/bin/python benchmarks/frontier_bench.py --reference /tmp/ref
    .venv/bin/python benchmarks/frontier_bench.py --reference /tmp/ref --only loose --repeats 3
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHARED = next((p / "shared" for p in ROOT.parents if (p / "shared").is_dir()), ROOT / "shared")
DATA = SHARED / "data" / "aplan-benchmark"

# Run in the child: read the product, time generate, print seconds and a digest.
CHILD = r"""
import hashlib, json, sys, time
import numpy as np
from hyperarc.andor import generate
from hyperarc.errors import HyperarcError
from hyperarc.inputs import load_assembly
path, max_nodes = sys.argv[1], (int(sys.argv[2]) if sys.argv[2] != "-" else None)
assembly = load_assembly(path)
start = time.perf_counter()
try:
    graph = generate(assembly, max_nodes=max_nodes)
    h = hashlib.sha256()
    for a in (graph.node_masks, graph.arc_parent, graph.arc_base, graph.arc_moving,
              graph.arc_directions, graph.arc_offsets):
        h.update(np.ascontiguousarray(a).tobytes())
    digest = f"{graph.n_nodes}/{graph.n_hyperarcs} {h.hexdigest()[:12]}"
except HyperarcError as error:
    digest = "error " + hashlib.sha256(str(error).encode()).hexdigest()[:12]
print(json.dumps({"seconds": time.perf_counter() - start, "digest": digest}))
"""


def write_cases(folder: Path) -> list[tuple[str, Path, int | None]]:
    """(label, product file, max_nodes) of every case; the synthetic files go in `folder`."""

    def parts(n: int, prefix: str = "p") -> list[str]:
        return [f"{prefix}{k}" for k in range(n)]

    def write(name: str, document: dict) -> Path:
        path = folder / f"{name}.json"
        path.write_text(json.dumps(document))
        return path

    rows: list[tuple[str, Path, int | None]] = []
    for n in (2000, 10000, 20000):
        rows.append((f"loose {n}, max 10", write(f"loose{n}", {"parts": parts(n)}), 10))
    # A hub touching 12 parts, 8 parts loose beside them: the hubless sweep, and rows that
    # are decided early next to rows that are not.
    star = parts(12, "s")
    rows.append(
        (
            "star 12 + 8 loose",
            write(
                "star",
                {
                    "parts": ["hub", *star, *parts(8)],
                    "contacts": [{"parts": ["hub", s]} for s in star],
                },
            ),
            None,
        )
    )
    chain = parts(300, "c")
    rows.append(
        (
            "chain 300 + 300 loose, max 10",
            write(
                "chain",
                {
                    "parts": [*chain, *parts(300)],
                    "contacts": [{"parts": [a, b]} for a, b in itertools.pairwise(chain)],
                },
            ),
            10,
        )
    )
    rows.append(("pump", DATA / "005_centrifugal_pump", None))
    rows.append(("AS1", ROOT / "examples" / "as1_bolted" / "as1.yaml", None))
    rows.append(("shear mold", DATA / "004_shear_mold", None))
    return rows


def timed(source: Path, path: Path, max_nodes: int | None, repeats: int) -> tuple[float, str]:
    env = {**os.environ, "PYTHONPATH": str(source)}
    best, digest = float("inf"), ""
    for _ in range(repeats):
        out = subprocess.run(
            [sys.executable, "-c", CHILD, str(path), "-" if max_nodes is None else str(max_nodes)],
            capture_output=True,
            text=True,
            env=env,
            check=True,
        )
        result = json.loads(out.stdout.strip().splitlines()[-1])
        best, digest = min(best, result["seconds"]), result["digest"]
    return best, digest


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", type=Path, required=True, help="tree of another revision")
    parser.add_argument("--only", action="append", default=[], help="label substring")
    parser.add_argument("--repeats", type=int, default=1)
    args = parser.parse_args()
    reference = args.reference.resolve() / "src"
    print(f"generate, seconds (least of {args.repeats}); ratio = reference / this tree")
    print(f"{'case':32} | {'ref s':>7} | {'now s':>7} | {'ratio':>6} | same | graph")
    with tempfile.TemporaryDirectory(prefix="frontier-bench-") as scratch:
        for label, path, max_nodes in write_cases(Path(scratch)):
            if args.only and not any(o in label for o in args.only):
                continue
            before, old = timed(reference, path, max_nodes, args.repeats)
            after, new = timed(ROOT / "src", path, max_nodes, args.repeats)
            same = "yes" if old == new else "NO"
            print(
                f"{label:32} | {before:7.2f} | {after:7.2f} | {before / after:5.1f}x | {same:>4} "
                f"| {new}",
                flush=True,
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
