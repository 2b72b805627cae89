"""Best plan: AO* over the implicit graph against DP over the complete graph (issues 9, 21).

Prints one table: per product and cost, the DP side (generation of the complete graph + the
dynamic programme: seconds, nodes) and the AO* side (seconds, nodes expanded, rounds), the
ratio AO*/DP, the two optimal costs and whether they agree. Every case runs in a child
process (so one past ``--timeout`` seconds is cut off, shown '>T', without losing the
others; row-on-base past 30 parts is cut at `LARGE_ROW_TIMEOUT` at most), and each time is
the least of up to ``--repeats`` runs (fewer once a case has taken a second): the machine
may be shared, and the least is the run least disturbed. With ``--reference DIR`` (a
checkout of another commit, e.g. ``git worktree add --detach /tmp/plans-ref main``) the same
AO* runs are made with that commit's code in the same command, and the table adds its
seconds and expansions and the ratio new/reference. '-' on the DP side: the complete graph
is far too big (2^(n-1) nodes for row-on-base(n)) and is not attempted. Compare within a
row, not absolute times across runs.

`by` says how AO* ended: `aostar` (best-first, the marked plan reached only tips) or `dp`
(its bounds proved loose and the complete graph, within `hyperarc.plans.aostar.DP_LIMIT`
nodes, was expanded and solved by the dynamic programme). For the `dp` rows the table also
gives the best-first search alone (`dp_limit=0`: `b-f s`, `b-f exp`), so both paths show.
Times are CPU seconds of the child process (`--clock wall` for elapsed seconds): on a shared
machine they move less than elapsed time.

    .venv/bin/python benchmarks/select_bench.py [--quick] [--only LABEL] [--reference DIR]
"""

from __future__ import annotations

import argparse
import inspect
import json
import os
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
APLAN = ROOT.parent / "shared" / "data" / "aplan-benchmark"
BUILT_IN = ["operations", "attachments", "complexity", "freedom", "entropy"]
# freedom's bound is weak on the stack (every subassembly keeps two free parts): AO* expands
# its whole graph, as DP generates it; the other costs are bounded there.
STACK_COSTS = ["operations", "attachments", "complexity", "entropy", "freedom"]
LARGE_ROWS = (60, 120, 200)
LARGE_ROW_COSTS = ["operations", "complexity", "freedom", "entropy"]
# Seconds a row-on-base case past 30 parts (or the push device) may take per side before it
# is cut (shown '>T'): the goal is 5 s, and a case six times over it says as much as one that
# runs for minutes.
LARGE_ROW_TIMEOUT = 30.0
# The push device of tests/cad/corpus (issue 21.1: a real product past DP's reach, 64 parts),
# as `hyperarc import tests/cad/corpus/push_device/push_device.step` wrote it at 3e21623: a
# fixed input, so the table does not move when the importer changes.
PUSH_DEVICE = ROOT / "benchmarks" / "data" / "push_device.yaml"


def case_timeout(label: str, timeout: float) -> float:
    """The seconds `label`'s child may run: `timeout`, capped for the large cases."""
    if label.startswith("row-on-base ") and int(label.split()[-1]) in LARGE_ROWS:
        return min(timeout, LARGE_ROW_TIMEOUT)
    if label == "push device":
        return min(timeout, LARGE_ROW_TIMEOUT)
    return timeout


