"""CLI command `batch`: plan many products on Dask and write one table row per product."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import AccuracyOpt, terminal_progress
from hyperarc.cli.parallel import (
    DashboardOpt,
    SchedulerOpt,
    VerboseOpt,
    WorkersOpt,
    check_dask_options,
)
from hyperarc.errors import InputError


@app.command("batch")
def batch_command(
    paths: Annotated[
        list[Path],
        typer.Argument(
            help="Products: assembly files, blocking-graph folders, or folders of them."
        ),
    ],
    out: Annotated[Path, typer.Option("--out", help="Results table (.parquet).")],
    scheduler: SchedulerOpt = None,
    workers: WorkersOpt = None,
    csv: Annotated[
        bool, typer.Option("--csv", help="Also write the table as CSV beside it (same name, .csv).")
    ] = False,
    cost: Annotated[
        str, typer.Option("--cost", help="Cost of the cheapest plan (see `hyperarc best`).")
    ] = "operations",
    max_nodes: Annotated[
        int | None,
        typer.Option("--max-nodes", help="A product past this many nodes becomes an error row."),
    ] = None,
    dashboard: DashboardOpt = False,
    verbose: VerboseOpt = False,
    accuracy: AccuracyOpt = None,
) -> None:
    """Plan many products on Dask: one row per product (counts, time, peak memory, error)."""
    from hyperarc.batch import check_table_target, plan_batch, write_tables

    check_dask_options(scheduler, workers)
    if out.suffix.lower() != ".parquet":
        raise InputError(str(out), None, "expected a .parquet file name")
    written = [out, out.with_suffix(".csv")] if csv else [out]
    for target in written:  # before the work: a bad target is not found after it
        check_table_target(target)
    with terminal_progress("planning") as progress:
        result = plan_batch(
            paths,
            scheduler=scheduler,
            workers=workers,
            max_nodes=max_nodes,
            cost=cost,
            progress=progress,
            dashboard=dashboard,
            verbose=verbose,
            accuracy=accuracy,
        )
    write_tables(result, written)
    typer.echo(
        f"{len(result.rows)} products ({result.failed} failed) on {result.workers} "
        f"worker{'' if result.workers == 1 else 's'}; wrote {', '.join(map(str, written))}"
    )


__all__ = ["batch_command"]
