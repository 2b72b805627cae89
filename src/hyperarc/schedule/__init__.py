"""On-line scheduling of a workstation with random presentation of parts (seed section II)."""

from hyperarc.schedule.analysis import (
    ChunkResult,
    ScheduleReport,
    StrategyStats,
    chunk_sizes,
    monte_carlo,
    report_from_chunks,
    run_chunk,
)
from hyperarc.schedule.online import SEED_IMPROVEMENT, STRATEGIES, ScheduleSetup, run_once

__all__ = [
    "SEED_IMPROVEMENT",
    "STRATEGIES",
    "ChunkResult",
    "ScheduleReport",
    "ScheduleSetup",
    "StrategyStats",
    "chunk_sizes",
    "monte_carlo",
    "report_from_chunks",
    "run_chunk",
    "run_once",
]