def cases(quick: bool) -> list[tuple[str, Callable[[], Any], list[str], bool]]:
    """(label, builder, costs, run DP)."""
    from hyperarc.readwrite import read_product
    from hyperarc.synthetic import chain, row_on_base, stack

    out: list[tuple[str, Callable[[], Any], list[str], bool]] = [
        ("satellite", lambda: read_product(ROOT / "examples" / "satellite.yaml"), BUILT_IN, True),
        ("pen simple", lambda: read_product(APLAN / "001_bourjault_pen_simple"), BUILT_IN, True),
        ("pen complex", lambda: read_product(APLAN / "002_bourjault_pen_complex"), BUILT_IN, True),
        ("pump", lambda: read_product(APLAN / "005_centrifugal_pump"), BUILT_IN, True),
    ]
    if not quick:
        out.append(("shear mold", lambda: read_product(APLAN / "004_shear_mold"), BUILT_IN, True))
    for n in (16, 32) if quick else (16, 32, 48):
        out.append((f"chain {n}", lambda n=n: chain(n), ["operations", "complexity"], True))
    for n in (8, 12):
        out.append((f"row-on-base {n}", lambda n=n: row_on_base(n), BUILT_IN, True))
    # Past DP's reach (2^(n-1) nodes): every built-in cost has a bound exact at its product.
    out.append(("row-on-base 30", lambda: row_on_base(30), BUILT_IN, False))
    # Past DP's reach under the loose costs too (issue 21.1: under 5 s at 60-200 parts); a
    # case still slow there is cut at LARGE_ROW_TIMEOUT and shown as such, not waited for.
    for n in (60,) if quick else LARGE_ROWS:
        costs = ["operations"] if quick else LARGE_ROW_COSTS
        out.append((f"row-on-base {n}", lambda n=n: row_on_base(n), costs, False))
    for n in (100,) if quick else (100, 200):
        out.append((f"stack {n}", lambda n=n: stack(n), STACK_COSTS, n <= 100))
    if not quick:  # AO* only: DP's complete graph is out of reach (push58, session 9)
        out.append(("push device", lambda: read_product(PUSH_DEVICE), BUILT_IN, False))
    return out


CLOCKS = {"cpu": time.process_time, "wall": time.perf_counter}


def timed(
    run: Callable[[Any], Any], setup: Callable[[], Any], repeats: int = 1, clock: str = "cpu"
) -> tuple[Any, float]:
    """The result of ``run(setup())`` and the least of up to `repeats` timings of `run` (one
    more run only while the runs so far took under a second in all). Each run gets a fresh
    `setup()` (an assembly read again), so no run finds the tables an earlier one cached."""
    best, spent, result = float("inf"), 0.0, None
    now = CLOCKS[clock]
    for _ in range(max(1, repeats)):
        given = setup()
        start = now()
        result = run(given)
        took = now() - start
        best, spent = min(best, took), spent + took
        if spent >= 1.0:
            break
    return result, best


def one_case(
    label: str, cost_name: str, quick: bool, repeats: int, dp: bool, clock: str = "cpu"
) -> dict[str, Any]:
    """AO* (and DP when `dp`) on one case with the code on this process's path; when AO*
    solved the complete graph by DP, also the best-first search alone."""
    from hyperarc.andor import generate
    from hyperarc.plans.aostar import ao_star
    from hyperarc.plans.best import best_plan
    from hyperarc.plans.costs import resolve_cost

    build = next(b for name, b, _, _ in cases(quick) if name == label)
    cost = resolve_cost(cost_name)
    result, seconds = timed(lambda a: ao_star(a, cost), build, repeats, clock)
    row: dict[str, Any] = {
        "parts": build().n_parts,
        "seconds": seconds,
        "expanded": result.expanded,
        "rounds": result.rounds,
        "value": None if result.plan is None else result.plan.cost,
        "by": getattr(result, "solved_by", "aostar"),  # a reference from before the switch
    }
    if row["by"] == "dp" and "dp_limit" in inspect.signature(ao_star).parameters:
        alone, alone_seconds = timed(lambda a: ao_star(a, cost, dp_limit=0), build, repeats, clock)
        row |= {"bf_seconds": alone_seconds, "bf_expanded": alone.expanded}
    if dp:

        def dp_run(assembly: Any) -> tuple[Any, Any]:
            graph = generate(assembly)
            return graph, best_plan(graph, cost)

        (graph, plan), dp_seconds = timed(dp_run, build, repeats, clock)
        row |= {
            "dp_seconds": dp_seconds,
            "nodes": graph.n_nodes,
            "dp_value": None if plan is None else plan.cost,
        }
    return row


