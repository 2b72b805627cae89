"""The progress callback that long library calls accept (the CLI draws it as a bar).

``progress(done, total)`` is called after each step: `done` steps of `total` (None while the
total is unknown). Library code calls it and never prints; `hyperarc.cli.common` turns it
into a rich progress bar on an interactive terminal.
"""

from __future__ import annotations

from collections.abc import Callable

StepProgress = Callable[[int, int | None], None]


def report(progress: StepProgress | None, done: int, total: int | None) -> None:
    """Call `progress` if there is one."""
    if progress is not None:
        progress(done, total)


__all__ = ["StepProgress", "report"]
