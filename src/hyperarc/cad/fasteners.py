"""Fasteners recognised on import: bolts, screws, nuts, washers, pins, rivets, balls (issue 19).

The seed's relational model (section II) knows two relations between parts: contacts and
attachments, and its first precondition is that an operation releases the attachments it
cuts. A CAD file knows neither: a screwed nut is a ring around a cylinder, a contact like
any other, so a plan slides the bolt out through its nut. This module finds the fasteners
from their names and their shapes and says what each is in the relational model:

* a nut (or a screw in the part it is driven into) and the cylinder through it form a
  *threaded* attachment (`Attachment.threaded`), released by unscrewing along the axis;
* a rivet is a permanent attachment between the parts it holds;
* pins, washers and balls are parts; balls trapped between rings become a group
  (`trapped_groups`).

`fasteners` on import (`apply_fasteners`): ``keep`` keeps them as parts and adds the threads
and rivets as attachments; ``attach`` turns each cluster of touching fasteners (a bolt, its
nut and washers) into one attachment between the parts it joins and leaves it out of the
part list (APLAN's "drop the screws"); ``off`` recognises nothing.

Shape tests work on surface samples in the body's own frame. An elongated body (a bolt, a
rod) has one principal axis of inertia whose moment differs from the two equal others; a
*head* is a short stretch at one end of it much wider than the shank. A ring (one through
hole: Euler number 0) is coaxial with a cylinder when the cylinder's axis runs through the
hole; it is a nut when its rim is a hexagon (or its bore a modelled thread) and a washer
when it is round. A ball is a body whose samples all lie at one distance from its centre. A
pin is a straight headless solid cylinder in coaxial bores of two or more parts, or one with
a round collar whose shank runs bare between them (a guide pin: a bolt clamps the parts
between its head and its thread, so nothing of its shank is bare there); a rivet a headed one
through two or more plates, set (headed on both ends) or with a round head and a free tail
(`_pins_and_rivets`).

A *modelled* thread (`helix_of`) is a helical surface: the distance of its surface from the
axis is a periodic function of ``t / pitch - angle / 2 pi`` (``t`` along the axis), so the
first harmonic of the radius in that phase carries most of its variation. Concentric grooves
vary with ``t`` alone and a plain bore not at all; neither is a thread. In the mesh, the
flanks of a modelled nut touch the flanks of its bolt, so the geometry blocks the nut along
the axis both ways: the unscrew is a helical motion no translation models, and the import
drops those flank hits along the unscrew direction (`apply_fasteners`). A nut drawn without
flanks but with its bore at the thread's minor diameter, smaller than the bolt's shank (how
part libraries draw one: the session-9 pusher's M5 nuts), overlaps the shank where the
threads engage; the overlap blocks the nut along the axis both ways too, and the import frees
the unscrew sense of such a pair the same way.
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np

from hyperarc.cad.bodies import Body, CadWarning
from hyperarc.cad.sampling import sample_surface
from hyperarc.errors import InputError, excerpt
from hyperarc.model.directions import DirectionSet

FastenerMode = Literal["keep", "attach", "off"]
FASTENER_MODES: tuple[str, ...] = ("keep", "attach", "off")

#: Words naming each kind, in several languages (accents folded, lower case). A word matches
#: a whole token of the name, or the end of a longer token (German compounds:
#: ``Sechskantschraube``) when it has five letters or more.
KIND_WORDS: dict[str, tuple[str, ...]] = {
    "bolt": ("bolt", "boulon", "bullone", "perno", "bolzen", "болт"),
    "screw": ("screw", "schraube", "vis", "tornillo", "vite", "parafuso", "винт", "sruba"),
    "nut": ("nut", "mutter", "ecrou", "tuerca", "dado", "porca", "гаика", "nakretka"),
    "washer": ("washer", "scheibe", "rondelle", "arandela", "rondella", "шаиба", "podkladka"),
    "pin": ("pin", "dowel", "stift", "goupille", "pasador", "spina", "штифт", "kolek"),
    "rivet": ("rivet", "niet", "niete", "remache", "rivetto", "rebite", "заклепка", "nit"),
    "ball": ("ball", "sphere", "kugel", "bille", "bola", "sfera", "esfera", "шар", "шарик"),
}
FASTENER_KINDS = tuple(KIND_WORDS)

#: A ball is no bigger than this fraction of the model's diagonal.
BALL_SIZE = 0.25
#: Samples of a ball lie within this relative spread of its radius.
BALL_SPREAD = 0.03
#: An elongated body's two transverse moments agree within this fraction...
ROUND = 0.08
#: ...and its axial moment is below this fraction of them.
ELONGATED = 0.6
#: A head is at least this many times the shank's radius, over at most this share of the
#: length.
HEAD_RATIO, HEAD_SHARE = 1.3, 0.4
#: A rim whose narrowest angular sector reaches less than this share of its widest is
#: polygonal; otherwise round (a washer). A nut's rim is a hexagon (cos 30 = 0.87) or an
#: octagon (0.92): at least `HEX_RIM`. A square block around a shaft (0.71: a housing with a
#: bore) is no nut unless its name or a modelled thread says so.
ROUND_RIM, HEX_RIM = 0.95, 0.8
#: A nut is at most this long along its axis, in outer diameters, and its outer radius at
#: most this many times the shank's (an M8 nut's corners: 1.8; a wide washer: 3).
SQUAT, WIDE = 1.0, 3.5
#: A pin is at least this many diameters long (ISO 2338 dowels: 2.5 to 10), straight (its
#: radius within this ratio along the shank, the ends' chamfers aside) and sits in coaxial
#: bores of at least two parts.
PIN_SLENDER, STRAIGHT = 2.5, 1.1
#: A bore around a shank: samples of the other part within these multiples of the shank's
#: radius from its axis cover at least this many of 24 sectors around it.
BORE_REACH, BORE_SECTORS = (0.8, 1.25), 20
#: A rivet's free tail sticks out at least this many shank radii past the parts it joins.
TAIL = 0.5
#: A headed cylinder whose shank runs bare (no part within `BARE_REACH` shank radii of its
#: axis) for at least this many diameters between the parts it passes through clamps
#: nothing: a bolt or screw presses the parts between its head and its thread together, a
#: guide pin carries parts that slide along it (the shear mold's pins: 1.9 diameters bare).
BARE, BARE_REACH = 1.0, 2.0
#: Axes within this cosine are parallel; a direction within it names the axis.
PARALLEL = 0.995
_SAMPLES = 3000
#: A modelled thread: the helix's first harmonic explains at least this share of the
#: variance of the surface's distance from the axis...
HELIX_SHARE = 0.5
#: ...which spreads by at least this fraction of the mean radius (a faceted plain bore
#: spreads far less; an ISO thread's depth is about 0.1 of its radius)...
THREAD_DEPTH = 0.01
#: ...with a pitch between these multiples of the radius (fine M64: 0.1; coarse M1: 0.5).
PITCH_RANGE = (0.03, 2.0)
#: Surface samples per body for the thread test (the engaged stretch is a share of it).
_HELIX_SAMPLES = 12_000
#: A screw-on pair (`_screw_on`): a thread-like interference band is at most this fraction of
#: its radius deep (an ISO thread's depth is about 0.1 of its radius; the overlap a model
#: draws with the crest of one part in the root of the other is at most that)...
SCREW_DEPTH = 0.2
#: ...and the two parts' axes are the same line within this fraction of that radius.
COAXIAL = 0.05


def _fold(text: str) -> str:
    """Lower case without accents (``Écrou`` -> ``ecrou``, ``гайка`` -> ``гаика``)."""
    decomposed = unicodedata.normalize("NFKD", text.casefold())
    return "".join(c for c in decomposed if not unicodedata.combining(c))


def _tokens(name: str) -> list[str]:
    spaced = re.sub(r"(?<=[a-z])(?=[A-Z])", " ", name)  # camelCase -> camel Case
    return [t for t in re.split(r"[^\w]+|_|\d+", _fold(spaced)) if t]


def kind_from_name(name: str) -> str | None:
    """The fastener kind a part's name says, if any.

    Parameters
    ----------
    name : str
        A part's name.

    Returns
    -------
    str or None
        A key of `KIND_WORDS`, None when the name says no kind.

    Examples
    --------
    >>> [kind_from_name(n) for n in ("bolt_1_6", "HexNut-M8", "Sechskantschraube", "Écrou 2",
    ...                              "plate_1", "peanut", "ball_bearing")]
    ['bolt', 'nut', 'screw', 'nut', None, None, 'ball']
    """
    tokens = _tokens(name)
    for kind, words in KIND_WORDS.items():
        for token in tokens:
            if token in words:
                return kind
    for kind, words in KIND_WORDS.items():
        for token in tokens:
            if any(len(w) >= 5 and token.endswith(w) and token != w for w in words):
                return kind
    return None


@dataclass(frozen=True)
class Shape:
    """What the samples of one body say about its shape (all lengths in file units)."""

    centre: np.ndarray
    axis: np.ndarray | None  # unit, for an elongated body
    ring: bool  # one through hole
    ball: float  # radius, when the body is a ball (else 0)
    length: float  # extent along the axis (elongated bodies)
    shank: float  # the shank's radius
    head: int  # +1 / -1: the head is at the +axis / -axis end; 0: no head
    head_ratio: float
    size: float  # bounding-box diagonal
    heads: int = 0  # ends with a head: 2 for a set rivet (its formed tail is a head too)
    head_round: bool = False  # the (first) head's rim is round, not a hexagon
    straight: bool = False  # the radius is the same along the shank (a pin, a plain rod)


def shape_of(body: Body, *, seed: int = 0) -> Shape:
    """Measure one body (module docstring)."""
    mesh = body.mesh
    points, _ = sample_surface(mesh, _SAMPLES, seed)
    points = np.asarray(points, dtype=float)
    centre = points.mean(axis=0)
    size = float(np.linalg.norm(mesh.extents))
    ring = bool(mesh.is_watertight and mesh.euler_number == 0)
    distance = np.linalg.norm(points - centre, axis=1)
    ball = float(distance.mean()) if distance.std() < BALL_SPREAD * distance.mean() else 0.0
    moments = np.asarray(mesh.principal_inertia_components, dtype=float)
    vectors = np.asarray(mesh.principal_inertia_vectors, dtype=float)
    order = np.argsort(moments)
    low, mid, high = moments[order]
    axis = None
    length = shank = head_ratio = 0.0
    head = 0
    if high > 0 and (high - mid) <= ROUND * high and low < ELONGATED * mid and not ball:
        axis = vectors[order[0]] / np.linalg.norm(vectors[order[0]])
        t = (points - centre) @ axis
        r = np.linalg.norm((points - centre) - np.outer(t, axis), axis=1)
        length = float(t.max() - t.min())
        bins = np.linspace(t.min(), t.max(), 21)
        index = np.clip(np.digitize(t, bins) - 1, 0, 19)
        profile = np.array([r[index == k].max() if (index == k).any() else 0.0 for k in range(20)])
        shank = float(np.median(profile[profile > 0]))
        ends = []
        for sign, stretch in ((-1, profile), (1, profile[::-1])):
            wide = 0
            while wide < len(stretch) and stretch[wide] > HEAD_RATIO * shank:
                wide += 1
            if 0 < wide <= HEAD_SHARE * len(stretch):
                ends.append((sign, wide, float(stretch[:wide].max() / shank)))
        heads = len(ends)
        head_round = False
        if ends:
            head, wide, head_ratio = ends[0]
            in_head = index < wide if head < 0 else index >= 20 - wide
            head_round = _rim_roundness(points[in_head], centre, axis) >= ROUND_RIM
        # Straight: the middle of the profile (ends left out: chamfers) within STRAIGHT.
        middle = profile[2:18][profile[2:18] > 0]
        straight = bool(len(middle)) and float(middle.max()) <= STRAIGHT * float(middle.min())
        return Shape(
            centre, axis, ring, ball, length, shank, head, head_ratio, size,
            heads, head_round, straight,
        )  # fmt: skip
    return Shape(centre, axis, ring, ball, length, shank, head, head_ratio, size)


def _rim_roundness(points: np.ndarray, centre: np.ndarray, axis: np.ndarray) -> float:
    """Narrowest over widest outer radius of a ring, over 24 sectors around `axis`."""
    helper = np.eye(3)[int(np.argmin(np.abs(axis)))]
    e1 = np.cross(axis, helper)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(axis, e1)
    rel = points - centre
    u, v = rel @ e1, rel @ e2
    angle = np.arctan2(v, u)
    radius = np.hypot(u, v)
    sector = ((angle + np.pi) / (2 * np.pi) * 24).astype(int) % 24
    reach = np.array([radius[sector == k].max() if (sector == k).any() else 0 for k in range(24)])
    return float(reach.min() / reach.max()) if reach.max() > 0 else 0.0


@dataclass(frozen=True)
class Helix:
    """A modelled thread: `pitch` (file units per turn), its hand, and the share of the
    radius's variance the helix explains (`helix_of`).

    Parameters
    ----------
    pitch : float
        File units per turn.
    right_hand : bool
        Whether it is right-handed.
    share : float
        The share of the radius's variance the helix explains (0 to 1).

    Examples
    --------
    >>> print(Helix(pitch=1.25, right_hand=True, share=0.9))
    modelled thread: right-hand helix, pitch 1.25
    """

    pitch: float
    right_hand: bool
    share: float

    def __str__(self) -> str:
        hand = "right" if self.right_hand else "left"
        return f"modelled thread: {hand}-hand helix, pitch {self.pitch:.3g}"


def helix_of(
    points: np.ndarray, normals: np.ndarray, centre: np.ndarray, axis: np.ndarray, reach: float
) -> Helix | None:
    """The helix the surface samples `points` (with their face `normals`) follow around the
    line through `centre` along the unit `axis`, within `reach` of it; None when they follow
    none (module docstring).

    The radius as a function of ``t`` is binned finely and, for each hand (and for none:
    grooves), multiplied by ``exp(-i hand angle)``; an inverse FFT then gives the first
    harmonic's amplitude at every axial frequency at once. Faces across the axis (end faces,
    a head's underside) are left out: their distance from the axis says nothing of a thread.

    >>> t = np.linspace(0, 3, 40_000); a = t * 2 * np.pi / 0.5 * 7.3  # scattered angles
    >>> phase = np.mod(t / 0.5 - a / (2 * np.pi), 1.0); r = 1 - 0.2 * np.abs(2 * phase - 1)
    >>> pts = np.c_[r * np.cos(a), r * np.sin(a), t]; nrm = np.c_[np.cos(a), np.sin(a), 0 * t]
    >>> print(helix_of(pts, nrm, np.zeros(3), np.array([0.0, 0, 1]), 1.5))
    modelled thread: right-hand helix, pitch 0.5
    """
    rel = points - centre
    t = rel @ axis
    radius = np.linalg.norm(rel - np.outer(t, axis), axis=1)
    helper = np.eye(3)[int(np.argmin(np.abs(axis)))]
    e1 = np.cross(axis, helper)
    e1 /= np.linalg.norm(e1)
    angle = np.arctan2(rel @ np.cross(axis, e1), rel @ e1)
    keep = (np.abs(normals @ axis) < 0.95) & (radius < reach)
    t, radius, angle = t[keep], radius[keep], angle[keep]
    if len(t) < 200 or float(np.ptp(t)) <= 0:
        return None
    mean = float(radius.mean())
    wave = radius - mean
    variance = float(wave.var())
    if np.sqrt(variance) < THREAD_DEPTH * mean:
        return None  # a plain (faceted) cylinder
    bins, padded = 4096, 4 * 4096  # padding: frequency steps a quarter of 1 / length
    step = float(np.ptp(t)) / bins
    index = np.minimum(((t - t.min()) / step).astype(int), bins - 1)
    frequency = np.arange(padded // 2) / (padded * step)
    band = (frequency > 1 / (PITCH_RANGE[1] * mean)) & (frequency < 1 / (PITCH_RANGE[0] * mean))
    if not band.any():
        return None
    best: dict[int, tuple[float, float]] = {}
    for hand in (1, 0, -1):
        binned = np.zeros(padded, dtype=complex)
        np.add.at(binned, index, wave * np.exp(-1j * hand * angle))
        amplitude = np.abs(np.fft.ifft(binned)[: padded // 2] * padded)[band] / len(t)
        k = int(np.argmax(amplitude))
        best[hand] = (2 * float(amplitude[k]) ** 2 / variance, 1 / float(frequency[band][k]))
    hand = 1 if best[1][0] >= best[-1][0] else -1
    share, pitch = best[hand]
    if share < HELIX_SHARE or share <= best[0][0]:
        return None
    return Helix(pitch, hand == 1, share)


def _near_axis(body: Body, centre: np.ndarray, axis: np.ndarray, reach: float, seed: int):
    """Surface samples of `body` within `reach` of the axis: points, normals, axial t."""
    points, faces = sample_surface(body.mesh, _HELIX_SAMPLES, seed)
    points = np.asarray(points, dtype=float)
    normals = np.asarray(body.mesh.face_normals, dtype=float)[faces]
    rel = points - centre
    t = rel @ axis
    near = np.linalg.norm(rel - np.outer(t, axis), axis=1) < reach
    return points[near], normals[near], t[near]


def thread_helix(
    turning: Body, partner: Body, centre: np.ndarray, axis: np.ndarray, radius: float
) -> Helix | None:
    """The modelled thread between two coaxial bodies (a nut and its bolt, a screw and its
    tapped hole), if either surface is a helix where both lie within 1.3 `radius` (the
    thread's outer radius) of the axis: the engaged stretch."""
    reach = 1.3 * radius
    first = _near_axis(turning, centre, axis, reach, seed=1)
    second = _near_axis(partner, centre, axis, reach, seed=2)
    if not len(first[2]) or not len(second[2]):
        return None
    low = max(first[2].min(), second[2].min())
    high = min(first[2].max(), second[2].max())
    found = []
    for points, normals, t in (first, second):
        engaged = (t >= low) & (t <= high)
        helix = helix_of(points[engaged], normals[engaged], centre, axis, reach)
        if helix is not None:
            found.append(helix)
    return max(found, key=lambda h: h.share) if found else None


@dataclass(frozen=True)
class Fastener:
    """One recognised fastener: its part, kind and the evidence (`reason`).

    Parameters
    ----------
    part : str
        The part's name.
    kind : str
        Its kind (a key of `KIND_WORDS`).
    reason : str
        What gave it away (its name, or its shape).

    Examples
    --------
    >>> Fastener("bolt_1", "bolt", "name 'bolt_1'")
    Fastener(part='bolt_1', kind='bolt', reason="name 'bolt_1'")
    """

    part: str
    kind: str
    reason: str


@dataclass(frozen=True)
class Thread:
    """`turning` is screwed on `partner`; it leaves it along `axis` (a direction name, or
    None when no direction of the model is parallel to the thread).

    Parameters
    ----------
    turning : str
        The part turned (a nut, a screw).
    partner : str
        The part it is screwed on.
    axis : str or None
        The direction it leaves along when unscrewed.
    reason : str
        What gave the thread away.
    helix : Helix, optional
        The modelled thread, when the meshes model one.

    Examples
    --------
    >>> thread = Thread("nut_1", "bolt_1", "+z", "a nut coaxial with a bolt")
    >>> thread.turning, thread.axis, thread.helix
    ('nut_1', '+z', None)
    """

    turning: str
    partner: str
    axis: str | None
    reason: str
    helix: Helix | None = None  # a modelled thread: its flanks block no unscrew


@dataclass(frozen=True)
class Recognition:
    """The fasteners and threads found in one model.

    Parameters
    ----------
    fasteners : tuple of Fastener
        The parts recognised as fasteners.
    threads : tuple of Thread
        The threaded pairs.

    Examples
    --------
    >>> found = Recognition((Fastener("bolt_1", "bolt", "name 'bolt_1'"),), ())
    >>> found.kind("bolt_1"), found.kind("cover")
    ('bolt', None)
    >>> found.comments()
    ['# fasteners recognised (part: kind, why):', "#   bolt_1: bolt, name 'bolt_1'"]
    """

    fasteners: tuple[Fastener, ...]
    threads: tuple[Thread, ...]

    def kind(self, part: str) -> str | None:
        return next((f.kind for f in self.fasteners if f.part == part), None)

    def comments(self) -> list[str]:
        """Lines for the native file: what was recognised and why."""
        if not self.fasteners and not self.threads:
            return ["# fasteners: none recognised (by name or shape)"]
        lines = ["# fasteners recognised (part: kind, why):"]
        if not self.fasteners:
            lines = ["# fasteners: none recognised (by name or shape); threads:"]
        lines += [f"#   {f.part}: {f.kind}, {f.reason}" for f in self.fasteners]
        for t in self.threads:
            where = t.axis or "an axis no model direction follows"
            lines.append(
                f"#   thread: {t.turning} on {t.partner}, unscrews along {where} ({t.reason})"
            )
        return lines


def _direction_name(vector: np.ndarray, directions: DirectionSet) -> str | None:
    for d in directions:
        if float(np.dot(vector, d.vector)) > PARALLEL:
            return d.name
    return None


def recognise(
    bodies: Sequence[Body],
    contacts: Sequence[tuple[str, str]],
    directions: DirectionSet,
    model_size: float,
    overlapping: dict[tuple[str, str], Sequence[str]] | None = None,
) -> Recognition:
    """Fasteners among `bodies` and the threads between them (module docstring).

    `contacts` are the touching pairs of part names; `directions` the model's (a thread's
    axis is named by the one parallel to it); `model_size` its diagonal; `overlapping` the
    pairs whose contact is an overlap, with their free lists: where the overlap blocks the
    sense a screw-on pair (`_screw_on`) unscrews along, the pair is one.
    """

    shapes = {b.name: shape_of(b, seed=k) for k, b in enumerate(bodies)}
    samples = {b.name: sample_surface(b.mesh, _SAMPLES, k)[0] for k, b in enumerate(bodies)}
    touching: dict[str, set[str]] = {b.name: set() for b in bodies}
    for first, second in contacts:
        touching.setdefault(first, set()).add(second)
        touching.setdefault(second, set()).add(first)
    found: dict[str, Fastener] = {}
    for body in bodies:
        fastener = _classify(body.name, shapes[body.name], model_size)
        if fastener is not None:
            found[body.name] = fastener
    # Rings around a cylinder: nuts (polygonal rim or a modelled thread) and washers.
    by_name = {b.name: b for b in bodies}
    rings_on: dict[str, tuple[str, np.ndarray, Helix | None]] = {}
    for name, shape in shapes.items():
        named = found[name].kind if name in found else None
        if named not in (None, "nut", "washer") or (named is None and not shape.ring):
            continue  # a named nut may have modelled threads (not one hole); others must
        for other in sorted(touching.get(name, ())):
            axis = _through(shapes[other], samples[name], shape)
            if axis is None:
                continue
            cylinder = shapes[other]
            helix = thread_helix(
                by_name[name], by_name[other], cylinder.centre, axis, cylinder.shank
            )
            modelled = f", {helix}" if helix is not None else ""
            if name in found and "shape" not in found[name].reason:
                found[name] = Fastener(
                    name,
                    found[name].kind,
                    f"{found[name].reason} and shape: a ring around {other}'s axis{modelled}",
                )
            if name not in found and _squat(samples[name], shape.centre, axis, cylinder.shank):
                roundness = _rim_roundness(samples[name], shape.centre, axis)
                rim = "round" if roundness >= ROUND_RIM else "polygonal"
                if helix is not None or HEX_RIM <= roundness < ROUND_RIM:
                    kind: str | None = "nut"
                else:  # round: a washer; square or stranger: a block with a bore
                    kind = "washer" if roundness >= ROUND_RIM else None
                if kind is not None:
                    found[name] = Fastener(
                        name,
                        kind,
                        f"shape: a ring around {other}'s axis, {rim} rim ({roundness:.2f})"
                        f"{modelled}",
                    )
            if name in found:
                rings_on[name] = (other, axis, helix)
            break
    _pins_and_rivets(by_name, found, shapes, touching, rings_on)
    threads = _threads(by_name, found, shapes, samples, touching, rings_on, directions)
    threaded = {frozenset((t.turning, t.partner)) for t in threads}
    screwed = []
    for (first, second), free in (overlapping or {}).items():
        if first in found or second in found or frozenset((first, second)) in threaded:
            continue  # a bolt, nut or washer is recognised as what it is
        thread = _screw_on(by_name[first], by_name[second], directions)
        if thread is None or thread.axis is None:
            continue
        names = directions.names
        leaves = thread.axis
        if first != thread.turning:  # the free list is the first part's
            leaves = names[directions.opposite[names.index(thread.axis)]]
        if leaves not in free:
            # Where the overlap lets it slide out already (a lens pressed in a mouth, a
            # press fit), nothing needs unscrewing: no thread is made up.
            screwed.append(thread)
    threads = (*threads, *screwed)
    ordered = tuple(found[b.name] for b in bodies if b.name in found)
    return Recognition(ordered, threads)


def _bores(shank: Shape, body: Body) -> bool:
    """`body` has a bore around `shank` (an elongated body): its surface within
    `BORE_REACH` shank radii of the axis, alongside the shank, all around it."""
    assert shank.axis is not None
    reach = BORE_REACH[1] * shank.shank
    points, _, t = _near_axis(body, shank.centre, shank.axis, reach, seed=3)
    rel = points - shank.centre
    radius = np.linalg.norm(rel - np.outer(t, shank.axis), axis=1)
    wall = (radius >= BORE_REACH[0] * shank.shank) & (np.abs(t) <= shank.length / 2)
    if wall.sum() < BORE_SECTORS:
        return False
    helper = np.eye(3)[int(np.argmin(np.abs(shank.axis)))]
    e1 = np.cross(shank.axis, helper)
    e1 /= np.linalg.norm(e1)
    angle = np.arctan2(rel[wall] @ np.cross(shank.axis, e1), rel[wall] @ e1)
    sectors = np.unique(((angle + np.pi) / (2 * np.pi) * 24).astype(int) % 24)
    return len(sectors) >= BORE_SECTORS


def _pins_and_rivets(
    bodies: dict[str, Body],
    found: dict[str, Fastener],
    shapes: dict[str, Shape],
    touching: dict[str, set[str]],
    rings_on: dict[str, tuple[str, np.ndarray, Helix | None]],
) -> None:
    """Pins and rivets by shape, in `found` (module docstring of the rules' constants).

    A *pin*: a straight headless solid cylinder (no through hole) at least `PIN_SLENDER`
    diameters long in coaxial bores of two or more parts. A *rivet*: a cylinder with a head
    through bores of two or more parts (the plates it joins), either set (a head on both
    ends: the formed tail) or with a round head and a free tail sticking out past the
    plates with nothing on it. A *guide pin*: a straight cylinder with a round collar, as
    slender as a pin, in such bores, bare for `BARE` diameters between the parts it passes
    through (`_bare_stretch`): it clamps nothing, so it is no bolt.
    Cylinders that carry a nut are bolts, studs or threaded rods, never pins or rivets.
    """
    carrying = {cylinder for cylinder, _, _ in rings_on.values()}
    for name, shape in shapes.items():
        if shape.axis is None or name in carrying:
            continue
        current = found.get(name)
        if current is not None and not (
            current.kind == "bolt" and current.reason.startswith("shape")
        ):
            continue  # named fasteners are what their names say
        # A pin is solid: a tube around something (a pen's barrel) is no pin.
        pin = current is None and not shape.head and shape.straight and not shape.ring
        pin = pin and shape.length >= PIN_SLENDER * 2 * shape.shank
        if not pin and current is None:
            continue
        others = [o for o in sorted(touching.get(name, ())) if o not in found or o in carrying]
        bored = [o for o in others if _bores(shape, bodies[o])]
        if len(bored) < 2:
            continue
        through = ", ".join(bored)
        slender = shape.length / (2 * shape.shank) if shape.shank > 0 else 0.0
        if pin:
            found[name] = Fastener(
                name,
                "pin",
                f"shape: a straight cylinder {slender:.1f} diameters long, no head, "
                f"in coaxial bores of {through}",
            )
        elif shape.heads == 2:
            found[name] = Fastener(
                name, "rivet", f"shape: a cylinder with a head on both ends through {through}"
            )
        elif shape.head_round and _free_tail(shape, bodies[name], [bodies[o] for o in bored]):
            found[name] = Fastener(
                name,
                "rivet",
                f"shape: a cylinder with a round head through {through}, its tail free",
            )
        elif shape.head_round and shape.straight and slender >= PIN_SLENDER:
            bare = _bare_stretch(shape, [bodies[o] for o in others])
            if bare >= BARE * 2 * shape.shank:
                found[name] = Fastener(
                    name,
                    "pin",
                    f"shape: a straight cylinder {slender:.1f} diameters long with a round "
                    f"collar, in coaxial bores of {through}, bare for "
                    f"{bare / (2 * shape.shank):.1f} diameters between them: it clamps "
                    "nothing (a guide pin)",
                )


def _bare_stretch(shape: Shape, others: list[Body]) -> float:
    """The longest stretch of the shank, between the parts around it, that no part of
    `others` comes within `BARE_REACH` shank radii of: each part covers the axial span of
    its samples near the axis (a span, not its samples, so sparse samples leave no holes)."""
    assert shape.axis is not None
    reach = BARE_REACH * shape.shank
    spans = sorted(
        (float(t.min()), float(t.max()))
        for t in (_near_axis(o, shape.centre, shape.axis, reach, seed=6)[2] for o in others)
        if len(t)
    )
    longest, end = 0.0, None
    for low, high in spans:
        if end is not None and low > end:
            longest = max(longest, low - end)
        end = high if end is None else max(end, high)
    return longest


def _free_tail(shape: Shape, body: Body, plates: list[Body]) -> bool:
    """The end opposite the head sticks out at least `TAIL` shank radii past every plate."""
    assert shape.axis is not None
    tail = -shape.head * shape.axis
    reach = 2 * shape.shank
    tip = float(
        np.max((_near_axis(body, shape.centre, shape.axis, reach, 4)[0] - shape.centre) @ tail)
    )
    far = max(
        float(np.max((points - shape.centre) @ tail, initial=-np.inf))
        for points, _, _ in (_near_axis(p, shape.centre, shape.axis, reach, 5) for p in plates)
    )
    return tip - far >= TAIL * shape.shank


def _classify(name: str, shape: Shape, model_size: float) -> Fastener | None:
    """A fastener from the name, confirmed or found by the shape; rings wait for their axis."""
    named = kind_from_name(name)
    by_shape, evidence = None, ""
    if shape.ball and 2 * shape.ball <= BALL_SIZE * model_size:
        by_shape, evidence = "ball", f"a sphere of radius {shape.ball:.3g}"
    elif shape.axis is not None and shape.head and shape.length > 3 * shape.shank:
        by_shape = "bolt"
        evidence = f"a cylinder with a head {shape.head_ratio:.1f}x the shank"
    if named is not None:
        agree = by_shape == named or (named == "screw" and by_shape == "bolt")
        return Fastener(
            name, named, f"name '{name}'" + (f" and shape: {evidence}" if agree else "")
        )
    if by_shape is not None:
        return Fastener(name, by_shape, f"shape: {evidence}")
    return None


def _squat(points: np.ndarray, centre: np.ndarray, axis: np.ndarray, shank: float) -> bool:
    """A ring no longer along its axis than `SQUAT` times its outer diameter and no wider
    than `WIDE` times the shank it sits on: a nut or a washer (a tube around a shaft, or a
    cover plate with one hole, is not)."""
    rel = points - centre
    t = rel @ axis
    radius = np.linalg.norm(rel - np.outer(t, axis), axis=1)
    outer = float(radius.max())
    return float(t.max() - t.min()) <= SQUAT * 2 * outer and outer <= WIDE * shank


def _through(cylinder: Shape, ring_points: np.ndarray, ring: Shape) -> np.ndarray | None:
    """The cylinder's axis if it runs through the ring's hole, else None."""
    if cylinder.axis is None or cylinder.shank <= 0:
        return None
    axis = cylinder.axis
    rel = ring_points - cylinder.centre
    t = rel @ axis
    radial = np.linalg.norm(rel - np.outer(t, axis), axis=1)
    centre_rel = ring.centre - cylinder.centre
    centre_off = np.linalg.norm(centre_rel - (centre_rel @ axis) * axis)
    if centre_off > 0.5 * cylinder.shank or radial.min() < 0.7 * cylinder.shank:
        return None
    return axis


def _nut_leaves(
    cylinder: Shape, cylinder_points: np.ndarray, nut_centre: np.ndarray, axis: np.ndarray
) -> np.ndarray:
    """The sense along `axis` (the cylinder's) in which a nut comes off its cylinder.

    A nut cannot pass a bolt's head, so on a cylinder with one head it leaves towards the
    other end, however far along the shank it sits: a nut near the head of a long bolt
    is nearer the head than the tip, and the nearer end would send it into the head. Only
    a cylinder with no head, or one at each end, leaves the nearer end to decide."""
    if cylinder.heads == 1 and cylinder.axis is not None:
        return -cylinder.head * float(np.sign(cylinder.axis @ axis)) * axis
    t = (cylinder_points - nut_centre) @ axis
    return axis if abs(t.max()) < abs(t.min()) else -axis


def _threads(
    bodies: dict[str, Body],
    found: dict[str, Fastener],
    shapes: dict[str, Shape],
    samples: dict[str, np.ndarray],
    touching: dict[str, set[str]],
    rings_on: dict[str, tuple[str, np.ndarray, Helix | None]],
    directions: DirectionSet,
) -> tuple[Thread, ...]:
    """Nuts on their cylinders; screws with no nut in the part their tip is driven into."""
    threads: list[Thread] = []
    with_nut: set[str] = set()
    for name, (cylinder, axis, helix) in rings_on.items():
        if name not in found or found[name].kind != "nut":
            continue
        away = _nut_leaves(shapes[cylinder], samples[cylinder], shapes[name].centre, axis)
        why = "a nut around it" + (f"; {helix}" if helix is not None else "")
        threads.append(Thread(name, cylinder, _direction_name(away, directions), why, helix))
        with_nut.add(cylinder)
    for name, body in bodies.items():
        shape = shapes[name]
        if found.get(name) is None or found[name].kind not in {"bolt", "screw"}:
            continue
        if name in with_nut or shape.axis is None or not shape.head:
            continue
        tip = shape.centre - shape.head * shape.axis * shape.length / 2
        best, gap = None, 0.25 * shape.length
        for other in sorted(touching.get(name, ())):
            if found.get(other) is not None and found[other].kind in {"nut", "washer"}:
                continue
            distance = float(np.min(np.linalg.norm(samples[other] - tip, axis=1)))
            if distance < gap:
                best, gap = other, distance
        if best is not None:
            out = shape.head * shape.axis  # a screw leaves towards its head
            helix = thread_helix(body, bodies[best], shape.centre, shape.axis, shape.shank)
            why = "its tip is in this part" + (f"; {helix}" if helix is not None else "")
            threads.append(Thread(name, best, _direction_name(out, directions), why, helix))
    return tuple(threads)


def _round_axis(body: Body) -> np.ndarray | None:
    """The axis of a body of revolution: the principal axis whose moment of inertia differs
    from the two others, which agree within `ROUND` (None when no two agree, or all do)."""
    moments = np.abs(np.asarray(body.mesh.principal_inertia_components, dtype=float))
    vectors = np.asarray(body.mesh.principal_inertia_vectors, dtype=float)
    found = []
    for odd in range(3):
        a, b = (moments[k] for k in range(3) if k != odd)
        if max(a, b) > 0 and abs(a - b) <= ROUND * max(a, b):
            found.append(vectors[odd] / np.linalg.norm(vectors[odd]))
    return found[0] if len(found) == 1 else None


def _axis_point(points: np.ndarray, normals: np.ndarray, axis: np.ndarray) -> np.ndarray | None:
    """The point nearest, in least squares, to the lines along the faces' `normals` (taken
    across `axis`) through `points`: on a surface of revolution they all cross its axis."""
    across = np.eye(3) - np.outer(axis, axis)
    flat = normals @ across
    length = np.linalg.norm(flat, axis=1)
    keep = length > 0.95  # faces along the axis: their normals cross it
    if keep.sum() < 50:
        return None
    n = flat[keep] / length[keep][:, None]
    projectors = across[None, :, :] - n[:, :, None] * n[:, None, :]
    matrix = projectors.sum(axis=0) + np.outer(axis, axis)  # pins the point's height
    vector = np.einsum("kij,kj->i", projectors, points[keep])
    return np.linalg.solve(matrix, vector)


def _screw_on(first: Body, second: Body, directions: DirectionSet) -> Thread | None:
    """A part screwed on another with no fastener between them (a bulb in its socket, a
    retaining ring in a housing's mouth), as a `Thread`; None when the pair is none.

    The two are bodies of revolution about one axis (`_round_axis`, `COAXIAL`). Along it, a
    stretch of the inner part's outward faces reaches past the other's bore by at most
    `SCREW_DEPTH` of the bore's radius: the threads' interference, the crest of one drawn
    in the root of the other. Past that band, taken as the thread's play, the inner part can
    leave along exactly one sense of the axis: the other encloses its end (a cap over a
    neck, a socket around a base) or holds it against a shoulder. A plain shaft through a
    bore (a press fit) leaves both ways and is none. The part that turns is the smaller.
    """
    axes = [_round_axis(first), _round_axis(second)]
    if axes[0] is not None and axes[1] is not None:
        if abs(float(axes[0] @ axes[1])) < PARALLEL:
            return None
        chosen = axes[0] if first.mesh.is_watertight or not second.mesh.is_watertight else axes[1]
        axis = chosen * (1.0 if float(chosen @ axes[0]) > 0 else -1.0)
    elif axes[0] is not None or axes[1] is not None:
        # A body as long as it is wide (length about 1.7 radii) has three equal moments
        # and no axis of its own: the other's serves, and the normals' lines must cross it.
        axis = axes[0] if axes[0] is not None else axes[1]
    else:
        return None
    data = []
    for k, body in enumerate((first, second)):
        points, faces = sample_surface(body.mesh, _HELIX_SAMPLES, 7 + k)
        points = np.asarray(points, dtype=float)
        normals = np.asarray(body.mesh.face_normals, dtype=float)[faces]
        data.append((points, normals, _axis_point(points, normals, axis)))
    if data[0][2] is None or data[1][2] is None:
        return None
    centre = data[0][2] if first.mesh.is_watertight else data[1][2]
    offset = (data[0][2] - data[1][2]) @ (np.eye(3) - np.outer(axis, axis))
    t_all = np.concatenate([(p - centre) @ axis for p, _, _ in data])
    edges = np.linspace(float(t_all.min()), float(t_all.max()), 101)
    best = None
    for inner, outer in ((0, 1), (1, 0)):
        band = _band(data[inner], data[outer], centre, axis, edges)
        if band is not None and (best is None or band[0].sum() > best[2][0].sum()):
            best = (inner, outer, band)
    if best is None:
        return None
    inner, outer, (engaged, bore, depth) = best
    if float(np.linalg.norm(offset)) > COAXIAL * bore:
        return None
    play = 1.1 * depth  # the thread's own interference, with a margin, is no obstacle
    senses = [
        s for s in (1, -1) if _leaves(data[inner][0], data[outer][0], centre, axis, edges, s, play)
    ]
    if len(senses) != 1:
        return None
    bodies = (first, second)
    low, high = edges[:-1][engaged].min(), edges[1:][engaged].max()
    helix = None
    for points, normals, _ in (data[inner], data[outer]):
        t = (points - centre) @ axis
        stretch = (t >= low) & (t <= high)
        helix = helix or helix_of(
            points[stretch], normals[stretch], centre, axis, (1 + SCREW_DEPTH) * bore + depth
        )
    size = [float(np.linalg.norm(b.mesh.extents)) for b in bodies]
    turning = inner if size[inner] <= size[outer] else outer
    away = senses[0] * axis * (1.0 if turning == inner else -1.0)
    how = "in" if turning == inner else "on"
    why = (
        f"screwed {how} it: coaxial, the inner part's outer face {depth:.3g} past the "
        f"other's bore (radius {bore:.3g}) over {high - low:.3g} along the axis, no head, "
        "nut or washer; past that band it leaves one way only"
        + (f"; {helix}" if helix is not None else "")
    )
    return Thread(
        bodies[turning].name,
        bodies[1 - turning].name,
        _direction_name(away, directions),
        why,
        helix,
    )


def _radial(points: np.ndarray, centre: np.ndarray, axis: np.ndarray):
    rel = points - centre
    t = rel @ axis
    across = rel - np.outer(t, axis)
    return t, np.linalg.norm(across, axis=1), across


def _band(inner, outer, centre, axis, edges):
    """The bins of `edges` (along the axis) where the inner part's outward faces reach past
    the outer part's inward faces by at most `SCREW_DEPTH` of the latter's radius: a mask,
    the bore's median radius and the deepest interference; None when there is no such band
    of two bins or more."""
    rows = []
    for (points, normals, _), facing, reduce, start in (
        (inner, 1.0, np.fmax, -np.inf),  # the inner part's widest outward face per bin
        (outer, -1.0, np.fmin, np.inf),  # the outer part's narrowest inward face
    ):
        t, radius, across = _radial(points, centre, axis)
        side = np.einsum("ij,ij->i", normals, across) * facing > 0.3 * radius
        bins = np.clip(np.searchsorted(edges, t[side]) - 1, 0, len(edges) - 2)
        reach = np.full(len(edges) - 1, start)
        reduce.at(reach, bins, radius[side])
        rows.append(reach)
    crest, bore = rows
    with np.errstate(invalid="ignore"):
        engaged = (bore < crest) & (bore >= (1 - SCREW_DEPTH) * crest)
    if engaged.sum() < 2:
        return None
    return engaged, float(np.median(bore[engaged])), float(np.max((crest - bore)[engaged]))


def _leaves(inner, outer, centre, axis, edges, sense, play):
    """Whether the inner body's samples `inner` can leave along `sense` times `axis` past
    `outer`'s, with `play` of radial interference allowed (the thread's): no bin ahead of
    any of its material holds material of the other nearer the axis than that, less the
    play. Radii per bin: the inner's widest, the outer's narrowest."""
    count = len(edges) - 1
    widest = np.full(count, -np.inf)
    narrowest = np.full(count, np.inf)
    for points, row, reduce in ((inner, widest, np.maximum), (outer, narrowest, np.minimum)):
        t, radius, _ = _radial(points, centre, axis)
        bins = np.clip(np.searchsorted(edges, t) - 1, 0, count - 1)
        reduce.at(row, bins, radius)
    if sense < 0:
        widest, narrowest = widest[::-1], narrowest[::-1]
    behind = np.maximum.accumulate(np.r_[-np.inf, widest[:-1]])
    return not bool(np.any(narrowest < behind - play))


def apply_fasteners(
    document: dict[str, Any], recognition: Recognition, mode: FastenerMode
) -> dict[str, Any]:
    """The native document with the recognised fasteners made what they are (`mode`)."""
    if mode not in FASTENER_MODES:
        raise InputError(
            None,
            None,
            f"expected one of {', '.join(FASTENER_MODES)}, got {excerpt(mode)}",
            parameter="fasteners",
        )
    if mode == "off" or not (recognition.fasteners or recognition.threads):
        return document
    out = dict(document)
    attachments = list(out.get("attachments", []))
    fastened = {f.part for f in recognition.fasteners}
    # A part screwed on another with no fastener (`_screw_on`) stays a part in every mode:
    # `attach` drops fasteners, and neither of the pair is one.
    threads = [
        t for t in recognition.threads if mode == "keep" or not {t.turning, t.partner} & fastened
    ]
    for t in threads:
        if mode == "attach" and t.axis is not None and _engaged(out, t.turning, t.partner):
            out = _free_unscrew(out, t.turning, t.partner, t.axis)
    if mode == "attach":
        attachments += [_thread_entry(t) for t in threads]
    if mode == "keep":
        for t in recognition.threads:
            if t.axis is not None and (t.helix is not None or _engaged(out, t.turning, t.partner)):
                out = _free_unscrew(out, t.turning, t.partner, t.axis)
            attachments.append(_thread_entry(t))
        for f in recognition.fasteners:
            if f.kind == "rivet":
                held = _touching(out, f.part)
                if held:
                    attachments.append({"parts": [f.part, *held], "kind": "rivet", "name": f.part})
        out["attachments"] = attachments
        return out
    return _attach(out, recognition, attachments)


def _thread_entry(thread: Thread) -> dict[str, Any]:
    entry: dict[str, Any] = {"parts": [thread.turning, thread.partner], "kind": "thread"}
    if thread.axis is not None:
        entry["axis"] = thread.axis
    entry["name"] = f"{thread.turning} on {thread.partner}"
    return entry


def _engaged(document: dict[str, Any], turning: str, partner: str) -> bool:
    """Whether the contact of a thread's two parts is an overlap (it has a depth): a nut
    whose bore is modelled at the thread's minor diameter on a shank of the major one, the
    way CAD libraries draw a thread without its flanks. The overlap is where the threads
    engage, and it blocks the nut along the axis as a modelled thread's flanks do."""
    for contact in document.get("contacts", []):
        if isinstance(contact, dict) and set(contact["parts"]) == {turning, partner}:
            return "depth" in contact
    return False


def _free_unscrew(
    document: dict[str, Any], turning: str, partner: str, axis: str
) -> dict[str, Any]:
    """`document` with `turning` free to leave `partner` along `axis`: the flanks of a
    modelled thread, or the overlap of a bore drawn at the minor diameter on its shank
    (`_engaged`), block every translation along its axis, which the unscrew's helical
    motion is not (module docstring). Only that pair and that sense change."""
    from hyperarc.model.directions import make_direction_set

    directions = make_direction_set(document.get("directions") or {})
    names = directions.names
    back = names[directions.opposite[names.index(axis)]]
    out = dict(document)
    contacts = []
    for contact in document.get("contacts", []):
        pair = contact["parts"] if isinstance(contact, dict) else contact
        if set(pair) == {turning, partner} and isinstance(contact, dict) and "free" in contact:
            leaves = axis if pair[0] == turning else back
            if leaves not in contact["free"]:
                contact = {**contact, "free": [*contact["free"], leaves]}
        contacts.append(contact)
    out["contacts"] = contacts
    blocking = {d: dict(rows) for d, rows in document.get("blocking", {}).items()}
    # Only one of each opposite pair is listed: turning hits partner along axis, or
    # partner hits turning along the opposite direction.
    for direction, moving, hit in ((axis, turning, partner), (back, partner, turning)):
        if hit in blocking.get(direction, {}).get(moving, []):
            blocking[direction][moving] = [h for h in blocking[direction][moving] if h != hit]
    out["blocking"] = blocking
    return out


_MAIN_KIND = ("bolt", "screw", "rivet", "pin", "nut", "washer")
_DROPPED = frozenset({"bolt", "screw", "rivet", "pin", "nut", "washer"})


def _touching(document: dict[str, Any], part: str) -> list[str]:
    out: list[str] = []
    for c in document.get("contacts", []):
        pair = c["parts"] if isinstance(c, dict) else c
        if part in pair:
            other = pair[1] if pair[0] == part else pair[0]
            if other not in out:
                out.append(other)
    return out


def _attach(
    document: dict[str, Any], recognition: Recognition, attachments: list[dict[str, Any]]
) -> dict[str, Any]:
    """Each cluster of touching fasteners (balls stay parts) becomes one attachment."""
    dropped = {f.part for f in recognition.fasteners if f.kind in _DROPPED}
    clusters: list[list[str]] = []
    seen: set[str] = set()
    for f in recognition.fasteners:
        if f.part not in dropped or f.part in seen:
            continue
        cluster, todo = [], [f.part]
        while todo:
            part = todo.pop()
            if part in seen:
                continue
            seen.add(part)
            cluster.append(part)
            todo.extend(p for p in _touching(document, part) if p in dropped)
        clusters.append(sorted(cluster, key=document["parts"].index))
    for cluster in clusters:
        joined = [
            p
            for p in document["parts"]
            if p not in dropped and any(p in _touching(document, m) for m in cluster)
        ]
        kinds = [recognition.kind(m) for m in cluster]
        kind = next(k for k in _MAIN_KIND if k in kinds)
        if len(joined) >= 2:
            entry: dict[str, Any] = {"parts": joined, "kind": kind, "name": "+".join(cluster)}
            if kind == "washer":
                # Washers alone (on a shaft, no bolt or nut among them): the native file has
                # no default for the kind, and they come away when their parts part.
                entry["releasable"] = True
            attachments.append(entry)
    out = dict(document)
    out["parts"] = [p for p in document["parts"] if p not in dropped]
    out["contacts"] = [
        c
        for c in document.get("contacts", [])
        if not set(c["parts"] if isinstance(c, dict) else c) & dropped
    ]
    out["blocking"] = {
        d: {
            m: [h for h in hits if h not in dropped] for m, hits in rows.items() if m not in dropped
        }
        for d, rows in document.get("blocking", {}).items()
    }
    out["attachments"] = [a for a in attachments if not set(a["parts"]) & dropped]
    if len(out["parts"]) < 2:
        raise InputError(
            None,
            None,
            "leaves fewer than two parts once fasteners are attachments",
            parameter="fasteners",
        )
    return out


# --------------------------------------------------------------------------- gravity, groups
#: A clear up direction: this share of the face contacts lie across one axis...
UP_SHARE = 0.6
#: ...and at least this many times as many as across any other axis.
UP_LEAD = 2.0


def up_axis(document: dict[str, Any], bodies: Sequence[Body]) -> tuple[str | None, str]:
    """The gravity direction the model makes clear, and why (None: no clear one).

    A face contact blocks exactly one axis direction of its first part (its free list holds
    the other five). When most of them lie across one axis, parts rest on each other along
    it: that axis is vertical. Gravity points along it towards the side where the largest
    body (by volume) lies, which is the bottom of a product built on a base plate.
    """
    counts = {"x": 0, "y": 0, "z": 0}
    faces = 0
    axes = {"+x", "-x", "+y", "-y", "+z", "-z"}
    for c in document.get("contacts", []):
        if not isinstance(c, dict) or c.get("free") is None:
            continue
        free = set(c["free"]) & axes
        if len(free) == 5:
            blocked = (axes - free).pop()
            counts[blocked[1]] += 1
            faces += 1
    if not faces:
        return None, "no face contacts"
    ranked = sorted(counts.items(), key=lambda kv: -kv[1])
    (axis, top), (_, second) = ranked[0], ranked[1]
    if top < UP_SHARE * faces or top < UP_LEAD * second:
        return None, f"face contacts across x, y, z: {counts['x']}, {counts['y']}, {counts['z']}"
    k = "xyz".index(axis)
    largest = max(bodies, key=lambda b: abs(float(b.mesh.volume)) if b.mesh.is_volume else 0.0)
    lo = min(float(b.mesh.bounds[0][k]) for b in bodies)
    hi = max(float(b.mesh.bounds[1][k]) for b in bodies)
    below = float(largest.mesh.center_mass[k]) <= (lo + hi) / 2
    direction = ("-" if below else "+") + axis
    why = (
        f"{top} of {faces} face contacts lie across {axis}; the largest part, {largest.name}, "
        f"is on the {direction} side"
    )
    return direction, why


def trapped_groups(assembly: Any, source: str | None = None) -> dict[str, list[str]]:
    """Parts trapped inside others (balls between bearing rings), as groups.

    A part is trapped when it is blocked along every direction and the parts it touches
    and hits form, with it, a subassembly that has no feasible split (`andor.expand`).
    Trapped sets that share a part are one group, whatever their order: each set's parts
    stay together, so two sets with a common part stay together too, even when their union
    alone would have a split (the bearing's balls around a declared pair: a ball rolls out
    where its declared neighbour is missing) — that is no reason to leave a part loose. A
    set with a part that a permanent attachment holds (a set rivet between its plates) is
    none: the attachment already says the parts stay together. A group the assembly has already (a
    declared ``--group``) is kept as the user gave it: it is neither trapped nor taken into a
    trapped set, which are formed from the other parts only. A name is ``trapped_K`` with the
    first K no part or group of `assembly` takes.

    A group that would hold every part of the product is not made, with a `CadWarning`:
    merged, the product would be one part and plan with no operation, a plan of a product
    that was never taken apart (a whole-assembly mesh overlapping every part, parts all
    exported at one origin). Left as derived, the model says it has no plan. `source` (the
    file) begins that warning.

    Parameters
    ----------
    assembly : Assembly
        The derived product.
    source : str, optional
        The file, for the warning.

    Returns
    -------
    dict of str to list of str
        Group name to its parts.

    Examples
    --------
    A ball held between two rings, the outer one on a base:

    >>> from hyperarc.readwrite import assembly_from_document
    >>> held = [{"parts": ["ball", ring], "free": []} for ring in ("outer", "inner")]
    >>> bearing = {"parts": ["base", "outer", "ball", "inner"],
    ...            "contacts": [["outer", "base"], *held]}
    >>> trapped_groups(assembly_from_document(bearing))
    {'trapped_1': ['outer', 'ball', 'inner']}
    """
    import warnings

    from hyperarc.andor.generate import Expander
    from hyperarc.model.assembly import bits

    candidates: list[int] = []
    nd = len(assembly.directions)
    riveted = 0  # parts a permanent attachment holds: they stay together anyway
    for p, joined in enumerate(assembly.permanent_neighbours):
        if joined:
            riveted |= 1 << p
    declared = 0  # groups the assembly has already: kept whole, never absorbed
    for group in assembly.groups:
        declared |= 1 << assembly.part_index[group.name]
    for p in range(assembly.n_parts):
        if declared >> p & 1 or any(assembly.hits[d][p] == 0 for d in range(nd)):
            continue
        near = 0
        for d in range(nd):
            near |= assembly.hits[d][p]
        near &= assembly.contact_neighbours[p] & ~declared
        mask = near | 1 << p
        if near and not mask & riveted:
            candidates.append(mask)
    # The feasible splits of every candidate at once, as `generate` finds them (exactly: no
    # naming of each split as `explain_node` does, no cap on the candidates examined).
    split = Expander(assembly)(candidates).owner if candidates else ()
    has_split = set(int(k) for k in split)
    found = [m for k, m in enumerate(candidates) if k not in has_split]
    merged = _joined(found)
    if assembly.product in merged:
        merged.remove(assembly.product)
        where = f"{source}: " if source else ""
        warnings.warn(
            f"{where}every part ({assembly.n_parts}) is trapped together: not merged into one "
            "part (it would plan with no operation); the model as derived has no plan",
            CadWarning,
            stacklevel=2,
        )
    groups: dict[str, list[str]] = {}
    k = 0
    for mask in merged:
        k += 1
        while f"trapped_{k}" in assembly.part_index:
            k += 1
        groups[f"trapped_{k}"] = [assembly.parts[i] for i in bits(mask)]
    return groups


def _joined(masks: Sequence[int]) -> list[int]:
    """The unions of `masks` that share a bit, transitively (a set overlapping two unions
    joins them), ordered by their lowest bit."""
    joined: list[int] = []
    for mask in masks:
        touching = [m for m in joined if m & mask]
        for m in touching:
            mask |= m
        joined = [m for m in joined if not m & mask]
        joined.append(mask)
    # ordered by each union's lowest part, so the names do not depend on the merge order
    return sorted(joined, key=lambda m: m & -m)


@dataclass(frozen=True)
class FastenedImport:
    """What an import adds to the derived model: fasteners, groups and gravity.

    `document` is the native document to write; `recognition` what was found; `groups` the
    declared and the trapped (`trapped`) groups; `gravity` the direction written (None: the
    model has no clear up direction, `gravity_reason` says why).

    Parameters
    ----------
    document : dict
        The native document to write.
    recognition : Recognition
        The fasteners and threads found.
    mode : str
        What was done with them (one of `FASTENER_MODES`).
    groups : dict of str to list of str
        The declared and trapped groups.
    trapped : tuple of str
        The names of the trapped groups.
    gravity : str or None
        The gravity direction written.
    gravity_reason : str
        Why it was (or was not) set.

    Examples
    --------
    A cover on a base with a bolt on top, as three meshes:

    >>> import pathlib, tempfile, trimesh
    >>> from hyperarc.cad import import_cad
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> _ = trimesh.creation.box(extents=(4, 4, 1)).export(folder / "base.stl")
    >>> _ = trimesh.creation.box(extents=(4, 4, 1)).apply_translation((0, 0, 1)).export(
    ...     folder / "cover.stl")
    >>> bolt = trimesh.creation.cylinder(radius=0.3, height=1, sections=16)
    >>> _ = bolt.apply_translation((1.5, 1.5, 2.0)).export(folder / "bolt_1.stl")
    >>> model = import_cad(folder, use_cache=False)
    >>> model.parts
    ('base', 'bolt_1', 'cover')
    >>> done = fasten_cad(str(folder), model)
    >>> done.recognition.fasteners[0].kind, done.mode, done.trapped, done.gravity
    ('bolt', 'keep', (), '-z')
    """

    document: dict[str, Any]
    recognition: Recognition
    mode: str
    groups: dict[str, list[str]]
    trapped: tuple[str, ...]
    gravity: str | None
    gravity_reason: str


def _first_operation_exists(assembly: Any) -> bool:
    """Whether the product has a feasible split at all (its AND/OR graph's root is no dead
    end): the check that an inferred gravity leaves something to plan. Asked of the
    expander, as `generate` finds splits and as `trapped_groups` asks: a yes or no, exact
    for any number of parts (`explain_node` names each candidate, and past 2^14 of them
    examines single parts only)."""
    from hyperarc.andor.generate import Expander

    return len(Expander(assembly)([assembly.product]).owner) > 0


def fasten_import(
    bodies: Sequence[Body],
    document: dict[str, Any],
    *,
    size: float,
    fasteners: FastenerMode = "keep",
    groups: dict[str, list[str]] | None = None,
    source: str | None = None,
) -> FastenedImport:
    """Recognise fasteners, add groups and gravity to a derived native `document`.

    `bodies` are the model's bodies (named as its parts), `size` its diagonal; `groups`
    maps group names to part names or globs (``--group``).

    Parameters
    ----------
    bodies : sequence of Body
        The model's bodies.
    document : dict
        The derived native document (`CadModel.document`).
    size : float
        The model's diagonal (`CadModel.size`).
    fasteners : str, optional
        ``keep`` (parts, recognised), ``attach`` (made attachments) or ``off``.
    groups : dict of str to list of str, optional
        Declared groups: name to part names or globs.
    source : str, optional
        The file, for messages.

    Returns
    -------
    FastenedImport
        The document with fasteners, groups and gravity.

    Raises
    ------
    InputError
        `fasteners` is no mode, or a group is bad.

    Examples
    --------
    >>> import pathlib, tempfile, trimesh
    >>> from hyperarc.cad import import_cad
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> _ = trimesh.creation.box(extents=(4, 4, 1)).export(folder / "base.stl")
    >>> _ = trimesh.creation.box(extents=(4, 4, 1)).apply_translation((0, 0, 1)).export(
    ...     folder / "cover.stl")
    >>> bolt = trimesh.creation.cylinder(radius=0.3, height=1, sections=16)
    >>> _ = bolt.apply_translation((1.5, 1.5, 2.0)).export(folder / "bolt_1.stl")
    >>> model = import_cad(folder, use_cache=False)
    >>> model.parts
    ('base', 'bolt_1', 'cover')
    >>> from hyperarc.cad.model import model_bodies
    >>> done = fasten_import(model_bodies(folder, model), model.document(), size=model.size,
    ...                      fasteners="attach")
    >>> done.document["parts"], done.gravity  # the bolt is no part to plan any more
    (['base', 'cover'], '-z')
    """
    from hyperarc.model.directions import make_direction_set
    from hyperarc.readwrite import assembly_from_document

    if fasteners not in FASTENER_MODES:
        raise InputError(
            None,
            None,
            f"expected one of {', '.join(FASTENER_MODES)}, got {excerpt(fasteners)}",
            parameter="fasteners",
        )
    kept = set(document["parts"])
    bodies = [b for b in bodies if b.name in kept]
    pairs = [tuple(c["parts"] if isinstance(c, dict) else c) for c in document.get("contacts", [])]
    directions = make_direction_set(document.get("directions") or {}, source=source)
    overlapping = {
        (c["parts"][0], c["parts"][1]): tuple(c.get("free") or ())
        for c in document.get("contacts", [])
        if isinstance(c, dict) and "depth" in c
    }
    recognition = (
        Recognition((), ())
        if fasteners == "off"
        else recognise(bodies, pairs, directions, size, overlapping)  # type: ignore[arg-type]
    )
    out = dict(apply_fasteners(document, recognition, fasteners))
    declared = dict(groups or {})
    if declared:
        _check_declared(declared, out["parts"])
        out["groups"] = declared
    # Trapped is a matter of geometry: found before gravity is set, so that a subassembly
    # gravity cannot hold (the shear mold's parts resting on pins) is never taken for parts
    # that cannot move.
    assembly = assembly_from_document(out, source=source)
    trapped = trapped_groups(assembly, source)
    if trapped:
        # Trapped sets leave declared groups out (`trapped_groups`): both are written.
        out["groups"] = {**declared, **trapped}
        assembly = assembly_from_document(out, source=source)  # the file reads back
    gravity, why = up_axis(out, bodies) if bodies else (None, "no bodies")
    if gravity is not None:
        standing = {**out, "stability": "gravity", "gravity": gravity}
        # reading it is also the check that the file with gravity reads back
        if not _first_operation_exists(
            assembly_from_document(standing, source=source)
        ) and _first_operation_exists(assembly):
            why = (
                f"{why}; not set: under gravity {gravity} no first operation leaves both "
                "sides standing, while without it the product comes apart"
            )
            gravity = None
        else:
            out = standing
    return FastenedImport(
        out, recognition, fasteners, out.get("groups", {}), tuple(trapped), gravity, why
    )


def _check_declared(declared: dict[str, list[str]], parts: Sequence[str]) -> None:
    """The declared groups are the caller's (``--group``): a bad one is refused naming that
    parameter, not the file the import writes (where the reader would name its key)."""
    from hyperarc.model.groups import resolve_groups
    from hyperarc.model.names import part_name_problem

    for name in declared:
        problem = part_name_problem(name)
        if problem is not None:
            raise InputError(None, None, f"group {name!r}: {problem}", parameter="groups")
    resolve_groups(declared, parts)  # ParameterError("groups", ...): no match, overlaps


def fasten_cad(
    path: str,
    model: Any,
    *,
    fasteners: FastenerMode = "keep",
    groups: dict[str, list[str]] | None = None,
) -> FastenedImport:
    """`fasten_import` for an imported `model` (`hyperarc.cad.import_cad`) of the CAD file
    `path`, on the bodies it was derived from (`hyperarc.cad.model.model_bodies`: the
    import's own, or cached beside the model, else read again with the import's split).

    Parameters
    ----------
    path : str
        The CAD file or folder.
    model : CadModel
        Its imported model.
    fasteners : str, optional
        ``keep``, ``attach`` or ``off`` (as `fasten_import`).
    groups : dict of str to list of str, optional
        Declared groups.

    Returns
    -------
    FastenedImport
        The document with fasteners, groups and gravity.

    Examples
    --------
    >>> import pathlib, tempfile, trimesh
    >>> from hyperarc.cad import import_cad
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> _ = trimesh.creation.box(extents=(4, 4, 1)).export(folder / "base.stl")
    >>> _ = trimesh.creation.box(extents=(4, 4, 1)).apply_translation((0, 0, 1)).export(
    ...     folder / "cover.stl")
    >>> bolt = trimesh.creation.cylinder(radius=0.3, height=1, sections=16)
    >>> _ = bolt.apply_translation((1.5, 1.5, 2.0)).export(folder / "bolt_1.stl")
    >>> model = import_cad(folder, use_cache=False)
    >>> model.parts
    ('base', 'bolt_1', 'cover')
    >>> done = fasten_cad(str(folder), model, groups={"lid": ["cover", "bolt_*"]})
    >>> done.groups, done.recognition.comments()[1]
    ({'lid': ['cover', 'bolt_*']}, "#   bolt_1: bolt, name 'bolt_1'")
    """
    from hyperarc.cad.model import model_bodies

    bodies = model_bodies(path, model)
    return fasten_import(
        bodies,
        model.document(),
        size=model.size,
        fasteners=fasteners,
        groups=groups,
        source=str(path),
    )


def imported_assembly(
    path: str | Path,
    model: Any,
    *,
    fasteners: FastenerMode = "keep",
    groups: dict[str, list[str]] | None = None,
) -> Any:
    """The `Assembly` that ``hyperarc import`` writes for the imported `model` of `path`:
    the derived model with its fasteners (`fasteners`, default keep), trapped and declared
    `groups` and gravity when the model has a clear up direction (`fasten_cad`). Planning a
    CAD file directly (``hyperarc best FILE.stp``, `hyperarc.load_assembly`) plans this, so a
    CAD file and the native file imported from it give the same plans; the bare derived
    model, without any of these, is `CadModel.assembly()`. For a model in the user's cache
    the document is cached beside it (`cache.fastened_path`): planning the file again
    reads no meshes.

    Parameters
    ----------
    path : str or Path
        The CAD file or folder.
    model : CadModel
        Its imported model.
    fasteners : str, optional
        ``keep``, ``attach`` or ``off`` (as `fasten_import`).
    groups : dict of str to list of str, optional
        Declared groups.

    Returns
    -------
    Assembly
        The product ``hyperarc import`` writes.

    Examples
    --------
    >>> import pathlib, tempfile, trimesh
    >>> from hyperarc.cad import import_cad
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> _ = trimesh.creation.box(extents=(4, 4, 1)).export(folder / "base.stl")
    >>> _ = trimesh.creation.box(extents=(4, 4, 1)).apply_translation((0, 0, 1)).export(
    ...     folder / "cover.stl")
    >>> bolt = trimesh.creation.cylinder(radius=0.3, height=1, sections=16)
    >>> _ = bolt.apply_translation((1.5, 1.5, 2.0)).export(folder / "bolt_1.stl")
    >>> model = import_cad(folder, use_cache=False)
    >>> model.parts
    ('base', 'bolt_1', 'cover')
    >>> imported_assembly(folder, model).parts
    ('base', 'bolt_1', 'cover')
    >>> imported_assembly(folder, model, fasteners="attach").parts
    ('base', 'cover')
    """
    from hyperarc.cad.cache import damaged, fastened_path, read_fastened, write_fastened
    from hyperarc.cad.model import in_user_cache
    from hyperarc.readwrite import assembly_from_document

    target = (
        fastened_path(Path(path), model.options.key(), fasteners, groups)
        if in_user_cache(model)
        else None
    )
    document = read_fastened(target) if target is not None else None
    if document is not None:
        try:
            return assembly_from_document(document, source=str(path))
        except InputError as exc:
            damaged(f"{target}: not a native document ({exc.message})")
    done = fasten_cad(str(path), model, fasteners=fasteners, groups=groups)
    if target is not None:
        write_fastened(target, done.document)
    return assembly_from_document(done.document, source=str(path))


def parse_group(text: str) -> tuple[str, list[str]]:
    """``NAME=PART,PART,...`` (globs allowed) as a name and its patterns.

    Parameters
    ----------
    text : str
        One ``--group`` value.

    Returns
    -------
    name : str
        The group's name.
    patterns : list of str
        Its members' names or globs.

    Raises
    ------
    InputError
        The text is not ``NAME=PART,...``.

    Examples
    --------
    >>> parse_group("bearing=ring_*,ball_*")
    ('bearing', ['ring_*', 'ball_*'])
    """
    name, sep, members = text.partition("=")
    patterns = [m.strip() for m in members.split(",") if m.strip()]
    if not sep or not name.strip() or not patterns:
        raise InputError(
            None, None, f"expected NAME=PART,PART,... got {text!r}", parameter="groups"
        )
    return name.strip(), patterns


# The recognition's steps (`shape_of`, `recognise`, `helix_of`, `thread_helix`, `up_axis`,
# `apply_fasteners`, `Shape`) are called by `fasten_import` alone: importable by the
# module's tests, not offered to users.
__all__ = [
    "BALL_SIZE",
    "BALL_SPREAD",
    "BARE",
    "BARE_REACH",
    "BORE_REACH",
    "BORE_SECTORS",
    "ELONGATED",
    "FASTENER_KINDS",
    "FASTENER_MODES",
    "HEAD_RATIO",
    "HEAD_SHARE",
    "HELIX_SHARE",
    "HEX_RIM",
    "KIND_WORDS",
    "PARALLEL",
    "PIN_SLENDER",
    "PITCH_RANGE",
    "ROUND",
    "ROUND_RIM",
    "SQUAT",
    "STRAIGHT",
    "TAIL",
    "THREAD_DEPTH",
    "UP_LEAD",
    "UP_SHARE",
    "WIDE",
    "FastenedImport",
    "Fastener",
    "FastenerMode",
    "Helix",
    "Recognition",
    "Thread",
    "fasten_cad",
    "fasten_import",
    "imported_assembly",
    "kind_from_name",
    "parse_group",
    "trapped_groups",
]
