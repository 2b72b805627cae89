"""`hyperarc schedule`: on-line scheduling of a workstation, Monte Carlo over presentations.

The model and the strategies are described in `hyperarc.schedule.online`, the Monte Carlo in
`hyperarc.schedule.analysis`; this module parses,
prints and draws.
"""

from __future__ import annotations

import sys
from contextlib import nullcontext
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from hyperarc.cli.app import app
from hyperarc.cli.assembly import ContactsOpt, FileArg, MaxNodesOpt, echo_named
from hyperarc.cli.common import (
    FullNamesOpt,
    JsonOpt,
    build_graph,
    open_product,
    print_json,
    terminal_progress,
)
from hyperarc.cli.parallel import (
    DashboardOpt,
    SchedulerOpt,
    VerboseOpt,
    WorkersOpt,
    check_dask_options,
    optional_dask_client,
)
from hyperarc.errors import InputError, check_integer

if TYPE_CHECKING:  # the library loads when a command runs, not for --help
    from hyperarc.schedule import ScheduleReport


def _tree_text(report: ScheduleReport, tree: dict[int, tuple[int, int]] | None = None) -> str:
    from hyperarc.plans.best import PlanNode, format_plan

    setup = report.setup
    tree = setup.tree if tree is None else tree

    def node(mask: int) -> PlanNode:
        if mask not in tree:
            return PlanNode(mask)
        base, moving = tree[mask]
        return PlanNode(mask, node(base), node(moving))

    return format_plan(setup.graph.assembly, node(setup.graph.assembly.product))


def _optimal_document(report: ScheduleReport) -> dict[str, Any] | None:
    best = report.optimal
    if best is None:
        return None
    assembly = report.setup.graph.assembly
    return {
        "presentation": best.arrivals.label,
        "strategies": {
            name: {
                "expected_operations": value,
                "improvement": best.improvement(name),
            }
            for name, value in (
                ("fixed", best.fixed),
                ("precedence", best.precedence),
                ("andor", best.andor),
            )
        },
        "precedence_tree": _tree_text(report, best.best_tree),
        "fixed_sequence": [
            "|".join(assembly.node_name(m) for m in best.sequence_tree[z])
            for z in best.best_sequence
        ],
        "plans_searched": best.trees,
        "plan_shapes": best.tree_shapes,
        "sequences_valued": best.sequences,
        "states": best.states,
    }


def schedule_document(report: ScheduleReport) -> dict[str, Any]:
    """The JSON object: `strategies` -> each with `mean_operations` and `improvement`."""
    from hyperarc.schedule import SEED_IMPROVEMENT

    assembly = report.setup.graph.assembly
    return {
        "product": assembly.name,
        "parts": assembly.n_parts,
        "runs": report.runs,
        "seed": report.seed,
        "fixture_slots": report.setup.fixture_slots,
        "policy": "greedy",
        "precedence_tree": _tree_text(report),
        "fixed_sequence": [
            "|".join(assembly.node_name(m) for m in report.setup.fixed_tree[z])
            for z in report.setup.sequence
        ],
        "strategies": {
            s.name: {
                "mean_operations": s.mean_operations,
                "ci95": list(s.ci95),
                "improvement": s.improvement,
                "improvement_ci95": list(s.improvement_ci95),
                "min": s.minimum,
                "max": s.maximum,
                "seed_paper_improvement": SEED_IMPROVEMENT[s.name],
            }
            for s in report.strategies
        },
        "optimal": _optimal_document(report),
        "optimal_note": report.optimal_note,
    }


