"""Two-dimensional peg insertion as a configuration map (seed section V, Figs. 8 and 9).

Model
-----
* Geometry (seed Fig. 8). A rectangular peg of width ``w`` above a flat surface ``z = 0`` with a
  hole of width ``W > w``, depth ``D`` and optional 45-degree chamfers of size ``h`` on both edges.
  The workspace ends at two vertical walls. We work in configuration space: the peg is the point
  at the middle of its bottom face, and the obstacles grow by the peg's half-width (Lozano-Perez's
  configuration space). The C-space boundary is the polyline: left wall ``x = -L``, surface
  ``z = 0`` for ``|x| >= c + h``, chamfers down to ``(+-c, -h)``, hole walls ``x = +-c`` and bottom
  ``z = -D``, where ``c = (W - w) / 2`` is the clearance.
* Motion (seed: "a compliant move ... and directional uncertainty represented by the velocity
  cone"). The peg starts at height ``z0`` above position ``x0`` (the map's variable) and is
  commanded along the direction ``phi`` (angle from straight down, positive toward +x). The actual
  velocity direction lies anywhere in the cone ``[phi - delta, phi + delta]``; within one
  execution it is one fixed (unknown) direction ``v``.
* Contact: the generalized damper of Mason (1981, "Compliance and force control for computer
  controlled manipulators") as used by Lozano-Perez, Mason & Taylor (1984, "Automatic synthesis of
  fine-motion strategies for robots"): in free space the peg moves along ``v``; against a surface
  with inward normal ``n`` it sticks when ``-v`` lies inside the friction cone (half-angle
  ``atan(mu)`` about ``n``), otherwise it slides along the surface in the direction of ``v``'s
  tangential part; at the end of a surface it either leaves it (free flight again) or continues on
  the next one; it stops where it sticks, in a concave corner, or against a wall. The peg stops
  "inserted" when it comes to rest inside the hole (``|x| <= c``, below the surface), otherwise
  "missed-left" or "missed-right" by the side of the hole where it rests.
* The set of final positions from ``x0`` is the forward projection of the start point under the
  velocity cone (Erdmann 1986, "Using backprojections for fine motion planning", and LMT 1984). It
  is computed by simulating the cone's directions: a dense sample plus every critical direction
  (sight lines through the vertices of the C-space boundary from the start point and between
  vertices, and the directions where a surface's friction cone or tangent is crossed), each taken
  just on both sides. Between two neighbouring samples with the same contact sequence the final
  position varies continuously, so the run is one interval; a change of contact sequence starts a
  new interval.

The maps built on these executions are `hyperarc.manipulation.peg.maps`; the search for
insertion strategies is `hyperarc.manipulation.peg.plans`.
"""

from __future__ import annotations

import functools
import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from hyperarc.errors import ParameterError, check_number

INSERTED = "inserted"
MISSED_LEFT = "missed-left"
MISSED_RIGHT = "missed-right"
LABELS = (MISSED_LEFT, INSERTED, MISSED_RIGHT)

_EPS = 1e-12
WALL_TOP = 1e6
# The contact and bisection tolerances are absolute (1e-12, 1e-9): features below this size
# (clearance, hole wall below the chamfer, start height) fall inside them and a peg can
# miss every surface.
_MIN_FEATURE = 1e-6


