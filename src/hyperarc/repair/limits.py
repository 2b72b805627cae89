"""Limits of repair planning that the command line shows as defaults, in a module that loads
nothing else (so `hyperarc --help` does not load the planner)."""

DEFAULT_MAX_STATES = 200_000
"""Guard on the dynamic programmes: partial states (node, kept-tip set) kept in memory at
once; past it they raise `LimitExceeded`."""


DEFAULT_LIMIT = 10
"""Repair sequences a report lists when not told (``hyperarc repair --limit``)."""


__all__ = ["DEFAULT_LIMIT", "DEFAULT_MAX_STATES"]
