"""Generation time against hyperarcs for the synthetic families, on log-log axes.

For each family (chain, stack, grid, star) the sizes grow until a run takes a minute (or the
next one is expected to, from the growth of the last two, or the memory budget refuses it);
prints one row per run (wall and CPU seconds) and draws CPU seconds against hyperarcs as one
line per family: on a machine shared with other jobs CPU time moves much less than wall time,
and on a quiet one they agree.

    .venv/bin/python benchmarks/andor_scaling.py --out out/andor_scaling.png
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from hyperarc.andor import generate
from hyperarc.errors import LimitExceeded
from hyperarc.synthetic import chain, grid, stack, star

FAMILIES = {
    "chain(n)": [
        (f"chain({n})", lambda n=n: chain(n)) for n in (8, 16, 32, 64, 100, 140, 200, 280, 400)
    ],
    "stack(n)": [
        (f"stack({n})", lambda n=n: stack(n)) for n in (8, 16, 32, 64, 128, 200, 256, 360)
    ],
    "grid(r, c)": [
        (f"grid({r}, {c})", lambda r=r, c=c: grid(r, c))
        for r, c in ((2, 2), (2, 3), (3, 3), (3, 4), (4, 4), (4, 5), (5, 5))
    ],
    "star(n)": [(f"star({n})", lambda n=n: star(n)) for n in (4, 6, 8, 10, 12, 14, 16, 18)],
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("out/andor_scaling.png"))
    parser.add_argument("--limit", type=float, default=60.0, help="seconds per run at most")
    args = parser.parse_args()
    print(
        f"{'family':<12}{'case':<14}{'nodes':>9}{'hyperarcs':>12}{'seconds':>9}{'cpu s':>8}"
        f"{'arcs/s':>12}"
    )
    series: dict[str, list[tuple[int, float]]] = {}
    for family, sizes in FAMILIES.items():
        points: list[tuple[int, float]] = []
        for label, make in sizes:
            if len(points) >= 2 and points[-2][1] > 0.05:
                expected = points[-1][1] * points[-1][1] / points[-2][1]
                if expected > args.limit:
                    print(f"{family:<12}{label:<14} skipped: about {expected:.0f} s expected")
                    break
            assembly = make()
            start, start_cpu = time.perf_counter(), time.process_time()
            try:
                graph = generate(assembly)
            except LimitExceeded as error:
                print(f"{family:<12}{label:<14} refused: {error}")
                break
            seconds, cpu = time.perf_counter() - start, time.process_time() - start_cpu
            points.append((graph.n_hyperarcs, cpu))
            print(
                f"{family:<12}{label:<14}{graph.n_nodes:>9}{graph.n_hyperarcs:>12}"
                f"{seconds:>9.3f}{cpu:>8.3f}{graph.n_hyperarcs / max(seconds, 1e-9):>12,.0f}",
                flush=True,
            )
            if seconds > args.limit:
                break
        series[family] = points
    draw(series, args.out)
    print(f"plot: {args.out}")


def draw(series: dict[str, list[tuple[int, float]]], out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
    for (family, points), marker in zip(series.items(), "osD^", strict=False):
        arcs = [max(a, 1) for a, _ in points]
        ax.loglog(arcs, [s for _, s in points], marker=marker, label=family)
    ax.set_xlabel("hyperarcs")
    ax.set_ylabel("generation time, CPU (s)")
    ax.set_title("AND/OR graph generation: time against hyperarcs")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


if __name__ == "__main__":
    main()