@dataclass(frozen=True)
class PegSetup:
    """Peg, hole and workspace (lengths in one unit, the peg width by default 1).

    Parameters
    ----------
    peg_width : float, optional
        The peg's width ``w``.
    hole_width : float, optional
        The hole's width ``W > w``.
    hole_depth : float, optional
        The hole's depth ``D``.
    chamfer : float, optional
        The 45-degree chamfer ``h`` on both hole edges (0: none), below `hole_depth`.
    mu : float, optional
        The Coulomb friction coefficient of the peg on every surface.
    half_span : float, optional
        The walls stand at ``x = +-half_span`` (configuration space).

    Raises
    ------
    ParameterError
        The first invalid parameter (`problems` lists them all).

    Examples
    --------
    The default setup's C-space boundary (seed Fig. 8): the clearance ``c = (W - w) / 2``
    is 0.25, the chamfers reach out to ``+-(c + h)``:

    >>> setup = PegSetup()
    >>> setup.clearance, setup.boundary()[1:-1].tolist()[:4]
    (0.25, [[-3.0, 0.0], [-0.5, 0.0], [-0.25, -0.25], [-0.25, -1.0]])
    >>> PegSetup(hole_width=0.5)
    Traceback (most recent call last):
    ...
    hyperarc.errors.ParameterError: hole_width: the hole must be wider than the peg
    """

    peg_width: float = 1.0
    hole_width: float = 1.5
    hole_depth: float = 1.0
    chamfer: float = 0.25
    mu: float = 0.3
    half_span: float = 3.0  # the walls stand at x = +-half_span (configuration space)

    def __post_init__(self) -> None:
        for name in ("peg_width", "hole_width", "hole_depth", "chamfer", "mu", "half_span"):
            check_number(getattr(self, name), name)
        for name, message in self.problems()[:1]:
            raise ParameterError(name, message)

    @property
    def clearance(self) -> float:
        """c = (W - w) / 2: how far the peg's centre may stray from the hole's axis inside it."""
        return (self.hole_width - self.peg_width) / 2.0

    def problems(self) -> list[tuple[str, str]]:
        """(parameter, what is wrong) for every invalid parameter; empty when the setup is valid.

        The constructor raises `hyperarc.errors.ParameterError` for the first of them.
        """
        found = []
        if not self.peg_width > 0:
            found.append(("peg_width", "the peg width must be positive"))
        if not self.hole_width > self.peg_width:
            found.append(("hole_width", "the hole must be wider than the peg"))
        elif not self.clearance >= _MIN_FEATURE:
            found.append(
                ("hole_width", f"the hole must be at least {2 * _MIN_FEATURE:g} wider than the peg")
            )
        if not self.hole_depth > 0:
            found.append(("hole_depth", "the hole depth must be positive"))
        elif not self.hole_depth <= WALL_TOP:
            # the contact and bisection tolerances are absolute: a deeper hole loses the band
            # ends (at 1e15 the inner ends moved from +-0.2355 to +-0.25)
            found.append(("hole_depth", f"the hole depth must be at most {WALL_TOP:g}"))
        if not 0 <= self.chamfer < self.hole_depth:
            found.append(("chamfer", "the chamfer must be in [0, hole depth)"))
        elif not self.hole_depth - self.chamfer >= _MIN_FEATURE:
            found.append(
                ("chamfer", f"the chamfer must end at least {_MIN_FEATURE:g} above the hole bottom")
            )
        if not self.mu >= 0:
            found.append(("mu", "the friction coefficient must be >= 0"))
        if not self.half_span > self.clearance + self.chamfer:
            found.append(("half_span", "the workspace must be wider than the hole"))
        elif not self.half_span <= WALL_TOP:
            # the contact tolerances are absolute: far wider workspaces lose the band ends
            found.append(("half_span", f"the workspace half-width must be at most {WALL_TOP:g}"))
        return found

    def boundary(self) -> np.ndarray:
        """Vertices of the C-space boundary polyline, left wall top to right wall top."""
        c, h, d, span = self.clearance, self.chamfer, self.hole_depth, self.half_span
        pts = [(-span, WALL_TOP), (-span, 0.0), (-(c + h), 0.0), (-c, -h), (-c, -d)]
        pts += [(c, -d), (c, -h), (c + h, 0.0), (span, 0.0), (span, WALL_TOP)]
        out: list[tuple[float, float]] = []
        for p in pts:  # a zero chamfer makes two vertices coincide
            if not out or math.dist(out[-1], p) > 1e-12:
                out.append(p)
        return np.array(out)


