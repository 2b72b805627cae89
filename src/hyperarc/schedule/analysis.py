"""The analysis of seed section II: Monte Carlo over random presentations, and its report.

`run_chunk(setup, chunk)` simulates one seeded chunk of presentations, each run by every
strategy on the same order (paired runs). The chunks and their seeds are those of every
Monte Carlo in hyperarc (`hyperarc.parallel.seeded_chunks`: chunk k draws from the k-th
child of ``numpy.random.SeedSequence(seed)``), so chunks can run anywhere (Dask workers,
`hyperarc.parallel.map_chunks`) and the concatenation is identical to `monte_carlo` run
locally. The report gives each strategy's mean operations and its
improvement over the fixed sequence, with 95 % intervals (seed section II quotes 6 % for
precedence diagrams and 18 % for the AND/OR graph).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any

import numpy as np

from hyperarc.andor.graph import AndOrGraph
from hyperarc.docschema import COUNT, NUMBER, STRING, STRINGS, array, document, nullable, obj
from hyperarc.errors import ParameterTypeError, check_callable, check_integer, check_type
from hyperarc.limits import MAX_RUNS  # the most runs one call takes (docs/limits.md)
from hyperarc.parallel import Chunk, chunk_count, map_chunks, seeded_chunks
from hyperarc.schedule.batched import andor_operations, tree_operations
from hyperarc.schedule.online import STRATEGIES, ScheduleSetup
from hyperarc.schedule.optimal import (
    MAX_EXACT_PARTS,
    MAX_STATES,
    OptimalStrategies,
    StateSpaceTooLarge,
    optimal_strategies,
)

#: Presentations per chunk: the vectorised strategies (`batched`) pay per chunk, so chunks
#: are larger than the feeder simulation's.
SCHEDULE_CHUNK_RUNS = 1000

if TYPE_CHECKING:
    from hyperarc.model.assembly import Assembly


@dataclass(frozen=True)
class ChunkResult:
    """Operations per run (rows) and strategy (columns, in `STRATEGIES` order).

    Parameters
    ----------
    seed : int
        The chunk's own seed (`hyperarc.parallel.seeded_chunks`).
    chunk : int
        The chunk's index.
    operations : numpy.ndarray
        Operations per run (rows) and strategy (columns).

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> from hyperarc.schedule import ScheduleSetup
    >>> setup = ScheduleSetup.of(graph, fixture_slots=2)
    >>> from hyperarc.parallel import seeded_chunks
    >>> from hyperarc.schedule import run_chunk
    >>> run_chunk(setup, seeded_chunks(5, 0, 5)[0]).operations.shape  # 5 runs, 3 strategies
    (5, 3)
    """

    seed: int
    chunk: int
    operations: np.ndarray


def run_chunk(setup: ScheduleSetup, chunk: Chunk) -> ChunkResult:
    """The chunk's random presentations (``chunk.runs`` of them, drawn from
    ``default_rng(chunk.seed)``), each run by every strategy (paired: the same order for all
    three).

    The tree strategies run all presentations at once (`batched.tree_operations`), ``andor``
    one by one (`batched.andor_operations`); both give the counts of `online.run_once`.

    Parameters
    ----------
    setup : ScheduleSetup
        The product's plans and the workstation (`ScheduleSetup.of`).
    chunk : Chunk
        Its runs and seed (`hyperarc.parallel.seeded_chunks`).

    Returns
    -------
    ChunkResult
        Operations per run and strategy.

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> from hyperarc.schedule import ScheduleSetup
    >>> setup = ScheduleSetup.of(graph, fixture_slots=2)
    >>> from hyperarc.parallel import seeded_chunks
    >>> run_chunk(setup, seeded_chunks(5, 0, 5)[0]).operations[0].tolist()
    [8, 8, 8]
    """
    check_type(setup, ScheduleSetup, "setup")
    check_type(chunk, Chunk, "chunk")
    rng = np.random.default_rng(chunk.seed)
    runs = chunk.runs
    n = setup.graph.assembly.n_parts
    orders = np.array([rng.permutation(n) for _ in range(runs)], dtype=np.int64)
    orders = orders.reshape(runs, n)
    out = np.empty((runs, len(STRATEGIES)), dtype=np.int64)
    for k, strategy in enumerate(STRATEGIES):
        if strategy == "andor":
            out[:, k] = andor_operations(
                setup.hyperarcs,
                setup.fixture_slots,
                setup.graph.assembly.product,
                orders,
                setup.completable,
            )
        else:
            tables = setup.fixed_tables if strategy == "fixed" else setup.precedence_tables
            rows = np.zeros(runs, dtype=np.int64)
            out[:, k] = tree_operations(tables, rows, orders, strategy, setup.fixture_slots)
    return ChunkResult(chunk.seed, chunk.index, out)


@dataclass(frozen=True)
class StrategyStats:
    """One strategy's Monte Carlo statistics (operations per run).

    Parameters
    ----------
    name : str
        ``fixed``, ``precedence`` or ``andor``.
    mean_operations : float
        Mean operations per run.
    ci95 : tuple of float
        Its 95 % confidence interval.
    improvement : float
        Fewer operations than ``fixed``, as a fraction.
    improvement_ci95 : tuple of float
        Its 95 % confidence interval (paired runs).
    minimum, maximum : int
        The fewest and most operations of a run.

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> from hyperarc.schedule import ScheduleSetup
    >>> setup = ScheduleSetup.of(graph, fixture_slots=2)
    >>> from hyperarc.schedule import monte_carlo
    >>> andor = monte_carlo(setup, runs=200, seed=0).strategies[2]
    >>> andor.name, andor.mean_operations, (andor.minimum, andor.maximum)
    ('andor', 6.42, (4, 12))
    """

    name: str
    mean_operations: float
    ci95: tuple[float, float]
    improvement: float
    improvement_ci95: tuple[float, float]
    minimum: int
    maximum: int


@dataclass(frozen=True)
class ScheduleReport:
    """Monte Carlo result: per-run operations and each strategy's statistics (the greedy
    rule of `online`); with `optimal`, each strategy's best policy from the exact process
    (`optimal.optimal_strategies`), else `optimal_note` says why there is none.

    Parameters
    ----------
    setup : ScheduleSetup
        What was simulated.
    runs : int
        Monte Carlo runs.
    seed : int
        Their seed.
    operations : numpy.ndarray
        Operations per run and strategy.
    strategies : tuple of StrategyStats
        Each strategy's statistics, in `STRATEGIES` order.
    optimal : OptimalStrategies, optional
        The exact best policies.
    optimal_note : str, optional
        Why there are none.
    plot : str, optional
        The histogram written of the runs (``hyperarc.assembling.schedule_workstation``
        with ``plot=``), named by the document and the text.

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> from hyperarc.schedule.analysis import schedule_report
    >>> report = schedule_report(graph, runs=200, seed=0)
    >>> report.stats("andor").mean_operations, report.optimal is not None
    (6.42, True)
    """

    setup: ScheduleSetup
    runs: int
    seed: int
    operations: np.ndarray
    strategies: tuple[StrategyStats, ...]
    optimal: OptimalStrategies | None = None
    optimal_note: str = ""
    plot: str | None = None

    def stats(self, name: str) -> StrategyStats:
        return next(s for s in self.strategies if s.name == name)

    def as_dict(self) -> dict[str, Any]:
        """The JSON document of ``schedule --json`` (`SCHEDULE_SCHEMA`): ``strategies`` ->
        each with ``mean_operations`` and ``improvement``; ``plot``: the histogram written,
        if one was."""
        from hyperarc.schedule.online import SEED_IMPROVEMENT

        assembly = self.setup.graph.assembly
        doc: dict[str, Any] = {
            "product": assembly.name,
            "parts": assembly.n_parts,
            "runs": self.runs,
            "seed": self.seed,
            "fixture_slots": self.setup.fixture_slots,
            "policy": "greedy",
            "precedence_tree": _tree_text(self.setup, self.setup.tree),
            "fixed_sequence": _sequence_names(assembly, self.setup.fixed_tree, self.setup.sequence),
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
                for s in self.strategies
            },
            "optimal": _optimal_document(self),
            "optimal_note": self.optimal_note,
        }
        if self.plot is not None:
            doc["plot"] = self.plot
        return doc

    def text(self, *, full_names: bool = False) -> str:
        """The report as text: the greedy rule's table, then the optimal policies'; last,
        the histogram's file when one was drawn (`plot`)."""
        from hyperarc.plans.graph_reports import named_text
        from hyperarc.plans.labels import subassembly_names

        names = subassembly_names(self.setup.graph.assembly, full_names=full_names)
        text = named_text(_text_lines(self.as_dict()), names)
        return text if self.plot is None else f"{text}\nwrote {self.plot}"


