"""Push mechanics: radius function and ideal push on a rectangle by hand, rate bounds, maps."""

import math

import numpy as np
import pytest

from hyperarc.manipulation.fences import Conveyor, Fence, fence_family, fence_lean
from hyperarc.manipulation.fences.pushing import (
    contact_vertex,
    moment_arm,
    push_function,
    rotation_rate_bounds,
)
from hyperarc.manipulation.geometry import part_from_vertices, radius_function, turned

W, H = 4.0, 2.0
RECT = part_from_vertices([[0, 0], [W, 0], [W, H], [0, H]])


def test_radius_function_of_a_rectangle_by_hand():
    alpha = np.linspace(0, 2 * math.pi, 73)
    expected = 0.5 * W * np.abs(np.cos(alpha)) + 0.5 * H * np.abs(np.sin(alpha))
    assert radius_function(RECT, alpha) == pytest.approx(expected)


def test_ideal_push_function_of_a_rectangle_by_hand():
    pf = push_function(RECT)
    # The radius function's maxima (diagonal along the push) are at tan(alpha) = H / W.
    crit = math.atan2(H, W)
    assert math.isclose(pf.period, math.pi)
    assert sorted(pf.unstable) == pytest.approx([crit, math.pi - crit])
    # Starting with the short edge nearly facing the fence ends with it flush (alpha = 0 mod pi);
    # between the diagonals the long edge comes flush (alpha = pi/2).
    near_short = np.array([-crit + 0.01, 0.0, crit - 0.01]) + math.pi
    near_long = np.array([crit + 0.01, 1.2, math.pi / 2, math.pi - crit - 0.01])
    assert np.mod(pf(near_short), math.pi) == pytest.approx([0.0, 0.0, 0.0], abs=1e-9)
    assert pf(near_long) == pytest.approx([math.pi / 2] * 4)
    # The turning sense descends the radius function: sign(d alpha) = -sign(r').
    a = np.array([0.2, 1.0, 2.0, 2.9])
    slope = np.gradient(radius_function(RECT, np.stack([a - 1e-6, a + 1e-6])), axis=0)[0]
    assert np.sign(-moment_arm(RECT, a)) == pytest.approx(-np.sign(slope))


def test_rotation_rate_bounds_hold_for_random_support_distributions():
    """Sample support distributions and centres of rotation; the rates 1/h obey the bounds."""
    rng = np.random.default_rng(7)
    a = 1.0
    checked = 0
    for _ in range(4000):
        k = int(rng.integers(2, 6))
        ang = rng.uniform(0, 2 * math.pi, k)
        x = np.c_[np.cos(ang), np.sin(ang)] * rng.uniform(0.2, 1.0, (k, 1))
        w = rng.exponential(size=k)
        w /= w.sum()
        x -= (w[:, None] * x).sum(0)
        x /= max(1.0, np.max(np.hypot(x[:, 0], x[:, 1])))
        q = rng.normal(size=2) * rng.choice([0.2, 1.0, 5.0, 50.0])
        y = x - q
        ny = np.hypot(y[:, 0], y[:, 1])
        g = (w[:, None] * y / ny[:, None]).sum(0)
        gn = np.hypot(*g)
        h = (w * ny).sum() / gn  # COR to force line
        d = (w * (x * y).sum(1) / ny).sum() / gn  # centre of mass to force line
        if not 1e-6 < d <= a:
            continue
        slow, fast = rotation_rate_bounds(d, a)
        assert slow <= 1.0 / h * (1 + 1e-9)
        assert 1.0 / h <= fast * (1 + 1e-9)
        checked += 1
    assert checked > 1000