@dataclass(frozen=True)
class CompliantMove:
    """One compliant move: commanded direction, velocity-cone half-angle, start height (radians).

    Parameters
    ----------
    direction : float, optional
        The commanded direction ``phi``, radians from straight down (positive towards +x).
    cone : float, optional
        The velocity cone's half-angle ``delta`` (the directional uncertainty, seed section V).
    start_height : float, optional
        The height ``z0`` above the surface the move starts from.

    Raises
    ------
    ParameterError
        The first invalid parameter (every direction of the cone must point downwards).

    Examples
    --------
    >>> CompliantMove(math.radians(5)).label()
    'move(+5.0 deg, z0=1.5)'
    >>> CompliantMove(math.radians(85))
    Traceback (most recent call last):
    ...
    hyperarc.errors.ParameterError: direction: every direction of the cone must point downwards
    """

    direction: float = 0.0
    cone: float = math.radians(10.0)
    start_height: float = 1.5

    def __post_init__(self) -> None:
        for name in ("direction", "cone", "start_height"):
            check_number(getattr(self, name), name)
        for name, message in self.problems()[:1]:
            raise ParameterError(name, message)

    def problems(self) -> list[tuple[str, str]]:
        """(parameter, what is wrong) for every invalid parameter; empty when the move is valid."""
        found = []
        if not 0 <= self.cone < math.pi / 2:
            found.append(("cone", "the cone half-angle must be in [0, 90) degrees"))
        if not abs(self.direction) + self.cone < math.pi / 2:
            found.append(("direction", "every direction of the cone must point downwards"))
        if not self.start_height >= _MIN_FEATURE:
            found.append(
                (
                    "start_height",
                    f"the start height must be at least {_MIN_FEATURE:g} above the surface",
                )
            )
        elif not self.start_height < WALL_TOP:
            # a start above the walls' top would fly out of the closed workspace
            found.append(("start_height", f"the start height must be below {WALL_TOP:g}"))
        return found

    def label(self) -> str:
        return f"move({math.degrees(self.direction):+.1f} deg, z0={self.start_height:g})"


@dataclass(frozen=True)
class Rest:
    """Where one execution (one direction of the cone) comes to rest.

    Parameters
    ----------
    x, z : float
        The resting point (configuration space: the middle of the peg's bottom face).
    label : {"missed-left", "inserted", "missed-right"}
        The outcome.
    contacts : tuple of tuple
        The contact sequence: ``(event, edge or vertex index)``, event one of ``hit``,
        ``stick``, ``slide``, ``leave``, ``corner``.
    path : tuple of tuple of float, optional
        The points passed (kept on request: `simulate_direction`'s ``keep_path``).

    Examples
    --------
    >>> rest = simulate_direction(PegSetup(), 0.1, 1.5, 0.0)
    >>> rest.label, rest.x, rest.z, rest.contacts
    ('inserted', 0.1, -1.0, (('hit', 4), ('stick', 4)))
    """

    x: float
    z: float
    label: str
    contacts: tuple[tuple[str, int], ...]  # the contact sequence: (event, edge or vertex index)
    path: tuple[tuple[float, float], ...] = field(default=(), compare=False)


@dataclass(frozen=True)
class _Geometry:
    """The C-space boundary as plain floats: vertices, unit tangents, normals into free space."""

    vertices: tuple[tuple[float, float], ...]
    tangents: tuple[tuple[float, float], ...]
    normals: tuple[tuple[float, float], ...]
    # Per edge: its start and its vector ``(ax, az, bx - ax, bz - az)``, what `_Motion.fly`
    # reads for every edge of every flight (most of a peg map's time).
    spans: tuple[tuple[float, float, float, float], ...]


@functools.lru_cache(maxsize=256)
def boundary_geometry(setup: PegSetup) -> _Geometry:
    """The C-space boundary of a setup as vertices, unit tangents and inward normals."""
    poly = [tuple(map(float, p)) for p in setup.boundary()]
    tangents, normals = [], []
    for (ax, az), (bx, bz) in itertools.pairwise(poly):
        length = math.hypot(bx - ax, bz - az)
        tx, tz = (bx - ax) / length, (bz - az) / length
        tangents.append((tx, tz))
        normals.append((-tz, tx))
    spans = tuple((ax, az, bx - ax, bz - az) for (ax, az), (bx, bz) in itertools.pairwise(poly))
    return _Geometry(tuple(poly), tuple(tangents), tuple(normals), spans)  # type: ignore[arg-type]


