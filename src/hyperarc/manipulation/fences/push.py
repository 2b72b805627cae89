"""Quasi-static simulation of a planar part pushed by a fence over a conveyor belt.

Used to check, by Monte Carlo, the configuration maps that the rotation-rate bounds predict
(seed section V, Figs. 10-12; the bounds are Peshkin & Sanderson's).

Model and assumptions
---------------------
* The part is rigid; its mechanics use the convex hull of its outline and its centre of mass.
  Its orientation ``theta`` is the counter-clockwise rotation of its file coordinates about the
  centre of mass (the issue's convention).
* The part rests on the belt at a finite set of support points ``r_i`` (in the part frame, relative
  to the centre of mass) with pressures ``p_i >= 0`` summing to one. The pressures' centroid is the
  centre of mass (moment balance of gravity on a flat belt). Belt friction is Coulomb with one
  coefficient everywhere, so its value scales every force alike and drops out of the motion.
* Quasi-static: inertia is neglected, so the wrench of the fence balances the wrench of belt
  friction at every instant. By Mason's minimum-power principle (Mason 1986; Peshkin & Sanderson
  1988) the part's twist ``t = (v, omega)`` relative to the belt minimises the frictional power
  ``P(t) = sum_i p_i |v + omega k x r_i|`` among the twists compatible with the contact; with a
  single contact point ``c`` and a contact force along the unit vector ``f`` this is
  ``min P(t) subject to f . (v + omega k x c) = 1``, whose solution is the normal of the limit
  surface (Goyal, Ruina & Papadopoulos 1991) at the fence's wrench. ``P`` is convex and smooth
  except at the twists whose centre of rotation is a support point; the solver tests those
  "sticking" twists exactly (a subgradient test) and finds the smooth minimum by damped Newton.
* Fence: a straight segment fixed over the belt. Its push angle ``psi`` is the direction, in the
  belt frame, in which it pushes the part (its normal, pointing at the part). The contact is
  frictionless by default, so the force is along the normal; with ``fence_friction = mu`` the
  contact force lies in the Coulomb cone: on its edge, leaning against the contact's sliding,
  when the contact slides along the fence, inside it when the contact sticks
  (`solve_fence_twists`). A flush part must slide (``slides_along_fence``).
* Contact: a single hull vertex (the one lowest along the push direction) or, once an edge comes
  flush, that edge. A flush edge is stable iff the line through the centre of mass along the
  fence's force (the push direction; leaning back by the friction angle with fence friction)
  meets the edge, independent of the support; a stable part then translates without rotating;
  an unstable flush edge is passed through.
* Push distance ``s`` is the advance of the fence, along its normal, relative to the belt. The
  orientation is integrated over ``s`` by the midpoint rule with the contact switches located
  exactly; ``step`` (push distance per step) must be small against the part's size, and the
  tests check that halving it does not move the result.
* Finite fence: the belt slides the part along the fence at ``|tan delta|`` per unit push, where
  ``delta`` is the angle between the push direction and the reversed belt direction, plus the
  part's own sliding. The part leaves when its contact point (for a flush edge: the projection of
  the centre of mass, the point past which it would tip off) passes the downstream end of the
  fence; what happens while it tips over the end is neglected and the belt carries it on with the
  orientation it had.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from hyperarc.errors import ParameterError, check_number
from hyperarc.manipulation.fences.conveyor import (
    Conveyor,
    Fence,
    feeder_layout,
    fence_delta,
    fence_normal,
    fence_tangent,
)
from hyperarc.manipulation.fences.supports import SupportBatch, uniform_support
from hyperarc.manipulation.fences.twists import solve_fence_twists, solve_twists
from hyperarc.manipulation.geometry import TWO_PI, Part


@dataclass(frozen=True)
class PushTrace:
    """Recorded states of a batch during a push (for drawings): one row per step.

    ``orientation[t, s]`` is the part's orientation ``theta``; ``along[t, s]`` the centre of
    mass's coordinate along the fence, downstream positive, from the fence's upstream end;
    ``height[t, s]`` its distance from the fence line. A push until flush on a finite fence
    does not integrate a flush part's slide to the fence's end: its next row is at the end.

    Parameters
    ----------
    orientation, along, height : numpy.ndarray
        ``(steps, samples)`` each.

    Examples
    --------
    A push of 6 units, recorded: 15 steps of one sample:

    >>> import hyperarc
    >>> from hyperarc.manipulation.fences.supports import uniform_support
    >>> rectangle = hyperarc.load(hyperarc.example("rectangle.yaml"))
    >>> support = uniform_support(rectangle, 4)
    >>> result = push_parts(rectangle, support, np.radians([10.0]), 0.0, distance=6.0, record=True)
    >>> result.trace.orientation.shape
    (15, 1)
    """

    orientation: np.ndarray
    along: np.ndarray
    height: np.ndarray


@dataclass(frozen=True)
class PushResult:
    """Outcome of pushing a batch of parts (one entry per sample).

    ``orientation`` is the final ``theta`` in ``[0, 2 pi)``; ``distance`` the push distance
    travelled while in contact (without ``record`` and without a push-distance limit, only up to
    the moment a stable edge came flush: nothing turns after that); ``flush`` whether a stable
    edge came flush against the fence; ``released`` whether the part leaves past the fence's
    end (rather than reaching the push-distance limit); ``trace`` the recorded states when asked
    for; ``sticking`` (with fence friction) whether the contact stuck to the fence at some step.

    Parameters
    ----------
    orientation, distance : numpy.ndarray
        Per sample, radians and push distance.
    flush, released : numpy.ndarray
        Per sample, bools.
    trace : PushTrace or None, optional
        The recorded states.
    sticking : numpy.ndarray or None, optional
        Per sample, with fence friction.

    Examples
    --------
    The rectangle pushed from 10 degrees by an endless fence along ``+x`` turns flat onto
    its long side (0 degrees) after a push of 4.47:

    >>> import hyperarc
    >>> from hyperarc.manipulation.fences.supports import uniform_support
    >>> rectangle = hyperarc.load(hyperarc.example("rectangle.yaml"))
    >>> support = uniform_support(rectangle, 4)
    >>> result = push_parts(rectangle, support, np.radians([10.0]), 0.0)
    >>> np.degrees(result.orientation).round(3).tolist(), result.flush.tolist()
    ([0.0], [True])
    >>> result.distance.round(3).tolist(), result.released.tolist()
    ([4.472], [False])
    """

    orientation: np.ndarray
    distance: np.ndarray
    flush: np.ndarray
    released: np.ndarray
    trace: PushTrace | None = None
    sticking: np.ndarray | None = None


#: The most integration steps one push may take (a hang guard: ``--step 1e-300``).
MAX_PUSH_STEPS = 1_000_000


def _check_push(
    distance: float,
    fence_length: float | None,
    entry: float,
    fence_friction: float,
    step: float | None,
) -> None:
    """`ParameterError` for push parameters out of range (before any work is done)."""
    if math.isnan(distance) or not distance > 0:
        raise ParameterError("distance", f"expected a positive push distance, got {distance!r}")
    if fence_length is not None and not check_number(fence_length, "fence_length") > 0:
        raise ParameterError("fence_length", f"expected a positive length, got {fence_length:g}")
    check_number(entry, "entry")
    check_number(fence_friction, "fence_friction", low=0.0)
    if step is not None and not check_number(step, "step") > 0:
        raise ParameterError("step", f"expected a positive step, got {step:g}")


def default_step(part: Part) -> float:
    """A push-distance step small enough for converged orientations (checked by the tests).

    Parameters
    ----------
    part : Part
        The part.

    Returns
    -------
    float
        2 % of its radius.

    Examples
    --------
    >>> import hyperarc
    >>> round(default_step(hyperarc.load(hyperarc.example("rectangle.yaml"))), 4)
    0.4472
    """
    return 0.02 * part.radius


def fence_slide_rate(push_angle: float, belt_angle: float) -> tuple[float, float]:
    """Belt-driven slide along the fence per unit push, and the sense of the slide.

    Returns ``(|tan delta|, sigma)`` where ``delta`` is the angle between the push direction
    and the reversed belt direction, and ``sigma = +1`` if the downstream end of the fence lies
    towards the fence frame's +x (the push direction being +y). Raises `ValueError` if the fence
    does not push against the belt (``|delta| >= 90 deg``).

    Parameters
    ----------
    push_angle : float
        The fence's push direction, radians.
    belt_angle : float
        The belt's direction, radians.

    Returns
    -------
    tuple of float
        ``(|tan delta|, sigma)``.

    Raises
    ------
    ValueError
        The fence does not face the oncoming belt, or stands square to it.

    Examples
    --------
    >>> rate, sense = fence_slide_rate(math.radians(150), 0.0)
    >>> round(rate, 6), sense
    (0.57735, 1.0)
    >>> fence_slide_rate(0.0, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: the fence must face the oncoming belt (push angle within 90 deg of it)
    """
    delta = fence_delta(push_angle, belt_angle)
    if abs(delta) >= math.pi / 2 - 1e-9:
        raise ValueError("the fence must face the oncoming belt (push angle within 90 deg of it)")
    if abs(delta) < 1e-6:
        raise ValueError("a fence square to the belt never lets the part slide off its end")
    # Belt direction in the fence frame (rotate the world by pi/2 - psi): the downstream sense
    # of the fence is the sign of its x-component.
    turn = math.pi / 2 - push_angle
    bx = math.cos(belt_angle + turn)
    sigma = 1.0 if bx >= 0 else -1.0
    return abs(math.tan(delta)), sigma


def slides_along_fence(push_angle: float, belt_angle: float, fence_friction: float) -> bool:
    """Whether the belt makes the part slide along the fence (outside the Coulomb cone).

    Parameters
    ----------
    push_angle : float
        The fence's push direction, radians.
    belt_angle : float
        The belt's direction, radians.
    fence_friction : float
        The fence's Coulomb coefficient ``mu``.

    Returns
    -------
    bool
        ``atan(mu) < |delta| < 90 deg``.

    Examples
    --------
    With ``mu = 0.3`` (16.7 degrees) a fence 30 degrees from square slides the part, one 10
    degrees from square holds it:

    >>> [slides_along_fence(math.radians(psi), 0.0, 0.3) for psi in (150, 170)]
    [True, False]
    """
    delta = fence_delta(push_angle, belt_angle)
    return abs(delta) > math.atan(fence_friction) and abs(delta) < math.pi / 2


@dataclass(eq=False)
class _Batch:
    """A batch being pushed by one fence: its constants and its state, one entry per sample.

    Frame: the fence pushes along +y; ``phi`` is the part's turn in that frame, ``contact``
    the hull vertex on the fence, ``along`` the centre of mass along the fence (downstream
    positive), ``pushed`` the push distance so far, ``warm`` the last twist (a warm start).
    """

    hull: np.ndarray
    rho: float
    points: np.ndarray
    pressures: np.ndarray
    slide: float
    sigma: float
    tilt: float
    fence_friction: float
    fence_length: float | None
    phi: np.ndarray
    contact: np.ndarray
    along: np.ndarray
    limit: np.ndarray
    pushed: np.ndarray
    flush: np.ndarray
    released: np.ndarray
    sticking: np.ndarray
    active: np.ndarray
    warm: np.ndarray

    def rates(
        self, idx: np.ndarray, angle: np.ndarray, vertex: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Turning rate and sideways velocity per unit push of samples ``idx`` (`twists`)."""
        rotated = _rotate(self.points[idx], angle)
        c = _rotate(self.hull[vertex] / self.rho, angle)
        if self.fence_friction > 0:
            tw, stuck = solve_fence_twists(
                rotated,
                self.pressures[idx],
                c,
                friction=self.fence_friction,
                slide=self.slide,
                sigma=self.sigma,
                initial=self.warm[idx],
            )
            self.sticking[idx[stuck]] = True
        else:
            tw = solve_twists(rotated, self.pressures[idx], c, initial=self.warm[idx])
        self.warm[idx, 0] = tw.vx
        self.warm[idx, 1] = tw.omega * 1.0
        return tw.omega / self.rho, tw.vx


def _start(
    part: Part,
    supports: SupportBatch,
    theta: np.ndarray,
    push_angle: float,
    distance: float,
    fence_length: float | None,
    belt_angle: float | None,
    entry: float,
    fence_friction: float,
) -> _Batch:
    """The batch at first contact: each part touches the fence with its lowest vertex."""
    count = len(theta)
    if fence_length is not None:
        if belt_angle is None:
            raise ValueError("a finite fence needs the belt's direction")
        slide, sigma = fence_slide_rate(push_angle, belt_angle)
        if fence_friction > 0 and not slides_along_fence(push_angle, belt_angle, fence_friction):
            raise ValueError("the part would not slide: the fence is too square to the belt")
    else:
        slide, sigma = 0.0, 1.0
    rho = part.radius
    hull = part.hull_about_com
    phi = theta - push_angle + math.pi / 2
    contact = _lowest_vertex(hull, phi)
    limit = np.full(count, float(distance))
    if not math.isfinite(distance):
        # Guards only: an infinite fence ends the push once flush (a hull always finds a stable
        # edge); a finite one once the part has slid past its end.
        limit[:] = 400.0 * rho if fence_length is None else 4.0 * (fence_length + rho) / slide
    return _Batch(
        hull=hull,
        rho=rho,
        points=supports.points / rho,
        pressures=supports.pressures,
        slide=slide,
        sigma=sigma,
        # Friction at a sliding contact leans the force back against the downstream slide.
        tilt=-fence_friction * sigma,
        fence_friction=fence_friction,
        fence_length=fence_length,
        phi=phi,
        contact=contact,
        along=entry - sigma * _rotate_x(hull[contact], phi),  # centre of mass along the fence
        limit=limit,
        pushed=np.zeros(count),
        flush=np.zeros(count, dtype=bool),
        released=np.zeros(count, dtype=bool),
        sticking=np.zeros(count, dtype=bool),
        active=np.ones(count, dtype=bool),
        warm=np.zeros((count, 2)),
    )


def _step_budget(part: Part, batch: _Batch, step: float, distance: float) -> int:
    """Loop guard for `push_parts`; `ParameterError` when a push would need too many steps."""
    longest = float(np.max(batch.limit))
    needed = longest / step
    if not needed <= MAX_PUSH_STEPS:
        # Blame the step only if the default step would have done.
        blame = (
            "step"
            if longest / default_step(part) <= MAX_PUSH_STEPS
            else ("distance" if math.isfinite(distance) else "fence_length")
        )
        raise ParameterError(
            blame,
            f"a push of up to {longest:.4g} in steps of {step:.4g} needs "
            f"{needed:.3g} integration steps; at most {MAX_PUSH_STEPS:g}",
        )
    return 4 * int(needed) + 10_000


def _turn(
    batch: _Batch, idx: np.ndarray, h: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Turning rate and sideways velocity over one step by the midpoint rule, and who turns."""
    p0 = batch.phi[idx]
    v0 = batch.contact[idx]
    omega = np.zeros(len(idx))
    # A flush part translates along the fence's force direction (no turn, no sliding
    # friction moment): relative to the belt, (tilt, 1) per unit push.
    vx = np.full(len(idx), batch.tilt)
    turning = ~batch.flush[idx]
    if turning.any():
        ti = idx[turning]
        w0, _ = batch.rates(ti, p0[turning], v0[turning])
        mid = p0[turning] + 0.5 * h[turning] * w0
        w1, vx1 = batch.rates(ti, mid, v0[turning])
        omega[turning] = w1
        vx[turning] = vx1
    return omega, vx, turning


def _contact_switch(
    batch: _Batch, idx: np.ndarray, omega: np.ndarray, turning: np.ndarray, new_phi: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Stop a step at the next contact switch inside it: ``(new contact, step fraction)``.

    The edge from the contact vertex to one of its neighbours comes flush; the nearer tie
    angle ahead is taken (the edge behind lies about pi away), so a step never jumps over a
    short edge. A stable flush edge stays (`flush` is set); an unstable one is stepped past.
    ``new_phi`` is updated in place.
    """
    hull = batch.hull
    p0 = batch.phi[idx]
    v0 = batch.contact[idx]
    new_contact = v0.copy()
    fraction = np.ones(len(idx))
    forward = omega > 0
    best_gap = np.full(len(idx), np.inf)
    best_next = v0.copy()
    count_h = len(hull)
    for offset in (1, -1):
        nb = (v0 + offset) % count_h
        d = hull[nb] - hull[v0]
        tie = np.arctan2(-d[:, 1], d[:, 0])
        gap = np.where(forward, np.mod(tie - p0, math.pi), np.mod(p0 - tie, math.pi))
        closer = gap < best_gap
        best_gap = np.where(closer, gap, best_gap)
        best_next = np.where(closer, nb, best_next)
    span = new_phi - p0
    event = turning & (omega != 0) & (best_gap <= np.abs(span))
    if event.any():
        e = np.flatnonzero(event)
        a = hull[v0[e]]
        b = hull[best_next[e]]
        gap = np.where(forward[e], best_gap[e], -best_gap[e])
        f = np.clip(gap / span[e], 0.0, 1.0)
        phi_e = p0[e] + gap
        xa = _rotate_x(a, phi_e)
        xb = _rotate_x(b, phi_e)
        # Stable iff the fence's resultant through the centre of mass (along the force
        # direction, leaning by the fence friction) meets the edge between its ends.
        ya = np.sin(phi_e) * a[:, 0] + np.cos(phi_e) * a[:, 1]
        foot = batch.tilt * ya
        stable = (np.minimum(xa, xb) < foot) & (np.maximum(xa, xb) > foot)
        # Stop at the flush angle; a stable edge stays, an unstable one is stepped past.
        nudge = np.where(forward[e], 1e-9, -1e-9)
        new_phi[e] = np.where(stable, phi_e, phi_e + nudge)
        new_contact[e] = np.where(stable, v0[e], best_next[e])
        fraction[e] = np.where(stable, 1.0, f)
        batch.flush[idx[e[stable]]] = True
    return new_contact, fraction


def _leave_fence_end(
    batch: _Batch,
    idx: np.ndarray,
    turning: np.ndarray,
    new_phi: np.ndarray,
    new_contact: np.ndarray,
    new_along: np.ndarray,
    ds: np.ndarray,
) -> None:
    """Release the parts whose contact passes the finite fence's downstream end in this step.

    The release is interpolated inside the step (the contact moves almost linearly); a switch
    onto a vertex (or edge) already past the end also ends the contact. ``new_phi``,
    ``new_along`` and ``ds`` are updated in place; `released` and `active` are set.
    """
    hull, sigma, fence_length = batch.hull, batch.sigma, batch.fence_length
    assert fence_length is not None
    p0 = batch.phi[idx]
    v0 = batch.contact[idx]
    along = batch.along
    flush = batch.flush
    was_flush = ~turning
    old_tip = np.where(was_flush, along[idx], along[idx] + sigma * _rotate_x(hull[v0], p0))
    # The contact of the step's start followed to its end (or to the contact switch).
    same_tip = np.where(was_flush, new_along, new_along + sigma * _rotate_x(hull[v0], new_phi))
    changed = (new_contact != v0) | (flush[idx] & turning)
    new_tip = np.where(
        flush[idx], new_along, new_along + sigma * _rotate_x(hull[new_contact], new_phi)
    )
    passed = same_tip > fence_length
    late = ~passed & changed & (new_tip > fence_length)
    if passed.any():
        o = np.flatnonzero(passed)
        width = same_tip[o] - old_tip[o]
        g = np.clip((fence_length - old_tip[o]) / np.where(width > 0, width, 1.0), 0.0, 1.0)
        g = np.where(width > 0, g, 0.0)
        new_phi[o] = p0[o] + g * (new_phi[o] - p0[o])
        new_along[o] = along[idx[o]] + g * (new_along[o] - along[idx[o]])
        ds[o] = ds[o] * g
        flush[idx[o]] = was_flush[o] | (flush[idx[o]] & (g >= 1.0))
    ended = passed | late
    batch.released[idx[ended]] = True
    batch.active[idx[ended]] = False


def push_parts(
    part: Part,
    supports: SupportBatch,
    theta0: object,
    push_angle: float,
    *,
    distance: float = math.inf,
    fence_length: float | None = None,
    belt_angle: float | None = None,
    entry: float = 0.0,
    fence_friction: float = 0.0,
    step: float | None = None,
    record: bool = False,
) -> PushResult:
    """Push every sample of a batch with one fence and return the outcomes.

    Two ways to end a push (both may be given; the first reached ends it): ``distance``, a push
    distance (the fence's advance along its normal relative to the belt; ``inf`` with an
    infinitely long fence pushes until an edge is flush), and ``fence_length`` with
    ``belt_angle`` (the belt's direction of motion), a fence segment that the part enters with
    its contact at ``entry`` (distance downstream of the fence's upstream end) and leaves past
    its downstream end. ``theta0`` is one orientation per sample (or one for all).
    `push_over_fence` takes a `Fence` and a `Conveyor` instead.

    Each step of push distance: the twists by the midpoint rule (`_turn`), cut short at a
    contact switch (`_contact_switch`) and, on a finite fence, at its end (`_leave_fence_end`).

    Parameters
    ----------
    part : Part
        The part.
    supports : SupportBatch
        One support distribution per sample: the batch's size.
    theta0 : float or array-like
        One initial orientation per sample, or one for all.
    push_angle : float
        The push direction, radians.
    distance : float, optional
        The push distance (``inf``: until an edge is flush).
    fence_length : float, optional
        A finite fence's contact length (with `belt_angle`).
    belt_angle : float, optional
        The belt's direction.
    entry : float, optional
        Where the contact enters, downstream of the fence's upstream end.
    fence_friction : float, optional
        The fence's Coulomb coefficient.
    step : float, optional
        The integration step (`default_step`).
    record : bool, optional
        Record the states (`PushTrace`).

    Returns
    -------
    PushResult
        The outcomes.

    Raises
    ------
    ParameterError
        A parameter out of range, or a push needing too many steps.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.manipulation.fences.supports import uniform_support
    >>> rectangle = hyperarc.load(hyperarc.example("rectangle.yaml"))
    >>> support = uniform_support(rectangle, 4)
    >>> result = push_parts(rectangle, support, np.radians([80.0]), 0.0)
    >>> np.degrees(result.orientation).round(3).tolist()
    [90.0]
    """
    count = len(supports)
    theta = np.broadcast_to(np.asarray(theta0, dtype=float), (count,)).copy()
    _check_push(distance, fence_length, entry, fence_friction, step)
    if step is None:
        step = default_step(part)
    batch = _start(
        part, supports, theta, push_angle, distance, fence_length, belt_angle, entry, fence_friction
    )
    max_steps = _step_budget(part, batch, step, distance)
    traces: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
    steps_done = 0
    while batch.active.any():
        if record:
            traces.append((batch.phi.copy(), batch.along.copy(), _height(batch.hull, batch.phi)))
        steps_done += 1
        if steps_done > max_steps:
            break
        idx = np.flatnonzero(batch.active)
        h = np.minimum(step, batch.limit[idx] - batch.pushed[idx])
        omega, vx, turning = _turn(batch, idx, h)
        new_phi = batch.phi[idx] + h * omega
        new_contact, fraction = _contact_switch(batch, idx, omega, turning, new_phi)
        ds = h * fraction
        new_along = batch.along[idx] + ds * (batch.slide + batch.sigma * vx)
        if fence_length is not None:
            _leave_fence_end(batch, idx, turning, new_phi, new_contact, new_along, ds)
        batch.phi[idx] = new_phi
        batch.contact[idx] = new_contact
        batch.along[idx] = new_along
        batch.pushed[idx] += ds
        finished = batch.pushed[idx] >= batch.limit[idx] - 1e-12
        if not math.isfinite(distance):
            # A stable flush edge stays flush (frictionless fence): the orientation is final,
            # and sliding on to the fence's end changes nothing but the position.
            done = batch.flush[idx]
            leaving = idx[done & (fence_length is not None)]
            batch.released[leaving] = True
            if record and fence_length is not None:
                # A recorded part is drawn leaving the fence: its contact (the flush edge)
                # at the downstream end, where the step-by-step slide would have taken it
                # (`_leave_fence_end`); integrating that slide cost the drawing of four parts
                # more than the outcomes of a thousand.
                batch.along[leaving] = np.maximum(batch.along[leaving], fence_length)
            finished |= done
        batch.active[idx[finished]] = False
    if record:
        traces.append((batch.phi.copy(), batch.along.copy(), _height(batch.hull, batch.phi)))
    theta_out = np.mod(batch.phi + push_angle - math.pi / 2, TWO_PI)
    trace = None
    if record:
        trace = PushTrace(
            orientation=np.mod(np.array([t[0] for t in traces]) + push_angle - math.pi / 2, TWO_PI),
            along=np.array([t[1] for t in traces]),
            height=np.array([t[2] for t in traces]),
        )
    return PushResult(theta_out, batch.pushed, batch.flush, batch.released, trace, batch.sticking)


def push_over_fence(
    part: Part,
    supports: SupportBatch,
    theta0: object,
    fence: Fence,
    conveyor: Conveyor,
    *,
    step: float | None = None,
    record: bool = False,
) -> PushResult:
    """`push_parts` through one `Fence` on a `Conveyor`: its push angle, its contact length
    (``None``: an ideal fence, which ignores the belt's direction), the belt's direction and
    the fence friction of the conveyor (Coulomb ``mu = tan(friction_angle)``: the conveyor is
    the one place friction is stored, so a simulation cannot run frictionless on a frictional
    conveyor); each part enters at the fence's upstream end (the fences module's contact
    model).

    Parameters
    ----------
    part : Part
        The part.
    supports : SupportBatch
        The support distributions.
    theta0 : float or array-like
        The initial orientations.
    fence : Fence
        The fence.
    conveyor : Conveyor
        The belt and its friction.
    step : float, optional
        The integration step.
    record : bool, optional
        Record the states.

    Returns
    -------
    PushResult
        The outcomes.

    Examples
    --------
    A left fence at 30 degrees aligns the rectangle from 10 degrees to 30 (modulo its half
    turn), as its map says (`FenceMap`):

    >>> import hyperarc
    >>> from hyperarc.manipulation.fences.supports import uniform_support
    >>> rectangle = hyperarc.load(hyperarc.example("rectangle.yaml"))
    >>> support = uniform_support(rectangle, 4)
    >>> conveyor = Conveyor()
    >>> fence = Fence(conveyor.push_angle("left", math.radians(30)), "left", None)
    >>> result = push_over_fence(rectangle, support, np.radians([10.0]), fence, conveyor)
    >>> np.degrees(result.orientation % math.pi).round(3).tolist()
    [30.0]
    """
    return push_parts(
        part,
        supports,
        theta0,
        fence.push_angle,
        fence_length=fence.length,
        belt_angle=conveyor.belt_angle,
        fence_friction=conveyor.fence_friction,
        step=step,
        record=record,
    )


def _poses_along(
    trace: PushTrace, s: int, count: int, end: float | None = None
) -> list[tuple[float, float, float]]:
    """`count` (at least two) poses ``(orientation, along, height)`` of part `s`, evenly
    spaced along the fence from where it entered to where it left, or to `end` if that is
    further. A flush part's trace jumps to the fence's end (`push_parts`: its slide is not
    integrated); a pose on that stretch keeps the flush orientation and height, at its own
    place along the fence."""
    along = trace.along[:, s]
    reached = np.maximum.accumulate(along)  # the contact may step back while the part turns
    last = reached[-1] if end is None else max(reached[-1], end)
    targets = np.linspace(along[0], last, max(2, count))
    rows = np.minimum(np.searchsorted(reached, targets, side="left"), len(along) - 1)
    return [
        (float(trace.orientation[t, s]), float(a), float(trace.height[t, s]))
        for t, a in zip(rows.tolist(), targets.tolist(), strict=True)
    ]


def simulate_feeder_paths(
    part: Part,
    fences: Sequence[Fence],
    conveyor: Conveyor,
    initial_orientations: Sequence[float],
    supports: SupportBatch | None = None,
    outlines_per_fence: int = 5,
) -> list[list[tuple[float, np.ndarray]]]:
    """World poses ``(theta, centre of mass)`` of each simulated part, a few per fence.

    Each part meets each fence with its contact at the fence's upstream end (the fences
    module's contact model) and leaves past the downstream end; the belt carries it to the next.

    Parameters
    ----------
    part : Part
        The part.
    fences : sequence of Fence
        The fences, in belt order.
    conveyor : Conveyor
        The belt and its friction.
    initial_orientations : sequence of float
        Radians, one per part simulated.
    supports : SupportBatch, optional
        Their support distributions (default: uniform, the same for all).
    outlines_per_fence : int, optional
        Poses recorded along each fence.

    Returns
    -------
    list of list of (float, numpy.ndarray)
        Per part, its poses in order: orientation (radians) and centre of mass (world).

    Examples
    --------
    A rectangle at 10 degrees pushed along a 300-unit left fence at 30 degrees leaves it at
    30 degrees; the last pose is the belt carrying it on:

    >>> import hyperarc
    >>> from hyperarc.manipulation.fences import Conveyor, Fence
    >>> rectangle = hyperarc.load(hyperarc.example("rectangle.yaml"))
    >>> conveyor = Conveyor()
    >>> fence = Fence(conveyor.push_angle("left", math.radians(30)), "left", 300.0)
    >>> [poses] = simulate_feeder_paths(
    ...     rectangle, [fence], conveyor, [math.radians(10)], outlines_per_fence=2
    ... )
    >>> [round(math.degrees(theta) % 180, 1) for theta, _ in poses]
    [10.0, 30.0, 30.0]
    >>> [centre.round(1).tolist() for _, centre in poses]
    [[-18.0, -13.3], [132.7, -269.8], [199.8, -269.8]]
    """
    count = len(initial_orientations)
    if supports is None:
        supports = uniform_support(part)
    if len(supports) == 1 and count > 1:
        supports = SupportBatch(
            np.repeat(supports.points, count, axis=0), np.repeat(supports.pressures, count, axis=0)
        )
    segments = feeder_layout(part, fences, conveyor)
    theta = np.asarray(initial_orientations, dtype=float)
    poses: list[list[tuple[float, np.ndarray]]] = [[] for _ in range(count)]
    belt = conveyor.belt_direction()
    for seg in segments:
        fence = seg.fence
        upstream = np.asarray(seg.upstream)
        tangent = fence_tangent(conveyor, fence.push_angle)
        normal = fence_normal(fence.push_angle)
        result = push_over_fence(part, supports, theta, fence, conveyor, record=True)
        trace = result.trace
        assert trace is not None
        # An ideal fence has no end to slide to: its trace stops where the part lies flush,
        # a little past the contact, so every pose was drawn at the fence's upstream end.
        # It is drawn 12 radii long (`feeder_layout`); the flush part slides to that end.
        drawn_end = 12.0 * part.radius if fence.length is None else None
        for s in range(count):
            for theta_t, along, height in _poses_along(trace, s, outlines_per_fence, drawn_end):
                if drawn_end is not None:
                    along = min(along, drawn_end)
                centre = upstream + along * tangent + height * normal
                poses[s].append((theta_t, centre))
        theta = result.orientation
    # The belt carries each part on a little past the last fence.
    for s in range(count):
        last_theta, last_centre = poses[s][-1]
        poses[s].append((last_theta, last_centre + 3.0 * part.radius * belt))
    return poses


def _rotate(points: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rotate points ``(S, ..., 2)`` counter-clockwise by one angle per sample ``(S,)``."""
    c = np.cos(angle)
    s = np.sin(angle)
    shape = (len(angle),) + (1,) * (points.ndim - 2)
    c = c.reshape(shape)
    s = s.reshape(shape)
    x = points[..., 0]
    y = points[..., 1]
    return np.stack([c * x - s * y, s * x + c * y], axis=-1)


def _rotate_x(points: np.ndarray, angle: np.ndarray) -> np.ndarray:
    return np.cos(angle) * points[..., 0] - np.sin(angle) * points[..., 1]


def _lowest_vertex(hull: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Index of the hull vertex lowest along +y after rotating the part by `angle`."""
    y = np.sin(angle)[:, None] * hull[None, :, 0] + np.cos(angle)[:, None] * hull[None, :, 1]
    return np.argmin(y, axis=1)


def _height(hull: np.ndarray, angle: np.ndarray) -> np.ndarray:
    y = np.sin(angle)[:, None] * hull[None, :, 0] + np.cos(angle)[:, None] * hull[None, :, 1]
    return -y.min(axis=1)


__all__ = [
    "MAX_PUSH_STEPS",
    "PushResult",
    "PushTrace",
    "default_step",
    "fence_slide_rate",
    "push_over_fence",
    "push_parts",
    "simulate_feeder_paths",
    "slides_along_fence",
]