def _tree_text(setup: ScheduleSetup, tree: dict[int, tuple[int, int]]) -> str:
    """A plan given as {node: (base, moving)} in the seed's list syntax."""
    from hyperarc.plans.best import PlanNode, format_plan

    def node(mask: int) -> PlanNode:
        if mask not in tree:
            return PlanNode(mask)
        base, moving = tree[mask]
        return PlanNode(mask, node(base), node(moving))

    assembly = setup.graph.assembly
    return format_plan(assembly, node(assembly.product))


def _sequence_names(assembly: Any, tree: Any, sequence: Any) -> list[str]:
    """The fixed sequence's operations, in assembly order, as ``base|moving``."""
    return ["|".join(assembly.node_name(m) for m in tree[z]) for z in sequence]


def _optimal_document(report: ScheduleReport) -> dict[str, Any] | None:
    best = report.optimal
    if best is None:
        return None
    assembly = report.setup.graph.assembly
    values = (("fixed", best.fixed), ("precedence", best.precedence), ("andor", best.andor))
    return {
        "presentation": best.arrivals.label,
        "strategies": {
            name: {"expected_operations": value, "improvement": best.improvement(name)}
            for name, value in values
        },
        "precedence_tree": _tree_text(report.setup, best.best_tree),
        "fixed_sequence": _sequence_names(assembly, best.sequence_tree, best.best_sequence),
        "plans_searched": best.trees,
        "plan_shapes": best.tree_shapes,
        "sequences_valued": best.sequences,
        "states": best.states,
    }