def _concave(g: _Geometry, vertex: int) -> bool:
    """Whether the boundary turns toward free space at `vertex` (a corner that traps the peg)."""
    (ax, az), (bx, bz) = g.tangents[vertex - 1], g.tangents[vertex]
    return ax * bz - az * bx > 1e-12


def _outcome_label(setup: PegSetup, x: float, z: float) -> str:
    if abs(x) <= setup.clearance + 1e-12 and z < -1e-12:
        return INSERTED
    return MISSED_LEFT if x < 0 else MISSED_RIGHT


@dataclass(frozen=True)
class _Motion:
    """The peg moving along the unit direction ``(vx, vz)`` over a C-space boundary.

    The contact rules of the seed's generalized damper with friction ``mu``: against an edge
    the peg sticks when the velocity lies inside the friction cone, else it slides along.
    """

    g: _Geometry
    vx: float
    vz: float
    friction: float

    def vn(self, e: int) -> float:
        """Velocity along edge ``e``'s normal (negative: into the edge)."""
        n = self.g.normals[e]
        return self.vx * n[0] + self.vz * n[1]

    def vt(self, e: int) -> float:
        """Velocity along edge ``e``'s tangent."""
        t = self.g.tangents[e]
        return self.vx * t[0] + self.vz * t[1]

    def sticks(self, e: int) -> bool:
        return abs(self.vt(e)) <= self.friction * (-self.vn(e)) + 1e-12

    def fly(self, px: float, pz: float, from_vertex: bool) -> tuple[float, float, int, float]:
        """The first edge the free-flying peg hits: the point, the edge, where along it (0..1)."""
        vx, vz = self.vx, self.vz
        best_t, best_edge, best_s = math.inf, -1, 0.0
        for e, (ax, az, dx, dz) in enumerate(self.g.spans):
            den = -vx * dz + vz * dx
            if abs(den) < _EPS:
                continue  # moving parallel to this edge
            rx, rz = ax - px, az - pz
            t = (-rx * dz + rz * dx) / den
            s = (vx * rz - vz * rx) / den
            if t <= 1e-12 or s < -1e-12 or s > 1 + 1e-12 or (from_vertex and t < 1e-9):
                continue
            if t < best_t - 1e-12 or (abs(t - best_t) <= 1e-12 and self.vn(e) < self.vn(best_edge)):
                best_t, best_edge, best_s = t, e, s
        if best_edge < 0:
            raise RuntimeError("the peg left the workspace")
        return px + best_t * vx, pz + best_t * vz, best_edge, best_s

    def landing(self, edge: int, s: float) -> tuple[str, int]:
        """What a hit at ``s`` along ``edge`` leads to: ``("contact", edge)`` with the edge that
        takes the load, ``("graze", vertex)`` (fly on past a convex vertex) or
        ``("corner", vertex)`` (trapped in a concave corner)."""
        if not (s <= 1e-12 or s >= 1 - 1e-12):
            return "contact", edge
        # landed on a vertex: which surface takes the load?
        vertex = edge if s <= 1e-12 else edge + 1
        n_edges = len(self.g.tangents)
        pressed = [e for e in (vertex - 1, vertex) if 0 <= e < n_edges and self.vn(e) < -1e-12]
        if not pressed:
            return "graze", vertex
        if len(pressed) == 2 and _concave(self.g, vertex):
            return "corner", vertex
        # on a convex tip the surface that opposes the motion most takes the load
        return "contact", min(pressed, key=self.vn)

    def slide(self, edge: int) -> tuple[int, str, int]:
        """Slide along ``edge`` to its end: ``(vertex reached, what next, next edge)`` where
        next is ``"leave"`` (fly off), ``"corner"`` (rest there) or ``"slide"`` (on ``nxt``)."""
        forward = self.vt(edge) > 0
        vertex = edge + 1 if forward else edge
        nxt = edge + 1 if forward else edge - 1
        if not 0 <= nxt < len(self.g.tangents):
            raise RuntimeError("the peg slid off the workspace")
        if self.vn(nxt) > 1e-12:
            return vertex, "leave", nxt
        along = self.vt(nxt)
        away = along > 0 if forward else along < 0
        if self.sticks(nxt) or not away:
            return vertex, "corner", nxt
        return vertex, "slide", nxt