def _simulate_bounds_ode(part, alpha0, distance, fraction, lean=0.0):
    """Integrate d(alpha)/ds between the rate bounds (a fixed mix ``fraction`` of slow..fast).

    The force leans by ``lean`` from the push; its moment about the centre of mass sets the
    sense, its distance ``d`` from the centre of mass the bounds (module docstring of pushing).
    """
    pf = push_function(part, lean)
    a = part.radius
    phi = abs(lean)
    alpha, left = alpha0, distance
    target = float(pf(alpha0))
    k = int(pf.basin_of(alpha0))
    star = float(pf.stable[k])
    lo, _ = pf.basin_ends(k)
    while left > 0:
        c = turned(part.hull_about_com, alpha)[int(contact_vertex(part, alpha))]
        moment = c[0] * math.sin(lean) - c[1] * math.cos(lean)
        d = abs(moment)
        per_rad_slow = (d + a * a / max(d, 1e-12)) * math.cos(phi) + 2 * a * math.sin(phi)
        per_rad_fast = max(0.5 * d * math.cos(phi) - 2 * a * math.sin(phi), 1e-6)
        rate = 1 / per_rad_slow + fraction * (1 / per_rad_fast - 1 / per_rad_slow)
        if rate <= 0 or d < 1e-12:
            break
        step = min(2e-3, left * rate)
        new = alpha + math.copysign(step, moment)
        # Stop on the stable orientation (unwrapped into the basin).
        base = lo + (alpha - lo) % pf.period
        nb = base + (new - alpha)
        if (base - star) * (nb - star) <= 0:
            return target
        left -= step / rate
        alpha = new
    return alpha


@pytest.mark.parametrize(
    ("fraction", "friction"),
    [(0.0, 0.0), (0.3, 0.0), (1.0, 0.0), (0.0, 20.0), (0.5, 20.0), (1.0, 20.0)],
)
def test_fence_band_contains_every_trajectory_between_the_bounds(fraction, friction):
    part = part_from_vertices([[0, 0], [5, 0], [5, 1.2], [1.2, 1.2], [1.2, 3], [0, 3]])
    conveyor = Conveyor(friction_angle=math.radians(friction))
    psi = conveyor.push_angle("right", math.radians(50))
    length = 7.0 * part.radius
    fam = fence_family(part, conveyor, [Fence(psi, "right", length)], cells=1024)
    lean = fence_lean(conveyor, psi)
    assert math.isclose(abs(lean), math.radians(friction))
    fmap = fam.fence_map(0)
    d_lo, d_hi = fam.distance_bounds[0]
    rng = np.random.default_rng(int(fraction * 10) + int(friction))
    for theta in rng.uniform(0, 2 * math.pi, 14):
        lo, hi = fmap.band(theta)
        for dist in (d_lo, 0.5 * (d_lo + d_hi), d_hi):
            out = _simulate_bounds_ode(part, theta - psi, dist, fraction, lean) + psi
            o = lo + (out - lo) % (2 * math.pi)
            assert o <= hi + 1e-6 or o >= lo + 2 * math.pi - 1e-6, (theta, dist, lo, hi, out)


def test_a_leaning_force_shifts_the_unstable_orientations_by_the_lean():
    lean = math.radians(6)
    plain, leaning = push_function(RECT), push_function(RECT, lean)
    shifted = np.sort(np.mod(plain.unstable + lean, plain.period))
    assert np.sort(leaning.unstable) == pytest.approx(shifted)
    # The stable edges stay the flush angles (geometry), only their basins move.
    assert np.sort(np.mod(leaning.stable, math.pi)) == pytest.approx(
        np.sort(np.mod(plain.stable, math.pi))
    )


def test_ideal_fence_map_is_the_push_function():
    conveyor = Conveyor()
    psi = conveyor.push_angle("left", math.radians(30))
    fmap = fence_family(RECT, conveyor, [Fence(psi, "left", None)]).fence_map(0)
    pf = push_function(RECT)
    for theta in np.linspace(0.05, math.pi - 0.05, 40):
        rel = theta - psi
        if (
            np.min(np.abs(np.mod(rel - pf.unstable + 0.5 * math.pi, math.pi) - 0.5 * math.pi))
            < 0.01
        ):
            continue
        lo, hi = fmap.band(theta)
        assert lo == pytest.approx(hi)
        assert math.isclose(
            lo % math.pi, (float(pf(rel)) + psi) % math.pi, abs_tol=1e-9
        ) or math.isclose(
            abs(lo % math.pi - (float(pf(rel)) + psi) % math.pi), math.pi, abs_tol=1e-9
        )
