"""Unscrewing: how a threaded attachment is released (issue 19; seed precondition 1).

Seed section II releases attachments before parts separate. A threaded one (a nut on its
bolt, a bolt in a tapped hole) is released by turning one of its two parts about the thread
axis, which carries that part along the axis off the other: the release *is* the separating
motion. So a split that releases a threaded attachment is feasible only when

* it releases no other threaded attachment (one turns one thread at a time),
* one of its two sides is the turning part alone (a nut on a washer is unscrewed, then the
  washer taken off), and
* it moves along the thread axis, in the sense that takes the turning part off its partner,
  when the attachment names its axis.

Everything else about the split (blocking, stability) is decided by the other checkers; this
one only narrows, as every checker does.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hyperarc.feasibility.checkers import SplitBatch
from hyperarc.model.assembly import Assembly, Attachment
from hyperarc.model.masks import mask_constant, same_masks
from hyperarc.model.threads import Unscrew, unscrew_of

__all__ = ["ThreadCheck", "Unscrew", "unscrew_of"]


def _allowed(
    assembly: Assembly, attachment: Attachment, base: np.ndarray, moving: np.ndarray
) -> list[tuple[np.ndarray, int]]:
    """For each way the split can turn the thread, the rows where it applies and the
    direction bits (moving leaves base) it allows."""
    nut, bolt = attachment.parts
    everything = (1 << len(assembly.directions)) - 1
    opposite = assembly.directions.opposite

    def along(turning_leaves_partner: bool) -> int:
        # Bits of "moving leaves base" for the turning part leaving its partner along the axis
        # (True) or the reverse.
        if attachment.axis is None:
            return everything
        axis = attachment.axis if turning_leaves_partner else opposite[attachment.axis]
        return 1 << axis

    ways = []
    for part, leaves_along_axis in ((nut, True), (bolt, False)):
        alone = mask_constant(1 << part, moving)
        # The turning part moves alone: it leaves the rest along its own unscrew direction.
        ways.append((same_masks(moving, alone), along(leaves_along_axis)))
        # The turning part is the base alone: the rest leaves it the opposite way.
        ways.append((same_masks(base, alone), along(not leaves_along_axis)))
    return ways


@dataclass(frozen=True)
class ThreadCheck:
    """Splits releasing a threaded attachment are unscrews (module docstring).

    Parameters
    ----------
    name : str, optional
        The checker's name.

    Examples
    --------
    >>> from hyperarc.readwrite import assembly_from_document
    >>> bolted = assembly_from_document({"parts": ["bolt", "nut"], "contacts": [["nut", "bolt"]],
    ...     "attachments": [{"parts": ["nut", "bolt"], "kind": "thread", "axis": "-z"}]})
    >>> import hyperarc
    >>> [c.name for c in hyperarc.default_checkers(bolted)]
    ['attachments', 'stability', 'threads']
    """

    name: str = "threads"

    def admit(self, assembly: Assembly, batch: SplitBatch) -> np.ndarray:
        threaded = [k for k, a in enumerate(assembly.attachments) if a.threaded]
        if not threaded:
            return batch.directions
        released = assembly.release_matrix(batch.base, batch.moving)[:, threaded]
        out = np.where(released.sum(axis=1) > 1, np.uint64(0), batch.directions)
        for column, k in enumerate(threaded):
            rows = released[:, column]
            if not rows.any():
                continue
            allowed = np.zeros(len(batch), dtype=np.uint64)
            for where, bits_ in _allowed(
                assembly, assembly.attachments[k], batch.base, batch.moving
            ):
                allowed |= np.where(where, np.uint64(bits_), np.uint64(0))
            out = np.where(rows, out & allowed, out)
        return out

    def why_rejected(self, assembly: Assembly, base: int, moving: int) -> str:
        """In words, why the split ``base | moving`` is no unscrew ("" when it may be)."""
        threaded = [a for a in assembly.releases(base, moving) if a.threaded]
        if not threaded:
            return ""
        labels = "; ".join(assembly.attachment_label(a) for a in threaded)
        if len(threaded) > 1:
            return f"releases {len(threaded)} threads at once ({labels}); unscrew one at a time"
        attachment = threaded[0]
        single = {base, moving} & {1 << p for p in attachment.parts}
        if not single:
            return f"releases the thread {labels}, but neither side is the part that turns alone"
        axis = attachment.axis
        name = "its axis" if axis is None else assembly.directions.names[axis]
        return f"releases the thread {labels} only by unscrewing along {name}"