def simulate_direction(
    setup: PegSetup, x0: float, start_height: float, theta: float, keep_path: bool = False
) -> Rest:
    """Compliant motion of the peg from ``(x0, z0)`` with actual velocity direction `theta`.

    The peg flies until it hits the boundary (`_Motion.fly`), then sticks, slides to the
    edge's end (`_Motion.slide`), flies off again, or rests in a corner.

    Parameters
    ----------
    setup : PegSetup
        Peg, hole and workspace.
    x0 : float
        The start position.
    start_height : float
        The start height ``z0``.
    theta : float
        The actual velocity direction, radians from straight down.
    keep_path : bool, optional
        Record the points passed in `Rest.path`.

    Returns
    -------
    Rest
        Where the peg comes to rest and its contact sequence.

    Raises
    ------
    RuntimeError
        The motion did not come to rest (it cannot happen in a closed workspace).

    Examples
    --------
    Straight down from above the hole the peg drops to the bottom; from 1.0, five degrees
    to the left, it lands right of the chamfer and sticks there (``mu = 0.3``):

    >>> simulate_direction(PegSetup(), 0.1, 1.5, 0.0).label
    'inserted'
    >>> rest = simulate_direction(PegSetup(), 1.0, 1.5, math.radians(-5))
    >>> rest.label, round(rest.x, 4), rest.contacts
    ('missed-right', 0.8688, (('hit', 7), ('stick', 7)))
    """
    g = boundary_geometry(setup)
    motion = _Motion(g, math.sin(theta), -math.cos(theta), setup.mu)
    # a start on (or past) a wall is a peg resting against it
    px = min(max(float(x0), -setup.half_span + 1e-9), setup.half_span - 1e-9)
    pz = float(start_height)
    path = [(px, pz)]
    events: list[tuple[str, int]] = []
    from_vertex = False
    state = "fly"
    edge = -1
    for _ in range(200):
        if state == "fly":
            px, pz, edge, s = motion.fly(px, pz, from_vertex)
            path.append((px, pz))
            events.append(("hit", edge))
            from_vertex = False
            outcome, where = motion.landing(edge, s)
            if outcome == "graze":
                from_vertex = True
                continue
            if outcome == "corner":
                events.append(("corner", where))
                break
            edge = where
            state = "contact"
        if state == "contact":
            if motion.sticks(edge):
                events.append(("stick", edge))
                break
            vertex, outcome, nxt = motion.slide(edge)
            px, pz = g.vertices[vertex]
            path.append((px, pz))
            events.append(("slide", edge))
            if outcome == "leave":
                events.append(("leave", vertex))
                state = "fly"
                from_vertex = True
                continue
            if outcome == "corner":
                events.append(("corner", vertex))
                break
            edge = nxt
    else:
        raise RuntimeError("compliant motion did not come to rest")
    return Rest(
        px, pz, _outcome_label(setup, px, pz), tuple(events), tuple(path) if keep_path else ()
    )


@functools.lru_cache(maxsize=4096)
def fixed_critical_directions(setup: PegSetup) -> tuple[float, ...]:
    """Critical directions that do not depend on the start: vertex to vertex, friction cones."""
    g = boundary_geometry(setup)
    finite = [p for p in g.vertices if abs(p[1]) < WALL_TOP / 2]
    dirs = [
        math.atan2(qx - px, pz - qz)
        for i, (px, pz) in enumerate(finite)
        for j, (qx, qz) in enumerate(finite)
        if i != j and pz > qz
    ]
    friction_angle = math.atan(setup.mu)
    for nx, nz in g.normals:
        inward = math.atan2(-nx, nz)  # the direction of -n
        dirs += [inward + o for o in (-friction_angle, friction_angle, -math.pi / 2, math.pi / 2)]
    return tuple(dirs)


