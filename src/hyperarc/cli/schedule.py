"""`hyperarc schedule`: on-line scheduling of a workstation, Monte Carlo over presentations.

The model and the strategies are described in `hyperarc.schedule.online`, the Monte Carlo in
`hyperarc.schedule.analysis` (`schedule_product`, the command's one call); this module
parses, prints and draws.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import (
    ContactsOpt,
    FileArg,
    FullNamesOpt,
    JsonOpt,
    MaxNodesOpt,
    generation_progress,
    open_product,
    print_report,
    terminal_progress,
)
from hyperarc.cli.parallel import DashboardOpt, SchedulerOpt, VerboseOpt, WorkersOpt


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
    from hyperarc.schedule.analysis import schedule_product

    if plot is not None:  # the picture's format, before the work
        from hyperarc.drawing.schedule import check_plot_path

        check_plot_path(plot)
    assembly = open_product(file, contacts, as_json=as_json)
    # Seeded chunks: the same report here, on one Dask worker or on many.
    watched = not as_json
    with (
        generation_progress(enabled=watched) as generating,
        terminal_progress(f"scheduling {runs} presentations", enabled=watched) as progress,
    ):
        report = schedule_product(
            assembly,
            fixture_slots,
            runs,
            seed,
            max_states=max_states,
            max_nodes=max_nodes,
            scheduler=scheduler,
            workers=workers,
            dashboard=dashboard,
            verbose=verbose,
            progress=progress,
            generation_progress=generating,
        )
    if plot is not None:  # matplotlib's start and the render take seconds: a line meanwhile
        with terminal_progress(f"drawing {plot.name}", enabled=watched) as drawn:
            from hyperarc.drawing.schedule import draw_schedule

            draw_schedule(report, plot)
            drawn(1, 1)
    plotted = None if plot is None else str(plot)
    document = report.as_dict(plotted) if as_json else None
    print_report(report, as_json, document, full_names=full_names, plot=plotted)


__all__ = ["schedule_command"]
