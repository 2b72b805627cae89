"""Best plan: AO* over the implicit graph against DP over the complete graph (issue 9).

Prints one table: per product and cost, the DP side (generation of the complete graph + the
dynamic programme: seconds, nodes, peak traced memory) and the AO* side (seconds, nodes
expanded, nodes generated, peak traced memory), the two optimal costs and whether they
agree. Times come from one run, peak memory (numpy and Python allocations) from a second run
under tracemalloc. '-' on the DP side: the complete graph is far too big (2^(n-1) nodes for
row-on-base(n)) and is not attempted. The machine may be shared: compare the two sides of a
row, not absolute times across runs.

    .venv/bin/python benchmarks/select_bench.py [--quick]
"""

from __future__ import annotations

import argparse
import time
import tracemalloc
from collections.abc import Callable
from pathlib import Path
from typing import Any

from hyperarc.andor import generate
from hyperarc.plans.aostar import ao_star
from hyperarc.plans.best import best_plan
from hyperarc.plans.costs import resolve_cost
from hyperarc.readwrite import read_product
from hyperarc.synthetic import chain, row_on_base, stack

ROOT = Path(__file__).resolve().parents[1]
APLAN = ROOT.parent / "shared" / "data" / "aplan-benchmark"


def cases(quick: bool) -> list[tuple[str, Callable[[], Any], list[str], bool]]:
    """(label, builder, costs, run DP)."""
    small = ["operations", "complexity", "entropy"]
    out: list[tuple[str, Callable[[], Any], list[str], bool]] = [
        ("satellite", lambda: read_product(ROOT / "examples" / "satellite.yaml"), small, True),
        ("pen simple", lambda: read_product(APLAN / "001_bourjault_pen_simple"), small, True),
        ("pen complex", lambda: read_product(APLAN / "002_bourjault_pen_complex"), small, True),
        ("pump", lambda: read_product(APLAN / "005_centrifugal_pump"), small, True),
    ]
    if not quick:
        out.append(
            ("shear mold", lambda: read_product(APLAN / "004_shear_mold"), ["operations"], True)
        )
    for n in (16, 32, 48) if quick else (16, 32, 48, 64):
        out.append((f"chain {n}", lambda n=n: chain(n), ["operations"], True))
    for n in (8, 12, 16):
        out.append((f"row-on-base {n}", lambda n=n: row_on_base(n), ["operations"], True))
    big = (30, 60) if quick else (30, 60, 90, 120)
    for n in big:
        out.append((f"row-on-base {n}", lambda n=n: row_on_base(n), ["operations"], False))
    for n in () if quick else (100, 200):
        out.append((f"stack {n}", lambda n=n: stack(n), ["operations"], False))
    return out


def measured(run: Callable[[], Any]) -> tuple[Any, float, float]:
    """Result, seconds (plain run) and peak MB (second run under tracemalloc)."""
    start = time.perf_counter()
    result = run()
    seconds = time.perf_counter() - start
    tracemalloc.start()
    run()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return result, seconds, peak / 2**20


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="skip the shear mold and n > 60")
    args = parser.parse_args()
    header = (
        f"{'product':<16} {'parts':>5} {'cost':<11} | {'DP s':>7} {'nodes':>7} {'MB':>7} | "
        f"{'AO* s':>7} {'expanded':>8} {'generated':>9} {'MB':>7} | {'DP cost':>9} "
        f"{'AO* cost':>9} agree"
    )
    print(header)
    print("-" * len(header))
    for label, build, costs, with_dp in cases(args.quick):
        assembly = build()
        for name in costs:
            cost = resolve_cost(name)
            dp_text, dp_cost = f"{'-':>7} {'-':>7} {'-':>7}", None
            if with_dp:

                def dp(assembly: Any = assembly, cost: Any = cost) -> tuple[Any, int]:
                    graph = generate(assembly)
                    return best_plan(graph, cost), graph.n_nodes

                (plan, nodes), seconds, mb = measured(dp)
                dp_cost = plan.cost if plan is not None else None
                dp_text = f"{seconds:>7.2f} {nodes:>7} {mb:>7.1f}"
            result, seconds, mb = measured(
                lambda assembly=assembly, cost=cost: ao_star(assembly, cost)
            )
            ao_cost = result.plan.cost if result.plan is not None else None
            agree = "-" if dp_cost is None else ("yes" if abs(dp_cost - ao_cost) < 1e-9 else "NO")
            dp_cost_text = "-" if dp_cost is None else f"{dp_cost:.4g}"
            print(
                f"{label:<16} {assembly.n_parts:>5} {name:<11} | {dp_text} | {seconds:>7.2f} "
                f"{result.expanded:>8} {result.generated:>9} {mb:>7.1f} | {dp_cost_text:>9} "
                f"{ao_cost:>9.4g} {agree}",
                flush=True,
            )


if __name__ == "__main__":
    main()
