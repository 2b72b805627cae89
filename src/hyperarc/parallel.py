"""Running independent tasks on Dask: a local cluster or an existing scheduler.

Two shapes of work use it: batches of products (one task each, `hyperarc.batch`) and Monte
Carlo runs split into seeded chunks. A chunk's seed depends only on the run's seed and the
chunk's index, and the chunk size does not depend on the number of workers, so the merged
result is the same on one worker, on many, or without Dask at all.

Dask (``distributed``) is an optional dependency, the ``dask`` extra.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from hyperarc.errors import HyperarcError, InputError

MISSING_DASK = (
    "running on Dask needs the 'distributed' package; install the extra: pip install "
    "'hyperarc[dask]'"
)

# Monte Carlo runs per chunk: enough that a chunk outweighs Dask's per-task overhead
# (about a millisecond), few enough that a few thousand runs still spread over workers.
DEFAULT_CHUNK_RUNS = 250


def _distributed() -> Any:
    try:
        import distributed
    except ImportError as exc:
        raise HyperarcError(MISSING_DASK) from exc
    return distributed


def check_scheduler_address(address: str) -> str:
    """A scheduler address must be ``tcp://HOST:PORT`` (or another Dask protocol)."""
    protocol, sep, rest = address.partition("://")
    host, colon, port = rest.rpartition(":")
    if not sep or not protocol or not colon or not host or not port.isdigit():
        raise InputError(
            None,
            None,
            f"expected an address like tcp://HOST:PORT, got '{address}'",
            parameter="scheduler",
        )
    return address


@contextlib.contextmanager
def dask_client(
    *, scheduler: str | None = None, workers: int | None = None, processes: bool = True
) -> Iterator[Any]:
    """A `distributed.Client`: connected to `scheduler` if given, else to a fresh
    `distributed.LocalCluster` of `workers` single-threaded workers (processes unless
    `processes` is False), closed again on exit."""
    if workers is not None and workers < 1:
        raise InputError(
            None, None, f"expected a positive number, got {workers}", parameter="workers"
        )
    distributed = _distributed()
    if scheduler is not None:
        address = check_scheduler_address(scheduler)
        try:
            client = distributed.Client(address, timeout="10s")
        except OSError as exc:
            raise HyperarcError(f"cannot reach the Dask scheduler at {address}: {exc}") from exc
        with client:
            yield client
        return
    cluster = distributed.LocalCluster(
        n_workers=workers,
        threads_per_worker=1,
        processes=processes,
        dashboard_address=None,
        scheduler_port=0,
    )
    with cluster, distributed.Client(cluster) as client:
        yield client


def gather_in_order(
    futures: Sequence[Any], progress: Callable[[int, int], None] | None = None
) -> list[Any]:
    """The futures' results in the order of `futures`, calling `progress(done, total)` as
    each one finishes (in whatever order)."""
    distributed = _distributed()
    position = {future.key: k for k, future in enumerate(futures)}
    results: list[Any] = [None] * len(futures)
    for done, future in enumerate(distributed.as_completed(futures), 1):
        results[position[future.key]] = future.result()
        if progress is not None:
            progress(done, len(futures))
    return results


@dataclass(frozen=True)
class Chunk:
    """Runs ``start:start + runs`` of a Monte Carlo experiment, with their own seed."""

    index: int
    start: int
    runs: int
    seed: int


def seeded_chunks(runs: int, seed: int, chunk_runs: int = DEFAULT_CHUNK_RUNS) -> list[Chunk]:
    """Split `runs` into chunks of `chunk_runs` whose seeds derive from `seed` alone.

    Chunk k's seed is the k-th child of ``numpy.random.SeedSequence(seed)``, so the chunks
    and their random streams do not depend on how many workers run them.
    """
    import numpy as np

    if runs < 0:
        raise InputError(None, None, f"expected a number >= 0, got {runs}", parameter="runs")
    if chunk_runs < 1:
        raise InputError(
            None, None, f"expected a positive number, got {chunk_runs}", parameter="chunk_runs"
        )
    n = (runs + chunk_runs - 1) // chunk_runs
    children = np.random.SeedSequence(seed).spawn(n)
    return [
        Chunk(
            index=k,
            start=k * chunk_runs,
            runs=min(chunk_runs, runs - k * chunk_runs),
            seed=int(children[k].generate_state(1, dtype=np.uint64)[0]),
        )
        for k in range(n)
    ]


def map_chunks(
    function: Callable[..., Any],
    chunks: Sequence[Chunk],
    *,
    shared: Any = None,
    client: Any | None = None,
    scheduler: str | None = None,
    workers: int | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> list[Any]:
    """``[function(chunk) for chunk in chunks]`` — or ``function(shared, chunk)`` when
    `shared` is given: an object every chunk needs, sent to each worker once rather than with
    every task. Runs on `client` (a `distributed.Client`) when given, else on a cluster opened
    for this call when `scheduler` or `workers` is given, else in this process. Results keep
    the order of `chunks`."""
    if client is not None:
        if shared is None:
            futures = [client.submit(function, chunk, pure=False) for chunk in chunks]
        else:
            [sent] = client.scatter([shared], broadcast=True)
            futures = [client.submit(function, sent, chunk, pure=False) for chunk in chunks]
        return gather_in_order(futures, progress)
    if scheduler is None and workers is None:
        results = []
        for k, chunk in enumerate(chunks, 1):
            results.append(function(chunk) if shared is None else function(shared, chunk))
            if progress is not None:
                progress(k, len(chunks))
        return results
    with dask_client(scheduler=scheduler, workers=workers) as opened:
        return map_chunks(function, chunks, shared=shared, client=opened, progress=progress)


__all__ = [
    "DEFAULT_CHUNK_RUNS",
    "Chunk",
    "check_scheduler_address",
    "dask_client",
    "gather_in_order",
    "map_chunks",
    "seeded_chunks",
]
