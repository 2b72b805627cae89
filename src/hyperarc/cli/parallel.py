"""The Dask options shared by `batch`, `simulate` and `schedule`: --scheduler and --workers.

The work itself is split by `hyperarc.parallel` (and `hyperarc.montecarlo`); these only
parse the options and open the client they ask for.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Annotated, Any

import typer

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