def critical_directions(setup: PegSetup, x0: float, start_height: float) -> list[float]:
    """Directions where the contact sequence can change (see the module docstring).

    Parameters
    ----------
    setup : PegSetup
        Peg, hole and workspace.
    x0 : float
        The start position.
    start_height : float
        The start height.

    Returns
    -------
    list of float
        The sight lines from the start through the boundary's vertices, then
        `fixed_critical_directions` (radians from straight down, not sorted).

    Examples
    --------
    Straight down from 0.0 the sight lines to the hole's bottom corners are ``+-atan(0.25 /
    2.5)``:

    >>> directions = critical_directions(PegSetup(), 0.0, 1.5)
    >>> round(math.degrees(directions[3]), 3), round(math.degrees(directions[4]), 3)
    (-5.711, 5.711)
    """
    g = boundary_geometry(setup)
    sight = [
        math.atan2(px - x0, start_height - pz) for px, pz in g.vertices if abs(pz) < WALL_TOP / 2
    ]
    return sight + list(fixed_critical_directions(setup))


@dataclass(frozen=True)
class FinalSet:
    """The set of final positions from one start: disjoint intervals of final x with labels.

    Parameters
    ----------
    intervals : tuple of tuple
        ``(low, high, label)`` left to right.

    Examples
    --------
    >>> final = final_positions(PegSetup(), CompliantMove(), 0.0)
    >>> final.intervals, sorted(final.labels)
    (((-0.25, 0.25, 'inserted'),), ['inserted'])
    """

    intervals: tuple[tuple[float, float, str], ...]

    @property
    def labels(self) -> frozenset[str]:
        return frozenset(label for _, _, label in self.intervals)


def final_positions(setup: PegSetup, move: CompliantMove, x0: float, samples: int = 17) -> FinalSet:
    """Forward projection of ``(x0, z0)`` under the velocity cone: the final x positions.

    Parameters
    ----------
    setup : PegSetup
        Peg, hole and workspace.
    move : CompliantMove
        The move (its direction, cone and start height).
    x0 : float
        The start position.
    samples : int, optional
        Directions sampled evenly over the cone, besides every critical direction.

    Returns
    -------
    FinalSet
        The final positions as labelled intervals.

    Examples
    --------
    From 0.4 the ten-degree cone either finds the chamfer and slides in, or lands beyond it:

    >>> final = final_positions(PegSetup(), CompliantMove(), 0.4)
    >>> [(round(low, 3), round(high, 3), label) for low, high, label in final.intervals]
    [(-0.041, 0.25, 'inserted'), (0.5, 0.664, 'missed-right')]
    """
    lo, hi = move.direction - move.cone, move.direction + move.cone
    thetas = set(np.linspace(lo, hi, samples).tolist())
    for d in critical_directions(setup, x0, move.start_height):
        for side in (-1e-9, 1e-9):
            t = d + side
            if lo < t < hi:
                thetas.add(t)
    rests = [simulate_direction(setup, x0, move.start_height, t) for t in sorted(thetas)]
    # runs of neighbouring directions with one contact sequence: (low x, high x, label, contacts)
    runs: list[tuple[float, float, str, tuple[tuple[str, int], ...]]] = []
    for rest in rests:
        if runs and runs[-1][3] == rest.contacts and runs[-1][2] == rest.label:
            low, high, label, contacts = runs[-1]
            runs[-1] = (min(low, rest.x), max(high, rest.x), label, contacts)
        else:
            runs.append((rest.x, rest.x, rest.label, rest.contacts))
    merged: list[tuple[float, float, str]] = []
    for a, b, label, _ in sorted(runs, key=lambda r: (r[2], r[0])):
        if merged and merged[-1][2] == label and a <= merged[-1][1] + 1e-6:
            merged[-1] = (merged[-1][0], max(merged[-1][1], b), label)
        else:
            merged.append((a, b, label))
    return FinalSet(tuple(sorted(merged)))


__all__ = [
    "INSERTED",
    "LABELS",
    "MISSED_LEFT",
    "MISSED_RIGHT",
    "WALL_TOP",
    "CompliantMove",
    "FinalSet",
    "PegSetup",
    "Rest",
    "boundary_geometry",
    "critical_directions",
    "final_positions",
    "fixed_critical_directions",
    "simulate_direction",
]
