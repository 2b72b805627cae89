"""The progress callback that long library calls accept (the CLI draws it as a bar).

``progress(done, total)`` is called after each step: `done` steps of `total` (None while the
total is unknown). Library code calls it and never prints; `hyperarc.cli.common` turns it
into a rich progress bar on an interactive terminal.
"""

from __future__ import annotations

from collections.abc import Callable

from hyperarc.errors import stop_if_signalled

StepProgress = Callable[[int, int | None], None]

#: ``stages(name)`` starts the named stage of a call made of several (CAD import: read,
#: tessellate, contacts, local freedom, blocking) and returns the `StepProgress` that counts
#: that stage's steps; the CLI draws one line per stage.
StageProgress = Callable[[str], StepProgress]


def report(progress: StepProgress | None, done: int, total: int | None) -> None:
    """Call `progress` if there is one. A signal the CLI received whose exception was
    swallowed stops the call here (`hyperarc.errors.stop_if_signalled`)."""
    stop_if_signalled()
    if progress is not None:
        progress(done, total)


def stage(stages: StageProgress | None, name: str) -> StepProgress | None:
    """The progress callback of stage `name` (None when nobody listens). A stage boundary:
    a signal the CLI received stops the call here, even if its exception was swallowed."""
    stop_if_signalled()
    return None if stages is None else stages(name)


__all__ = ["StageProgress", "StepProgress", "report", "stage"]
