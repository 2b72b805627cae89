"""Feasibility of disassembly operations: pluggable checkers (seed section II)."""

from hyperarc.feasibility.checkers import (
    AttachmentCheck,
    CheckerChain,
    PredicateChecker,
    Pruning,
    PruningChecker,
    RelationalSeparability,
    SplitBatch,
    SplitChecker,
    StabilityCheck,
    combined_pruning,
    default_checkers,
    resolve_checkers,
)

__all__ = [
    "AttachmentCheck",
    "CheckerChain",
    "PredicateChecker",
    "Pruning",
    "PruningChecker",
    "RelationalSeparability",
    "SplitBatch",
    "SplitChecker",
    "StabilityCheck",
    "combined_pruning",
    "default_checkers",
    "resolve_checkers",
]
