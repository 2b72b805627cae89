"""The Dask options shared by `batch`, `simulate` and `schedule`: --scheduler, --workers,
--dashboard and --verbose.

The work itself is split by `hyperarc.parallel` (and `hyperarc.montecarlo`), which also checks
the options before a cluster starts; these only parse them and open the client they ask for.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Annotated, Any

import typer

SchedulerOpt = Annotated[
    str | None,
    typer.Option("--scheduler", help="Address of a running Dask scheduler (tcp://HOST:PORT)."),
]
WorkersOpt = Annotated[
    int | None,
    typer.Option(
        "--workers",
        help="Workers of the local Dask cluster (default and most: one per usable core).",
    ),
]
DashboardOpt = Annotated[
    bool,
    typer.Option("--dashboard", help="Open Dask's dashboard on 127.0.0.1:8787 (needs bokeh)."),
]
VerboseOpt = Annotated[bool, typer.Option("--verbose", help="Show Dask's own log lines on stderr.")]


def check_dask_options(scheduler: str | None, workers: int | None) -> None:
    """--workers a count of local workers bounded by the machine; --scheduler an address;
    not both (`hyperarc.parallel.check_cluster_options`)."""
    from hyperarc.parallel import check_cluster_options

    check_cluster_options(scheduler, workers)


@contextmanager
def optional_dask_client(
    scheduler: str | None, workers: int | None, *, dashboard: bool = False, verbose: bool = False
) -> Iterator[Any]:
    """A Dask client when --scheduler or --workers asks for one, else None (run here):
    `hyperarc.parallel.optional_client`."""
    from hyperarc.parallel import optional_client

    with optional_client(scheduler, workers, dashboard=dashboard, verbose=verbose) as client:
        yield client


__all__ = [
    "DashboardOpt",
    "SchedulerOpt",
    "VerboseOpt",
    "WorkersOpt",
    "check_dask_options",
    "optional_dask_client",
]
