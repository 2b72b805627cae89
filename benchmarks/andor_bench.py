"""AND/OR-graph generation benchmark: real products and synthetic families.

Prints one table: parts, nodes, hyperarcs, seconds for generation plus the two counts (wall
clock and CPU time of this process), hyperarcs per second (wall), peak traced memory (numpy
and Python allocations, from a second run under tracemalloc), and side by side the previous
code's CPU seconds on the same input (a source tree given with --previous, for example a
worktree of an older commit, run in a subprocess with a time limit; '>' means it did not
finish), the ratio of the two CPU times, and the brute-force reference's seconds. Every case
runs in this one command, so the ratios compare like with like on a shared machine; CPU time
moves less than wall time when other jobs share the cores.

    git worktree add /tmp/hyperarc-before 858f5fe
    .venv/bin/python benchmarks/andor_bench.py --previous /tmp/hyperarc-before [--quick]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
import tracemalloc
from pathlib import Path
from typing import NamedTuple

from hyperarc.andor import generate
from hyperarc.plans.counting import count_sequences, count_solution_trees
from hyperarc.readwrite import read_product
from hyperarc.synthetic import chain, grid, stack, star

ROOT = Path(__file__).resolve().parents[1]
APLAN = ROOT.parent / "shared" / "data" / "aplan-benchmark"
SATELLITE = ROOT / "examples" / "satellite.yaml"


def cases(quick: bool) -> list[tuple[str, str]]:
    """(label, python expression building the assembly), so subprocesses can rebuild it."""
    real = [
        ("satellite (example)", f"read_product({str(SATELLITE)!r})"),
        ("pen (APLAN)", f"read_product({str(APLAN / '001_bourjault_pen_simple')!r})"),
        ("centrifugal pump (APLAN)", f"read_product({str(APLAN / '005_centrifugal_pump')!r})"),
        ("shear mold (APLAN)", f"read_product({str(APLAN / '004_shear_mold')!r})"),
    ]
    chains = [(f"chain {n}", f"chain({n})") for n in ((16, 64) if quick else (16, 64, 200))]
    stacks = [(f"stack {n}", f"stack({n})") for n in ((32, 64) if quick else (64, 128))]
    stars = [(f"star {n}", f"star({n})") for n in ((8, 12) if quick else (12, 16))]
    grids = [
        (f"grid {r}x{c}", f"grid({r}, {c})")
        for r, c in (((3, 3), (3, 4)) if quick else ((3, 4), (4, 4)))
    ]
    return real + chains + stacks + stars + grids


def build(expression: str):
    return eval(
        expression,
        {"read_product": read_product, "chain": chain, "stack": stack, "star": star, "grid": grid},
    )


_MEASURE = """
import json, sys, time
sys.path.insert(0, {bench!r})
from andor_bench import build
from hyperarc.andor import generate
from hyperarc.plans.counting import count_sequences, count_solution_trees
a = build({expression!r})
t, c = time.perf_counter(), time.process_time()
g = generate(a)
count_solution_trees(g)
count_sequences(g)
print(json.dumps([g.n_nodes, g.n_hyperarcs, time.perf_counter() - t, time.process_time() - c]))
"""


class Unfinished(NamedTuple):
    """A subprocess stopped at the time limit, with the CPU seconds it had used by then."""

    cpu: float


def _run_python(code: str, limit: float, env: dict[str, str] | None = None) -> str | Unfinished:
    """Standard output of `code` run by this Python from the checkout, or `Unfinished` past
    `limit` seconds of wall time."""
    child = subprocess.Popen(
        [sys.executable, "-c", code],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        cwd=ROOT,
    )
    try:
        out, err = child.communicate(timeout=limit)
    except subprocess.TimeoutExpired:
        child.kill()
        usage = os.wait4(child.pid, 0)[2]  # reaped here, so its CPU time can be read
        child.returncode = -9
        for pipe in (child.stdout, child.stderr):
            if pipe is not None:
                pipe.close()
        return Unfinished(usage.ru_utime + usage.ru_stime)
    if child.returncode:
        raise subprocess.CalledProcessError(child.returncode, code, out, err)
    return out


def previous_seconds(source: Path, expression: str, limit: float) -> tuple[float, int] | Unfinished:
    """CPU seconds and hyperarcs of the code in `source` (a source tree) on the same case."""
    code = _MEASURE.format(bench=str(ROOT / "benchmarks"), expression=expression)
    out = _run_python(code, limit, env={**os.environ, "PYTHONPATH": str(source / "src")})
    if isinstance(out, Unfinished):
        return out
    _, arcs, _, cpu = json.loads(out.splitlines()[-1])
    return cpu, arcs


def brute_force_seconds(expression: str, limit: float) -> float | None:
    code = (
        "import time, sys; sys.path.insert(0, 'benchmarks');"
        "from andor_bench import build; from hyperarc.andor.bruteforce import brute_force_graph;"
        f"a = build({expression!r}); t = time.perf_counter(); brute_force_graph(a);"
        "print(time.perf_counter() - t)"
    )
    out = _run_python(code, limit)
    if isinstance(out, Unfinished):
        return None
    return float(out.strip())


def _limited(value: float | None, limit: float) -> str:
    return f">{limit:.0f}" if value is None else f"{value:.3f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="smaller synthetic sizes")
    parser.add_argument(
        "--previous", type=Path, help="source tree of the code to compare with (its src/)"
    )
    parser.add_argument(
        "--previous-limit", type=float, default=120.0, help="seconds allowed to it per case"
    )
    parser.add_argument(
        "--brute-limit", type=float, default=10.0, help="seconds allowed to brute force"
    )
    parser.add_argument(
        "--only",
        action="append",
        metavar="TEXT",
        help="run only the cases whose label contains TEXT (repeatable)",
    )
    args = parser.parse_args()
    header = (
        f"{'case':<26}{'parts':>6}{'nodes':>8}{'hyperarcs':>11}{'seconds':>9}{'cpu s':>8}"
        f"{'arcs/s':>11}{'peak MB':>9}{'prev cpu':>9}{'prev/new':>9}{'brute s':>9}"
    )
    print(header)
    print("-" * len(header))
    for label, expression in cases(args.quick):
        if args.only and not any(text in label for text in args.only):
            continue
        assembly = build(expression)
        start, start_cpu = time.perf_counter(), time.process_time()
        graph = generate(assembly)
        count_solution_trees(graph)
        count_sequences(graph)
        seconds, cpu = time.perf_counter() - start, time.process_time() - start_cpu
        tracemalloc.start()
        graph = generate(assembly)
        count_solution_trees(graph)
        count_sequences(graph)
        peak = tracemalloc.get_traced_memory()[1] / 2**20
        tracemalloc.stop()
        prev_text, ratio = "-", "-"
        if args.previous is not None:
            previous = previous_seconds(args.previous, expression, args.previous_limit)
            if isinstance(previous, Unfinished):  # it had used this much when it was stopped
                prev_text, ratio = f">{previous.cpu:.0f}", f">{previous.cpu / cpu:.0f}x"
            else:
                prev_text = f"{previous[0]:.3f}"
                assert previous[1] == graph.n_hyperarcs, "the two codes disagree"
                ratio = f"{previous[0] / cpu:.1f}x"
        brute = brute_force_seconds(expression, args.brute_limit)
        print(
            f"{label:<26}{assembly.n_parts:>6}{graph.n_nodes:>8}{graph.n_hyperarcs:>11}"
            f"{seconds:>9.3f}{cpu:>8.3f}{graph.n_hyperarcs / seconds:>11,.0f}{peak:>9.1f}"
            f"{prev_text:>9}{ratio:>9}{_limited(brute, args.brute_limit):>9}",
            flush=True,
        )


if __name__ == "__main__":
    main()
