"""CLI command `batch`: plan many products on Dask and write one table row per product."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Annotated, Any

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import terminal_progress
from hyperarc.errors import InputError

SchedulerOpt = Annotated[
    str | None,
    typer.Option("--scheduler", help="Address of a running Dask scheduler (tcp://HOST:PORT)."),
]
WorkersOpt = Annotated[
    int | None,
    typer.Option("--workers", help="Workers of the local Dask cluster (default: one per core)."),
]


def check_dask_options(scheduler: str | None, workers: int | None) -> None:
    """--workers is a positive count of local workers; --scheduler an address; not both."""
    from hyperarc.parallel import check_scheduler_address

    if workers is not None and workers < 1:
        raise InputError("--workers", None, f"expected a positive number, got {workers}")
    if scheduler is not None:
        check_scheduler_address(scheduler)
        if workers is not None:
            raise InputError("--workers", None, "only applies without --scheduler")


@contextmanager
def optional_dask_client(scheduler: str | None, workers: int | None) -> Iterator[Any]:
    """A Dask client when --scheduler or --workers asks for one, else None (run here)."""
    if scheduler is None and workers is None:
        yield None
        return
    from hyperarc.parallel import dask_client

    with dask_client(scheduler=scheduler, workers=workers) as client:
        yield client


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
) -> None:
    """Plan many products on Dask: one row per product (counts, time, peak memory, error)."""
    from hyperarc.batch import plan_batch, write_results

    check_dask_options(scheduler, workers)
    from hyperarc.plans.costs import COSTS

    if cost.partition(":")[0] not in COSTS and not Path(cost).is_file():
        raise InputError(
            "--cost", None, f"unknown cost '{cost}' (expected one of {', '.join(COSTS)} or a file)"
        )
    if max_nodes is not None and max_nodes < 1:
        raise InputError("--max-nodes", None, f"expected a positive number, got {max_nodes}")
    if out.suffix.lower() != ".parquet":
        raise InputError(str(out), None, "expected a .parquet file name")
    if not out.parent.is_dir():
        raise InputError(str(out), None, f"output folder '{out.parent}' does not exist")
    with terminal_progress("planning") as progress:
        result = plan_batch(
            paths,
            scheduler=scheduler,
            workers=workers,
            max_nodes=max_nodes,
            cost=cost,
            progress=progress,
        )
    written = [out, out.with_suffix(".csv")] if csv else [out]
    for target in written:
        write_results(result, target)
    typer.echo(
        f"{len(result.rows)} products ({result.failed} failed) on {result.workers} "
        f"worker{'' if result.workers == 1 else 's'}; wrote {', '.join(map(str, written))}"
    )