def _counted(count: int, noun: str) -> str:
    """``1 shape``, ``2 shapes``: the satellite's one shape read "1 shapes"."""
    return f"{count} {noun}" + ("" if count == 1 else "s")


def _text_lines(doc: dict[str, Any]) -> list[str]:
    """The schedule document as text lines (full names)."""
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
        return [*lines, f"optimal policies: {doc['optimal_note']}"]
    lines += [
        f"optimal policies (exact Markov decision process, {best['presentation']}; "
        f"{_counted(best['plans_searched'], 'plan')} searched as "
        f"{_counted(best['plan_shapes'], 'shape')}, "
        f"{_counted(best['sequences_valued'], 'sequence')} valued):",
        f"{'strategy':<11} {'expected ops':>12} {'improvement':>11} {'seed':>5}",
    ]
    for name in STRATEGIES:
        s = best["strategies"][name]
        lines.append(
            f"{name:<11} {s['expected_operations']:>12.3f} {s['improvement']:>10.1%} "
            f"{doc['strategies'][name]['seed_paper_improvement']:>5.0%}"
        )
    # Named apart from the pilot's diagram at the top, which may be another tree.
    return [*lines, f"best precedence diagram (optimal policies): {best['precedence_tree']}"]


def _stats(operations: np.ndarray) -> tuple[StrategyStats, ...]:
    """Means with normal 95 % intervals; improvement = 1 - mean / mean(fixed), its interval
    by the delta method on the paired runs."""
    n = len(operations)
    fixed = operations[:, 0].astype(np.float64)
    out = []
    for k, name in enumerate(STRATEGIES):
        ops = operations[:, k].astype(np.float64)
        mean = float(ops.mean())
        half = 1.96 * float(ops.std(ddof=1)) / math.sqrt(n) if n > 1 else math.nan
        saved = fixed - ops
        ratio = float(saved.mean() / fixed.mean())
        if n > 1:
            cov = np.cov(saved, fixed, ddof=1)
            var = (cov[0, 0] - 2 * ratio * cov[0, 1] + ratio**2 * cov[1, 1]) / (
                n * fixed.mean() ** 2
            )
            rhalf = 1.96 * math.sqrt(max(float(var), 0.0))
        else:
            rhalf = math.nan
        out.append(
            StrategyStats(
                name,
                mean,
                (mean - half, mean + half),
                ratio,
                (ratio - rhalf, ratio + rhalf),
                int(ops.min()),
                int(ops.max()),
            )
        )
    return tuple(out)


