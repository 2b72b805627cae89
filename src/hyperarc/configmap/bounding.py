"""Bounding sets: the sets of possible values of bounded variables (seed, section V).

The seed defines a bounding set ``B(v)`` as the set of possible outcomes of a bounded variable
``v``, with joint sets ``B(v1, ..., vn)``, conditional sets
``B(v1 | v2 = eta) = {v1 | (v1, eta) in B(v1, v2)}``, the (Minkowski) sum
``A + B = {a + b}`` and scalar multiplication ``cA = {c a}``. Three concrete kinds live here:

``IntervalSet``
    A finite union of closed intervals on the real line, kept sorted, disjoint and merged
    (touching intervals merge because they are closed).
``CircleSet``
    A finite union of closed arcs on a circle of circumference ``period`` (orientations:
    ``2*pi``, or ``2*pi/k`` for a part with k-fold symmetry). Stored as an `IntervalSet`
    inside ``[0, period]``; an arc through 0 is two pieces there, and `arcs` joins them back.
``BoxSet``
    A finite union of axis-aligned boxes over named variables: a joint bounding set. It has
    `conditional` (the seed's conditional bounding set, a slice) and `marginal` (projection).

All are immutable, hashable and comparable. Every kind offers ``is_empty``, ``contains``,
``union`` (``|``), ``intersection`` (``&``), ``intersects``, ``minkowski_sum`` (``+``) and
``scaled`` (``c * A``). Floating point ends are compared exactly; callers that need slack use
``widened(eps)``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

TWO_PI = 2.0 * math.pi


@runtime_checkable
class BoundingSet(Protocol):
    """What the configuration-map code needs of a set of configurations.

    Methods
    -------
    is_empty(), contains(point)
        Emptiness and membership.
    union(other), intersection(other), intersects(other)
        Set algebra with a set of the same kind.

    Examples
    --------
    >>> from hyperarc.configmap import CircleSet, IntervalSet
    >>> isinstance(IntervalSet.of((0, 1)), BoundingSet), isinstance(CircleSet.full(), BoundingSet)
    (True, True)
    """

    def is_empty(self) -> bool: ...

    # `other` is a set of the same kind (intervals with intervals, arcs with arcs); each
    # class states that with its own argument type.
    def intersects(self, other: Any) -> bool: ...

    def union(self, other: Any) -> BoundingSet: ...

    def intersection(self, other: Any) -> BoundingSet: ...

    def contains(self, point: Any) -> bool: ...


def _merge(pairs: Iterable[tuple[float, float]]) -> tuple[tuple[float, float], ...]:
    """Sort closed intervals and merge those that overlap or touch."""
    cleaned = sorted((float(lo), float(hi)) for lo, hi in pairs if hi >= lo)
    merged: list[list[float]] = []
    for lo, hi in cleaned:
        if merged and lo <= merged[-1][1]:
            merged[-1][1] = max(merged[-1][1], hi)
        else:
            merged.append([lo, hi])
    return tuple((lo, hi) for lo, hi in merged)


@dataclass(frozen=True)
class IntervalSet:
    """A finite union of closed intervals ``[lo, hi]`` on the real line.

    Parameters
    ----------
    intervals : tuple of (float, float), optional
        Sorted, disjoint closed intervals (`of` builds them from any pairs).

    Examples
    --------
    >>> IntervalSet.of((0, 1), (2, 3)).union(IntervalSet.of((1, 2)))
    IntervalSet(intervals=((0.0, 3.0),))
    >>> IntervalSet.of((0, 1), (2, 3)).measure()
    2.0
    """

    intervals: tuple[tuple[float, float], ...] = ()

    def __post_init__(self) -> None:
        for lo, hi in self.intervals:
            if math.isnan(lo) or math.isnan(hi):
                raise ValueError("interval ends must be numbers")
        object.__setattr__(self, "intervals", _merge(self.intervals))

    @classmethod
    def of(cls, *pairs: tuple[float, float]) -> IntervalSet:
        """The union of the given ``(lo, hi)`` pairs (pairs with ``hi < lo`` are empty)."""
        return cls(tuple(pairs))

    @classmethod
    def empty(cls) -> IntervalSet:
        return cls(())

    @classmethod
    def point(cls, x: float) -> IntervalSet:
        return cls(((x, x),))

    def is_empty(self) -> bool:
        return not self.intervals

    def contains(self, x: float) -> bool:
        return any(lo <= x <= hi for lo, hi in self.intervals)

    def union(self, other: IntervalSet) -> IntervalSet:
        return IntervalSet(self.intervals + other.intervals)

    def intersection(self, other: IntervalSet) -> IntervalSet:
        out: list[tuple[float, float]] = []
        i = j = 0
        a, b = self.intervals, other.intervals
        while i < len(a) and j < len(b):
            lo = max(a[i][0], b[j][0])
            hi = min(a[i][1], b[j][1])
            if lo <= hi:
                out.append((lo, hi))
            if a[i][1] < b[j][1]:
                i += 1
            else:
                j += 1
        return IntervalSet(tuple(out))

    def intersects(self, other: IntervalSet) -> bool:
        return not self.intersection(other).is_empty()

    def difference(self, other: IntervalSet) -> IntervalSet:
        """The closure of ``self - other`` (closed sets: cut points stay in)."""
        out: list[tuple[float, float]] = []
        for lo, hi in self.intervals:
            start = lo
            for olo, ohi in other.intervals:
                if ohi < start or olo > hi:
                    continue
                if olo > start:
                    out.append((start, olo))
                start = max(start, ohi)
                if start >= hi:
                    break
            if start < hi or (start == hi and not other.contains(hi)):
                out.append((start, hi))
        return IntervalSet(tuple(out))

    def minkowski_sum(self, other: IntervalSet) -> IntervalSet:
        """``{a + b | a in self, b in other}``; the sum of closed intervals adds the ends."""
        return IntervalSet(
            tuple((a0 + b0, a1 + b1) for a0, a1 in self.intervals for b0, b1 in other.intervals)
        )

    def scaled(self, c: float) -> IntervalSet:
        """``{c x | x in self}``; a negative factor reverses the intervals."""
        return IntervalSet(
            tuple((min(c * lo, c * hi), max(c * lo, c * hi)) for lo, hi in self.intervals)
        )

    def shifted(self, t: float) -> IntervalSet:
        return IntervalSet(tuple((lo + t, hi + t) for lo, hi in self.intervals))

    def widened(self, eps: float) -> IntervalSet:
        return IntervalSet(tuple((lo - eps, hi + eps) for lo, hi in self.intervals))

    def measure(self) -> float:
        return sum(hi - lo for lo, hi in self.intervals)

    def hull(self) -> IntervalSet:
        if not self.intervals:
            return self
        return IntervalSet(((self.intervals[0][0], self.intervals[-1][1]),))

    __or__ = union
    __and__ = intersection
    __add__ = minkowski_sum

    def __rmul__(self, c: float) -> IntervalSet:
        return self.scaled(c)

    def __str__(self) -> str:
        if not self.intervals:
            return "{}"
        return " ∪ ".join(f"[{lo:.6g}, {hi:.6g}]" for lo, hi in self.intervals)


@dataclass(frozen=True)
class CircleSet:
    """A finite union of closed arcs on the circle ``R / (period Z)``.

    ``pieces`` is the set as an `IntervalSet` inside ``[0, period]``; build with `from_arcs`.
    The full circle is ``[0, period]``. ``period`` defaults to ``2*pi``; a part with k-fold
    symmetry uses ``2*pi/k`` so that orientations that look the same are one point.

    Parameters
    ----------
    pieces : IntervalSet, optional
        The set inside ``[0, period]``.
    period : float, optional
        The circle's length (``2*pi``, or a part's symmetry period).

    Examples
    --------
    >>> import math
    >>> near_zero = CircleSet.from_arcs([(-0.5, 0.5)])  # wraps round 0
    >>> near_zero.contains(0.1), near_zero.contains(2 * math.pi - 0.1), near_zero.contains(math.pi)
    (True, True, False)
    """

    pieces: IntervalSet = IntervalSet()
    period: float = TWO_PI

    def __post_init__(self) -> None:
        if not self.period > 0:
            raise ValueError("a circle's period must be positive")
        p = self.period
        for lo, hi in self.pieces.intervals:
            if lo < 0 or hi > p:
                raise ValueError("pieces must lie in [0, period]; use CircleSet.from_arcs")
        # One spelling per set: [x, p] and [0, y] meet at 0 == p, so the full circle is [0, p].
        if len(self.pieces.intervals) >= 2:
            first, last = self.pieces.intervals[0], self.pieces.intervals[-1]
            if first == (0.0, 0.0) and last[1] == p:
                object.__setattr__(self, "pieces", IntervalSet(self.pieces.intervals[1:]))
            elif last == (p, p) and first[0] == 0.0:
                object.__setattr__(self, "pieces", IntervalSet(self.pieces.intervals[:-1]))
        ivs = self.pieces.intervals
        if ivs and ivs[-1] == (p, p) and ivs[0][0] != 0.0:
            object.__setattr__(self, "pieces", IntervalSet(((0.0, 0.0), *ivs[:-1])))

    @classmethod
    def from_arcs(cls, arcs: Iterable[tuple[float, float]], period: float = TWO_PI) -> CircleSet:
        """Arcs ``(lo, hi)`` running counter-clockwise from ``lo`` to ``hi`` (any real ends).

        An arc with ``hi - lo >= period`` is the whole circle; ``hi < lo`` is empty.
        """
        pieces: list[tuple[float, float]] = []
        for lo, hi in arcs:
            lo, hi = float(lo), float(hi)
            if hi < lo:
                continue
            if hi - lo >= period:
                return cls.full(period)
            start = math.fmod(lo, period)
            if start < 0:
                start += period
            if start >= period:
                start = 0.0
            end = start + (hi - lo)
            if end <= period:
                pieces.append((start, end))
            else:
                pieces.append((start, period))
                pieces.append((0.0, min(end - period, period)))
        return cls(IntervalSet(tuple(pieces)), period)

    @classmethod
    def full(cls, period: float = TWO_PI) -> CircleSet:
        return cls(IntervalSet(((0.0, period),)), period)

    @classmethod
    def empty(cls, period: float = TWO_PI) -> CircleSet:
        return cls(IntervalSet(), period)

    @classmethod
    def point(cls, x: float, period: float = TWO_PI) -> CircleSet:
        return cls.from_arcs([(x, x)], period)

    def _same_circle(self, other: CircleSet) -> None:
        if not isinstance(other, CircleSet) or not math.isclose(self.period, other.period):
            raise ValueError("both sets must lie on circles of the same period")

    def wrap(self, x: float) -> float:
        """``x`` reduced into ``[0, period)``."""
        w = math.fmod(x, self.period)
        if w < 0:
            w += self.period
        return 0.0 if w >= self.period else w

    def is_empty(self) -> bool:
        return self.pieces.is_empty()

    def is_full(self) -> bool:
        return self.pieces.intervals == ((0.0, self.period),)

    def contains(self, x: float) -> bool:
        w = self.wrap(x)
        return self.pieces.contains(w) or (w == 0.0 and self.pieces.contains(self.period))

    def union(self, other: CircleSet) -> CircleSet:
        self._same_circle(other)
        return CircleSet(self.pieces | other.pieces, self.period)

    def intersection(self, other: CircleSet) -> CircleSet:
        self._same_circle(other)
        inter = self.pieces & other.pieces
        # 0 and period are one point: an end at one meets an end at the other.
        extra = []
        if self.pieces.contains(0.0) and other.pieces.contains(self.period):
            extra.append((0.0, 0.0))
        if self.pieces.contains(self.period) and other.pieces.contains(0.0):
            extra.append((0.0, 0.0))
        return CircleSet(inter | IntervalSet(tuple(extra)), self.period)

    def intersects(self, other: CircleSet) -> bool:
        return not self.intersection(other).is_empty()

    def arcs(self) -> tuple[tuple[float, float], ...]:
        """The maximal arcs, ``lo`` in ``[0, period)``; an arc through 0 has ``hi > period``."""
        ivs = list(self.pieces.intervals)
        if not ivs:
            return ()
        if self.is_full():
            return ((0.0, self.period),)
        p = self.period
        if len(ivs) >= 2 and ivs[0][0] == 0.0 and ivs[-1][1] == p:
            first = ivs.pop(0)
            last = ivs.pop()
            ivs.append((last[0], p + first[1]))
        out = [(0.0 if lo == p else lo, hi if lo != p else hi - p) for lo, hi in ivs]
        return tuple(sorted(out))

    def arc_count(self) -> int:
        return len(self.arcs())

    def measure(self) -> float:
        return self.pieces.measure()

    def minkowski_sum(self, other: CircleSet | IntervalSet) -> CircleSet:
        """``{a + b}`` on the circle; ``other`` may be an interval set of real offsets."""
        if isinstance(other, CircleSet):
            self._same_circle(other)
            offsets = other.arcs()
        else:
            offsets = other.intervals
        return CircleSet.from_arcs(
            [(a0 + b0, a1 + b1) for a0, a1 in self.arcs() for b0, b1 in offsets], self.period
        )

    def rotated(self, t: float) -> CircleSet:
        return CircleSet.from_arcs([(lo + t, hi + t) for lo, hi in self.arcs()], self.period)

    def widened(self, eps: float) -> CircleSet:
        return CircleSet.from_arcs([(lo - eps, hi + eps) for lo, hi in self.arcs()], self.period)

    def scaled(self, c: float) -> CircleSet:
        """``{c x}``: multiplication by ``c`` maps the circle of period ``P`` onto ``|c| P``."""
        if c == 0:
            raise ValueError("scaling a circle by 0 is not a map between circles")
        arcs = [(min(c * lo, c * hi), max(c * lo, c * hi)) for lo, hi in self.arcs()]
        return CircleSet.from_arcs(arcs, abs(c) * self.period)

    def with_period(self, period: float) -> CircleSet:
        """Re-express on a circle whose period divides, or is a multiple of, this one.

        A smaller period (a quotient by symmetry) takes the image; a larger one (a lift)
        takes every point that projects into this set.
        """
        ratio = self.period / period
        k = round(ratio) if ratio >= 1 else round(1 / ratio)
        if not math.isclose(ratio if ratio >= 1 else 1 / ratio, k, rel_tol=1e-9):
            raise ValueError("periods must be integer multiples of each other")
        if ratio >= 1:
            return CircleSet.from_arcs(self.arcs(), period)
        copies = [
            (lo + i * self.period, hi + i * self.period) for i in range(k) for lo, hi in self.arcs()
        ]
        return CircleSet.from_arcs(copies, period)

    def hull_arc(self) -> tuple[float, float]:
        """The shortest arc ``(lo, hi)`` holding the whole set (``lo`` in ``[0, period)``)."""
        arcs = self.arcs()
        if not arcs:
            raise ValueError("an empty set has no covering arc")
        if self.is_full():
            return (0.0, self.period)
        gaps = [arcs[(i + 1) % len(arcs)][0] - arcs[i][1] for i in range(len(arcs))]
        gaps[-1] += self.period
        k = max(range(len(arcs)), key=lambda i: gaps[i])
        start = arcs[(k + 1) % len(arcs)][0]
        return (start, start + self.period - gaps[k])

    def hull_width(self) -> float:
        """Width of the shortest arc that holds the whole set (``period`` if none shorter)."""
        arcs = self.arcs()
        if not arcs:
            return 0.0
        if self.is_full():
            return self.period
        # The shortest covering arc leaves out the largest gap between consecutive arcs.
        gaps = [arcs[(i + 1) % len(arcs)][0] - arcs[i][1] for i in range(len(arcs))]
        gaps[-1] += self.period
        return self.period - max(gaps)

    __or__ = union
    __and__ = intersection
    __add__ = minkowski_sum

    def __rmul__(self, c: float) -> CircleSet:
        return self.scaled(c)

    def __str__(self) -> str:
        arcs = self.arcs()
        if not arcs:
            return "{}"
        return " ∪ ".join(f"[{lo:.6g}, {hi:.6g}]" for lo, hi in arcs) + f" (mod {self.period:.6g})"


@dataclass(frozen=True)
class Box:
    """An axis-aligned closed box: one ``(lo, hi)`` per dimension.

    Parameters
    ----------
    bounds : tuple of (float, float)
        ``(lo, hi)`` per dimension.

    Examples
    --------
    >>> Box(((0, 1), (0, 2))).bounds
    ((0.0, 1.0), (0.0, 2.0))
    """

    bounds: tuple[tuple[float, float], ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "bounds", tuple((float(lo), float(hi)) for lo, hi in self.bounds))

    @property
    def dimension(self) -> int:
        return len(self.bounds)

    def is_empty(self) -> bool:
        return any(hi < lo for lo, hi in self.bounds)

    def contains(self, point: Sequence[float]) -> bool:
        return all(lo <= x <= hi for (lo, hi), x in zip(self.bounds, point, strict=True))

    def intersection(self, other: Box) -> Box:
        return Box(
            tuple(
                (max(a0, b0), min(a1, b1))
                for (a0, a1), (b0, b1) in zip(self.bounds, other.bounds, strict=True)
            )
        )

    def minkowski_sum(self, other: Box) -> Box:
        return Box(
            tuple(
                (a0 + b0, a1 + b1)
                for (a0, a1), (b0, b1) in zip(self.bounds, other.bounds, strict=True)
            )
        )

    def scaled(self, c: float) -> Box:
        return Box(tuple((min(c * lo, c * hi), max(c * lo, c * hi)) for lo, hi in self.bounds))

    def contains_box(self, other: Box) -> bool:
        return all(
            a0 <= b0 and b1 <= a1
            for (a0, a1), (b0, b1) in zip(self.bounds, other.bounds, strict=True)
        )


@dataclass(frozen=True)
class BoxSet:
    """A joint bounding set ``B(v1, ..., vn)``: a finite union of boxes over named variables.

    Parameters
    ----------
    names : tuple of str
        The variables, in the boxes' order.
    boxes : tuple of Box, optional
        The union's boxes.

    Examples
    --------
    >>> region = BoxSet(("x", "y"), (Box(((0, 1), (0, 2))),))
    >>> region.contains((0.5, 1.0)), region.contains((2.0, 1.0))
    (True, False)
    """

    names: tuple[str, ...]
    boxes: tuple[Box, ...] = ()

    def __post_init__(self) -> None:
        if len(set(self.names)) != len(self.names):
            raise ValueError("variable names must be distinct")
        for box in self.boxes:
            if box.dimension != len(self.names):
                raise ValueError("every box needs one (lo, hi) per variable")
        kept = [b for b in self.boxes if not b.is_empty()]
        # Drop boxes inside another: keeps the spelling small and the equality meaningful.
        unique: list[Box] = []
        for b in sorted(set(kept), key=lambda b: b.bounds):
            if not any(o != b and o.contains_box(b) for o in kept):
                unique.append(b)
        object.__setattr__(self, "boxes", tuple(unique))

    @classmethod
    def product(cls, factors: dict[str, IntervalSet]) -> BoxSet:
        """The joint set of independent variables: the Cartesian product of their sets."""
        names = tuple(factors)
        boxes: list[tuple[tuple[float, float], ...]] = [()]
        for name in names:
            boxes = [(*b, iv) for b in boxes for iv in factors[name].intervals]
        return cls(names, tuple(Box(b) for b in boxes))

    def is_empty(self) -> bool:
        return not self.boxes

    def contains(self, point: Sequence[float] | dict[str, float]) -> bool:
        if isinstance(point, dict):
            point = [point[n] for n in self.names]
        return any(b.contains(point) for b in self.boxes)

    def _same_vars(self, other: BoxSet) -> None:
        if self.names != other.names:
            raise ValueError(f"variables differ: {self.names} vs {other.names}")

    def union(self, other: BoxSet) -> BoxSet:
        self._same_vars(other)
        return BoxSet(self.names, self.boxes + other.boxes)

    def intersection(self, other: BoxSet) -> BoxSet:
        self._same_vars(other)
        return BoxSet(self.names, tuple(a.intersection(b) for a in self.boxes for b in other.boxes))

    def intersects(self, other: BoxSet) -> bool:
        return not self.intersection(other).is_empty()

    def minkowski_sum(self, other: BoxSet) -> BoxSet:
        self._same_vars(other)
        return BoxSet(
            self.names, tuple(a.minkowski_sum(b) for a in self.boxes for b in other.boxes)
        )

    def scaled(self, c: float) -> BoxSet:
        return BoxSet(self.names, tuple(b.scaled(c) for b in self.boxes))

    def conditional(self, name: str, value: float) -> BoxSet:
        """``B(others | name = value)``: the slice of the joint set, over the other variables."""
        k = self.names.index(name)
        rest = self.names[:k] + self.names[k + 1 :]
        boxes = tuple(
            Box(b.bounds[:k] + b.bounds[k + 1 :])
            for b in self.boxes
            if b.bounds[k][0] <= value <= b.bounds[k][1]
        )
        return BoxSet(rest, boxes)

    def marginal(self, names: Sequence[str]) -> BoxSet:
        """The bounding set of a subset of the variables (projection of the joint set)."""
        idx = [self.names.index(n) for n in names]
        return BoxSet(tuple(names), tuple(Box(tuple(b.bounds[i] for i in idx)) for b in self.boxes))

    def as_interval_set(self) -> IntervalSet:
        """A one-variable joint set as an `IntervalSet`."""
        if len(self.names) != 1:
            raise ValueError("only a set over one variable is an interval set")
        return IntervalSet(tuple(b.bounds[0] for b in self.boxes))

    __or__ = union
    __and__ = intersection
    __add__ = minkowski_sum

    def __rmul__(self, c: float) -> BoxSet:
        return self.scaled(c)


__all__ = ["TWO_PI", "BoundingSet", "Box", "BoxSet", "CircleSet", "IntervalSet"]