def run_case(
    checkout: Path, label: str, cost: str, args: argparse.Namespace, dp: bool
) -> dict[str, Any] | str | None:
    """`one_case` in a child process with the code of `checkout`; None past the timeout,
    the last line of its error output if it failed (a reference refusing a case, say)."""
    command = [sys.executable, __file__, "--emit", label, cost, "--repeats", str(args.repeats)]
    command += ["--clock", args.clock]
    command += ["--quick"] if args.quick else []
    command += ["--dp"] if dp else []
    env = {**os.environ, "PYTHONPATH": str(checkout / "src")}
    try:
        done = subprocess.run(
            command,
            env=env,
            capture_output=True,
            text=True,
            timeout=case_timeout(label, args.timeout),
            check=True,
        )
    except subprocess.TimeoutExpired:
        return None
    except subprocess.CalledProcessError as failed:
        lines = failed.stderr.strip().splitlines()
        return lines[-1] if lines else f"exit status {failed.returncode}"
    return dict(json.loads(done.stdout))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer and smaller products")
    parser.add_argument("--only", action="append", default=[], help="labels containing TEXT")
    parser.add_argument("--reference", type=Path, help="checkout of the commit to compare with")
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds per case and side")
    parser.add_argument("--repeats", type=int, default=7, help="runs per timing at most")
    parser.add_argument("--clock", choices=sorted(CLOCKS), default="cpu", help="what a time is")
    parser.add_argument("--emit", nargs=2, metavar=("LABEL", "COST"), help=argparse.SUPPRESS)
    parser.add_argument("--dp", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.emit:  # a child: one case as JSON
        print(json.dumps(one_case(*args.emit, args.quick, args.repeats, args.dp, args.clock)))
        return
    header = (
        f"{'product':<16} {'parts':>5} {'cost':<11} | {'DP s':>7} {'nodes':>7} | "
        f"{'AO* s':>7} {'expanded':>8} {'rounds':>6} {'by':>6} {'AO*/DP':>6} | "
        f"{'b-f s':>7} {'b-f exp':>7} | {'ref s':>7} "
        f"{'ref exp':>7} {'new/ref':>7} | {'DP cost':>9} {'AO* cost':>9} agree"
    )
    print(header)
    print("-" * len(header))
    for label, _, costs, with_dp in cases(args.quick):
        if args.only and not any(o in label for o in args.only):
            continue
        for name in costs:
            row = run_case(ROOT, label, name, args, with_dp)
            ref = run_case(args.reference, label, name, args, False) if args.reference else None
            limit = f">{case_timeout(label, args.timeout):g}"
            if not isinstance(row, dict):
                why = f"AO* past {limit} s" if row is None else f"AO* failed: {row}"
                print(f"{label:<16} {'':>5} {name:<11} | {why}", flush=True)
                continue
            dp_text, dp_cost, ratio = f"{'-':>7} {'-':>7}", None, "-"
            if "dp_seconds" in row:
                dp_text = f"{row['dp_seconds']:>7.3f} {row['nodes']:>7}"
                dp_cost = row["dp_value"]
                ratio = f"{row['seconds'] / row['dp_seconds']:>6.2f}"
            ref_text = f"{'-':>7} {'-':>7} {'-':>7}"
            if isinstance(ref, str):  # the reference failed: its error's first words
                ref_text = f"{'failed':>7} {'-':>7} {'-':>7}"
                print(f"  (reference on {label} {name}: {ref[:100]})", flush=True)
            elif ref is not None:
                ref_text = (
                    f"{ref['seconds']:>7.3f} {ref['expanded']:>7} "
                    f"{row['seconds'] / ref['seconds']:>7.3f}"
                )
            elif args.reference:
                ref_text = f"{limit:>7} {'-':>7} {'-':>7}"
            bf_text = f"{'-':>7} {'-':>7}"
            if "bf_seconds" in row:
                bf_text = f"{row['bf_seconds']:>7.3f} {row['bf_expanded']:>7}"
            value = row["value"]
            agree = "-" if dp_cost is None else ("yes" if abs(dp_cost - value) < 1e-9 else "NO")
            dp_cost_text = "-" if dp_cost is None else f"{dp_cost:.4g}"
            print(
                f"{label:<16} {row['parts']:>5} {name:<11} | {dp_text} | "
                f"{row['seconds']:>7.3f} {row['expanded']:>8} {row['rounds']:>6} "
                f"{row['by']:>6} {ratio:>6} | {bf_text} | "
                f"{ref_text} | {dp_cost_text:>9} {value:>9.4g} {agree}",
                flush=True,
            )


if __name__ == "__main__":
    main()