def _human(doc: dict[str, Any]) -> str:
    from hyperarc.schedule import STRATEGIES

    lines = [
        f"{doc['product'] or 'product'}: {doc['parts']} parts, {doc['runs']} random "
        f"presentations (seed {doc['seed']}), {doc['fixture_slots']} fixture slot(s)",
        f"precedence diagram (best of the pilot): {doc['precedence_tree']}",
        f"fixed sequence (assembly order): {' ; '.join(doc['fixed_sequence'])}",
        "",
        "greedy rule (one rule for all strategies; Monte Carlo):",
        f"{'strategy':<11} {'mean ops':>9} {'95% CI':>17} {'improvement':>11} "
        f"{'95% CI':>17} {'seed':>5}",
    ]
    for name in STRATEGIES:
        s = doc["strategies"][name]
        lo, hi = s["ci95"]
        ilo, ihi = s["improvement_ci95"]
        lines.append(
            f"{name:<11} {s['mean_operations']:>9.3f} {f'[{lo:.3f}, {hi:.3f}]':>17} "
            f"{s['improvement']:>10.1%} {f'[{ilo:.1%}, {ihi:.1%}]':>17} "
            f"{s['seed_paper_improvement']:>5.0%}"
        )
    best = doc["optimal"]
    lines.append("")
    if best is None:
        lines.append(f"optimal policies: {doc['optimal_note']}")
        return "\n".join(lines)
    lines += [
        f"optimal policies (exact Markov decision process, {best['presentation']}; "
        f"{best['plans_searched']} plans searched as {best['plan_shapes']} shapes, "
        f"{best['sequences_valued']} sequences valued):",
        f"{'strategy':<11} {'expected ops':>12} {'improvement':>11} {'seed':>5}",
    ]
    for name in STRATEGIES:
        s = best["strategies"][name]
        lines.append(
            f"{name:<11} {s['expected_operations']:>12.3f} {s['improvement']:>10.1%} "
            f"{doc['strategies'][name]['seed_paper_improvement']:>5.0%}"
        )
    lines.append(f"best precedence diagram: {best['precedence_tree']}")
    return "\n".join(lines)


@app.command("schedule")
def schedule_command(
    file: FileArg,
    runs: Annotated[int, typer.Option("--runs", help="Random presentations (Monte Carlo).")] = (
        10_000
    ),
    seed: Annotated[int, typer.Option("--seed", help="Seed of the presentations.")] = 0,
    fixture_slots: Annotated[
        int, typer.Option("--fixture-slots", help="Subassemblies the fixture holds at once.")
    ] = 2,
    as_json: JsonOpt = False,
    plot: Annotated[
        Path | None,
        typer.Option("--plot", help="Histogram of operations per strategy (.png/.svg)."),
    ] = None,
    contacts: ContactsOpt = None,
    max_nodes: MaxNodesOpt = None,
    scheduler: SchedulerOpt = None,
    workers: WorkersOpt = None,
    dashboard: DashboardOpt = False,
    verbose: VerboseOpt = False,
    max_states: Annotated[
        int,
        typer.Option(
            "--max-states",
            help="Bound on the states of the exact process (optimal policies, products up "
            "to 8 parts); 0: greedy rule only.",
        ),
    ] = 1_000_000,
    full_names: FullNamesOpt = False,
) -> None:
    """Fixed sequence vs precedence diagram vs AND/OR graph with random part presentation."""
    from hyperarc.schedule.analysis import MAX_RUNS, schedule_report

    check_integer(runs, "runs", low=2, high=MAX_RUNS)  # the library's range, before any work
    check_integer(max_states, "max_states", low=0, high=MAX_RUNS)
    if seed < 0:
        raise InputError("--seed", None, f"expected a seed >= 0, got {seed}")
    if plot is not None and plot.suffix.lower() not in {".png", ".svg", ".pdf"}:
        raise InputError(str(plot), None, "expected a .png, .svg or .pdf file name")
    check_dask_options(scheduler, workers)
    assembly = open_product(file, contacts)
    graph = build_graph(assembly, max_nodes)
    # Seeded chunks: the same report here, on one Dask worker or on many. A progress bar
    # only for a person watching: not under --json, not when the output goes to a pipe.
    watched = not as_json and sys.stdout.isatty()
    with (
        optional_dask_client(scheduler, workers, dashboard=dashboard, verbose=verbose) as client,
        terminal_progress(f"scheduling {runs} presentations")
        if watched
        else nullcontext(None) as progress,
    ):
        report = schedule_report(
            graph,
            fixture_slots,
            runs,
            seed,
            max_states=max_states,
            client=client,
            progress=progress,
        )
    doc = schedule_document(report)
    if plot is not None:
        from hyperarc.drawing.schedule import draw_schedule

        draw_schedule(report, plot)
        doc["plot"] = str(plot)
    if as_json:
        print_json(doc)
        return
    from hyperarc.plans.labels import subassembly_names

    echo_named(_human(doc).splitlines(), subassembly_names(assembly, full_names=full_names))
    if plot is not None:
        typer.echo(f"wrote {plot}")


__all__ = ["schedule_command", "schedule_document"]