def monte_carlo(
    setup: ScheduleSetup,
    runs: int = 10_000,
    seed: int = 0,
    chunk_runs: int = SCHEDULE_CHUNK_RUNS,
    *,
    client: Any | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> ScheduleReport:
    """Seeded Monte Carlo over random presentations in the chunks of
    `hyperarc.parallel.seeded_chunks` (`chunk_runs` runs each, chunk k is
    ``run_chunk(setup, chunks[k])``), so a distributed run gives the same numbers.

    With `client` (a `distributed.Client`, see `hyperarc.parallel.dask_client`) the chunks
    run on its workers, the set-up sent to each worker once (`hyperarc.parallel.map_chunks`);
    the chunk seeds and sizes do not depend on the workers, so the report is the same as in
    this process. `progress` hears ``(chunks done, chunks)``.

    Parameters
    ----------
    setup : ScheduleSetup
        The product's plans and the workstation (`ScheduleSetup.of`).
    runs : int, optional
        Random presentations.
    seed : int, optional
        Their seed.
    chunk_runs : int, optional
        Runs per chunk.
    client : dask.distributed.Client, optional
        Run the chunks on this cluster.
    progress : callable, optional
        ``progress(done, total)`` over the chunks.

    Returns
    -------
    ScheduleReport
        Operations per run and each strategy's statistics.

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> from hyperarc.schedule import ScheduleSetup
    >>> setup = ScheduleSetup.of(graph, fixture_slots=2)
    >>> [s.mean_operations for s in monte_carlo(setup, runs=200, seed=0).strategies]
    [8.09, 8.09, 6.42]
    """
    check_type(setup, ScheduleSetup, "setup")
    check_callable(progress, "progress")
    check_integer(seed, "seed")
    check_integer(runs, "runs", low=2, high=MAX_RUNS)
    check_integer(chunk_runs, "chunk_runs", low=1, high=MAX_RUNS)
    chunks = seeded_chunks(runs, seed, chunk_runs)
    results = map_chunks(run_chunk, chunks, shared=setup, client=client, progress=progress)
    return report_from_chunks(setup, seed, results)


def report_from_chunks(
    setup: ScheduleSetup, seed: int, chunks: list[ChunkResult]
) -> ScheduleReport:
    """The report of chunks computed elsewhere (ordered by chunk index).

    Parameters
    ----------
    setup : ScheduleSetup
        The product's plans and the workstation (`ScheduleSetup.of`).
    seed : int
        The Monte Carlo's seed.
    chunks : list of ChunkResult
        The chunks, in any order.

    Returns
    -------
    ScheduleReport
        As `monte_carlo` would return it.

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> from hyperarc.schedule import ScheduleSetup
    >>> setup = ScheduleSetup.of(graph, fixture_slots=2)
    >>> from hyperarc.parallel import seeded_chunks
    >>> chunks = [run_chunk(setup, c) for c in reversed(seeded_chunks(200, 0, 100))]
    >>> report_from_chunks(setup, 0, chunks).runs
    200
    """
    check_type(setup, ScheduleSetup, "setup")
    check_integer(seed, "seed")
    if isinstance(chunks, str) or not isinstance(chunks, Iterable):
        raise ParameterTypeError(
            "chunks", f"expected a list of ChunkResult, got {type(chunks).__name__}"
        )
    chunks = list(chunks)
    for k, result in enumerate(chunks):
        check_type(result, ChunkResult, f"chunks[{k}]")
    ordered = sorted(chunks, key=lambda c: c.chunk)
    operations = np.concatenate([c.operations for c in ordered])
    return ScheduleReport(setup, len(operations), seed, operations, _stats(operations))


def schedule_report(
    graph: Any,
    fixture_slots: int = 2,
    runs: int = 10_000,
    seed: int = 0,
    *,
    max_states: int = MAX_STATES,
    client: Any | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> ScheduleReport:
    """`hyperarc schedule` as one call: the plans (`ScheduleSetup.of`), the greedy Monte
    Carlo (`monte_carlo`) and, for a product of at most `MAX_EXACT_PARTS` parts whose process
    has at most `max_states` states (0: none), each strategy's optimal policy under random
    order (`optimal_strategies`).

    Parameters
    ----------
    graph : AndOrGraph
        The product's graph of assembly plans.
    fixture_slots : int, optional
        Places at the workstation for subassemblies waiting for a partner.
    runs : int, optional
        Monte Carlo runs (random orders in which the parts arrive).
    seed : int, optional
        Seed of the random presentations (same seed, same figures).
    max_states : int, optional
        Bound of the exact optimal-policy computation (0: skip it).
    client : dask.distributed.Client, optional
        Run the Monte Carlo chunks on this cluster.
    progress : callable, optional
        ``progress(done, total)`` over the chunks.

    Returns
    -------
    ScheduleReport
        Per-run operation counts and each strategy's statistics (and the optimal policies).

    Raises
    ------
    TypeError
        `graph` is not an `AndOrGraph`.
    ParameterError
        A count out of its range (`hyperarc.limits`).

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> report = schedule_report(graph, runs=200, seed=0)
    >>> [(s.name, round(s.mean_operations, 2)) for s in report.strategies][:3]
    [('fixed', 8.09), ('precedence', 8.09), ('andor', 6.42)]
    """
    check_type(graph, AndOrGraph, "graph")
    check_integer(fixture_slots, "fixture_slots")
    check_callable(progress, "progress")
    _check_counts(runs, seed, max_states)
    setup = ScheduleSetup.of(graph, fixture_slots)
    n = graph.assembly.n_parts
    exact = max_states > 0 and n <= MAX_EXACT_PARTS
    chunks = chunk_count(runs, SCHEDULE_CHUNK_RUNS)
    # one progress bar for the whole call: the Monte Carlo's chunks, then the exact process
    steps = chunks + (1 if exact else 0)

    def chunk_done(done: int, total: int) -> None:
        if progress is not None:
            progress(done, steps)

    report = monte_carlo(setup, runs, seed, client=client, progress=chunk_done)
    if max_states == 0:
        note = "not computed (max_states 0): greedy rule only"
        return replace(report, optimal_note=note)
    if n > MAX_EXACT_PARTS:
        note = (
            f"not computed: {n} parts (the exact process is solved up to {MAX_EXACT_PARTS}); "
            "the figures are the greedy rule's"
        )
        return replace(report, optimal_note=note)
    try:
        best = optimal_strategies(graph, fixture_slots, max_states=max_states)
    except StateSpaceTooLarge:
        note = f"not computed: more than {max_states:,} states; the figures are the greedy rule's"
        best = None
    if progress is not None:
        progress(steps, steps)
    if best is None:
        return replace(report, optimal_note=note)
    return replace(report, optimal=best)


def _check_counts(runs: int, seed: int, max_states: int) -> None:
    """The ranges of a schedule request's counts (`hyperarc.limits`), checked once."""
    check_integer(runs, "runs", low=2, high=MAX_RUNS)
    check_integer(seed, "seed", low=0)
    check_integer(max_states, "max_states", low=0, high=MAX_RUNS)


def check_product_options(
    runs: int,
    seed: int,
    max_states: int,
    *,
    scheduler: str | None = None,
    workers: int | None = None,
    dashboard: bool = False,
    verbose: bool = False,
    progress: Callable[[int, int], None] | None = None,
    generation_progress: Callable[[int, int, int], None] | None = None,
) -> None:
    """The options of `schedule_product` that need no graph, checked: a caller that reads
    the product first (``hyperarc schedule`` on a CAD model) refuses a wrong one before it.

    Parameters
    ----------
    runs, seed, max_states : int
        As `schedule_product` takes them (ranges from `hyperarc.limits`).
    scheduler, workers, dashboard, verbose : optional
        The cluster options (`hyperarc.parallel.check_cluster_options`).
    progress, generation_progress : callable, optional
        The callbacks (functions or None).

    Raises
    ------
    ParameterTypeError
        A value of the wrong type (a `TypeError` naming the parameter).
    ParameterError
        A count out of its range.
    HyperarcError
        Cluster options that do not go together.

    Examples
    --------
    >>> check_product_options(200, 0, 0)
    >>> check_product_options(200, 0, 0, verbose="no")
    Traceback (most recent call last):
    ...
    hyperarc.errors.ParameterTypeError: verbose: expected bool, got str
    """
    from hyperarc.parallel import check_cluster_options

    _check_counts(runs, seed, max_states)
    check_cluster_options(scheduler, workers, dashboard=dashboard, verbose=verbose)
    check_callable(progress, "progress")
    check_callable(generation_progress, "generation_progress")


def schedule_product(
    assembly: Assembly,
    fixture_slots: int = 2,
    runs: int = 10_000,
    seed: int = 0,
    *,
    max_states: int = MAX_STATES,
    max_nodes: int | None = None,
    scheduler: str | None = None,
    workers: int | None = None,
    dashboard: bool = False,
    verbose: bool = False,
    progress: Callable[[int, int], None] | None = None,
    generation_progress: Callable[[int, int, int], None] | None = None,
) -> ScheduleReport:
    """`schedule_report` on the AND/OR graph of `assembly` (generated within `max_nodes`,
    reported to `generation_progress`): ``hyperarc schedule`` as one call. The Monte Carlo
    runs on a Dask cluster when `scheduler` (an address) or `workers` (a local cluster)
    asks for one (`hyperarc.parallel.optional_client`). Every value is checked before the
    graph is generated and before a cluster starts.

    Parameters
    ----------
    assembly : Assembly
        The product.
    fixture_slots : int, optional
        Places at the workstation for subassemblies waiting for a partner.
    runs : int, optional
        Monte Carlo runs (random orders in which the parts arrive).
    seed : int, optional
        Seed of the random presentations (same seed, same figures).
    max_states : int, optional
        Bound of the exact optimal-policy computation (0: skip it).
    max_nodes : int, optional
        Stop with `LimitExceeded` past this many graph nodes.
    scheduler : str, optional
        A Dask scheduler's address to run on.
    workers : int, optional
        Local Dask workers (0 or None: this process).
    dashboard : bool, optional
        Open Dask's dashboard on a local cluster.
    verbose : bool, optional
        Keep Dask's log lines.
    progress : callable, optional
        ``progress(done, total)`` over the call (as `schedule_report` reports it).
    generation_progress : callable, optional
        The graph generation's progress callback (`hyperarc.generate`).

    Returns
    -------
    ScheduleReport
        The strategies compared (`as_dict` is the command's JSON document).

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> document = schedule_product(satellite, runs=200).as_dict()
    >>> document["runs"], list(document["strategies"])
    (200, ['fixed', 'precedence', 'andor'])
    """
    from hyperarc.parallel import optional_client
    from hyperarc.plans.graphs import plan_graph

    check_product_options(
        runs,
        seed,
        max_states,
        scheduler=scheduler,
        workers=workers,
        dashboard=dashboard,
        verbose=verbose,
        progress=progress,
        generation_progress=generation_progress,
    )
    graph = plan_graph(assembly, max_nodes=max_nodes, progress=generation_progress)
    with optional_client(scheduler, workers, dashboard=dashboard, verbose=verbose) as client:
        return schedule_report(
            graph,
            fixture_slots,
            runs,
            seed,
            max_states=max_states,
            client=client,
            progress=progress,
        )


#: The JSON Schema of one strategy's greedy statistics.
_GREEDY = obj(
    {
        "mean_operations": NUMBER,
        "ci95": array(NUMBER),
        "improvement": NUMBER,
        "improvement_ci95": array(NUMBER),
        "min": COUNT,
        "max": COUNT,
        "seed_paper_improvement": NUMBER,
    }
)
_OPTIMAL = obj(
    {
        "presentation": STRING,
        "strategies": {
            "type": "object",
            "additionalProperties": obj({"expected_operations": NUMBER, "improvement": NUMBER}),
        },
        "precedence_tree": STRING,
        "fixed_sequence": STRINGS,
        "plans_searched": COUNT,
        "plan_shapes": COUNT,
        "sequences_valued": COUNT,
        "states": COUNT,
    }
)

#: The JSON Schema of `ScheduleReport.as_dict` (``hyperarc schedule --json``).
SCHEDULE_SCHEMA = document(
    "hyperarc schedule",
    obj(
        {
            "product": STRING,
            "parts": COUNT,
            "runs": COUNT,
            "seed": COUNT,
            "fixture_slots": COUNT,
            "policy": {"enum": ["greedy"]},
            "precedence_tree": STRING,
            "fixed_sequence": STRINGS,
            "strategies": {"type": "object", "additionalProperties": _GREEDY},
            "optimal": nullable(_OPTIMAL),
            "optimal_note": STRING,
        },
        {"plot": STRING},
    ),
)


__all__ = [
    "SCHEDULE_CHUNK_RUNS",
    "SCHEDULE_SCHEMA",
    "ChunkResult",
    "ScheduleReport",
    "StrategyStats",
    "monte_carlo",
    "report_from_chunks",
    "run_chunk",
    "schedule_product",
    "schedule_report",
]
