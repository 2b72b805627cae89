"""Pictures for peg insertion (seed Figs. 8 and 9) and for squeeze / push-grasp plans.

`draw_cspace` draws the configuration space of the peg (the C-space obstacle of surface, chamfers
and hole), a start point with its velocity cone and the paths of a few directions of the cone
(Fig. 8). `draw_map` draws the configuration map x0 -> final x from the mechanics with its
output bands, input bands and the dotted rectangles of the rectangularised map (Fig. 9).
`draw_squeeze_plan` draws the diameter (and radius) function, the action's step function and
the code sets along the plan.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Polygon as PolygonPatch
from matplotlib.patches import Rectangle, Wedge

from hyperarc.manipulation import grasp as sq
from hyperarc.manipulation import peg as pegmod
from hyperarc.manipulation.geometry import Part, diameter_function, radius_function

COLOURS = {
    pegmod.MISSED_LEFT: "#1f77b4",
    pegmod.INSERTED: "#2ca02c",
    pegmod.MISSED_RIGHT: "#d62728",
}


def _obstacle_patch(setup: pegmod.PegSetup, top: float) -> PolygonPatch:
    poly = setup.boundary().copy()
    poly[0, 1] = poly[-1, 1] = top
    bottom = -setup.hole_depth - 0.4
    span = setup.half_span
    outline = [(-span - 0.3, top), *map(tuple, poly), (span + 0.3, top)]
    outline += [(span + 0.3, bottom), (-span - 0.3, bottom)]
    return PolygonPatch(outline, closed=True, facecolor="#bbbbbb", edgecolor="#333333", lw=1.2)


def draw_cspace(
    setup: pegmod.PegSetup,
    move: pegmod.CompliantMove,
    path: str | Path,
    starts: tuple[float, ...] | None = None,
) -> None:
    """Fig. 8: C-space of the peg with a velocity cone and sample paths from each start."""
    if starts is None:
        symbolic = pegmod.peg_map(setup, move, grid=61)
        band = next((b for b in symbolic.inputs if len(symbolic.codes(b)) > 1), None)
        starts = (0.5 * sum(pegmod.ends(band)),) if band else (0.0,)
    z0 = move.start_height
    top = z0 + 0.5
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    ax.add_patch(_obstacle_patch(setup, top))
    for x0 in starts:
        lo, hi = move.direction - move.cone, move.direction + move.cone
        # the cone: a wedge about the commanded direction (matplotlib angles from +x, degrees)
        centre = math.degrees(-math.pi / 2 + move.direction)
        ax.add_patch(
            Wedge((x0, z0), z0, centre - math.degrees(move.cone),
                  centre + math.degrees(move.cone), color="#f0c05a", alpha=0.35, lw=0)
        )  # fmt: skip
        for theta in np.linspace(lo, hi, 9):
            rest = pegmod.simulate_direction(setup, x0, z0, float(theta), keep_path=True)
            xs, zs = zip(*rest.path, strict=True)
            ax.plot(xs, zs, color=COLOURS[rest.label], lw=1.0, alpha=0.9)
            ax.plot(xs[-1], zs[-1], "o", color=COLOURS[rest.label], ms=3)
        ax.plot([x0], [z0], "ks", ms=5)
        ax.annotate(f"x0 = {x0:+.2f}", (x0, z0), textcoords="offset points", xytext=(6, 6))
    c, h = setup.clearance, setup.chamfer
    ax.annotate("hole (C-space slot, width 2c)", (0, -setup.hole_depth), ha="center",
                va="top", textcoords="offset points", xytext=(0, -4), fontsize=8)  # fmt: skip
    ax.set_xlim(-setup.half_span - 0.3, setup.half_span + 0.3)
    ax.set_ylim(-setup.hole_depth - 0.4, top)
    ax.set_aspect("equal")
    ax.set_xlabel("x (peg reference point)")
    ax.set_ylabel("z")
    ax.set_title(
        f"Peg insertion in C-space: c = {c:g}, chamfer {h:g}, mu = {setup.mu:g}, "
        f"cone +-{math.degrees(move.cone):g} deg about {math.degrees(move.direction):+g} deg",
        fontsize=9,
    )
    handles = [plt.Line2D([], [], color=col, label=lab) for lab, col in COLOURS.items()]
    ax.legend(handles=handles, loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120, format="png")
    plt.close(fig)


def draw_map(
    setup: pegmod.PegSetup,
    move: pegmod.CompliantMove,
    symbolic: pegmod.PegMap,
    path: str | Path,
    samples: int = 160,
) -> None:
    """Fig. 9: the map x0 -> final x, its bands and the dotted rectangularisation."""
    span = setup.half_span
    fig, ax = plt.subplots(figsize=(6.2, 5.6))
    for x0 in np.linspace(-span + 1e-6, span - 1e-6, samples):
        for a, b, label in pegmod.final_positions(setup, move, float(x0)).intervals:
            ax.plot([x0, x0], [a, b + 1e-3], color=COLOURS[label], lw=1.4, solid_capstyle="butt")
    for k, band in enumerate(symbolic.inputs):
        low, high = pegmod.ends(band)
        for out in symbolic.outputs:
            if out.label in symbolic.codes(band):
                out_low, out_high = pegmod.ends(out)
                ax.add_patch(
                    Rectangle((low, out_low - 0.03), high - low,
                              out_high - out_low + 0.06, fill=False, ls=":", lw=1.2,
                              edgecolor="#333333")
                )  # fmt: skip
        ax.axvline(high, color="#999999", lw=0.5)
        ax.text(0.5 * (low + high), -span - 0.25, f"A{k + 1}", ha="center", va="top")
    for out in symbolic.outputs:
        out_low, out_high = pegmod.ends(out)
        ax.text(span + 0.1, 0.5 * (out_low + out_high), str(out.label), va="center", fontsize=8,
                color=COLOURS[str(out.label)])  # fmt: skip
    ax.set_xlim(-span, span)
    ax.set_ylim(-span - 0.6, span)
    ax.set_xlabel("initial x0")
    ax.set_ylabel("final x")
    ax.set_title(
        f"Configuration map: {len(symbolic.inputs)} input bands, "
        f"{len(symbolic.outputs)} output bands",
        fontsize=10,
    )
    fig.tight_layout()
    fig.savefig(path, dpi=120, format="png")
    plt.close(fig)


# Actions pictured with the part between the jaws; longer plans show the first ones and the last.
MAX_ACTION_PANELS = 5
_JAW = "#555555"


def _gripper_panel(
    ax: plt.Axes, part: Part, orientations: list[float], title: str, push: bool
) -> None:
    """The part, turned to each possible orientation after an action, between the jaws
    (parallel to the gripper's y axis, closing along x)."""
    hull = part.hull_about_com
    ring = np.asarray(part.vertices, dtype=float) - np.asarray(part.center_of_mass)
    reach = float(np.max(np.hypot(hull[:, 0], hull[:, 1])))
    colours = plt.get_cmap("tab10")
    half = 0.0
    for k, theta in enumerate(orientations):
        c, s_ = math.cos(theta), math.sin(theta)
        turned_ring = ring @ np.array([[c, s_], [-s_, c]])
        turned_hull = hull @ np.array([[c, s_], [-s_, c]])
        half = max(half, float(np.max(np.abs(turned_hull[:, 0]))))
        alpha = 0.55 if len(orientations) > 1 else 0.9
        ax.add_patch(
            PolygonPatch(
                turned_ring,
                closed=True,
                facecolor=colours(k % 10),
                alpha=alpha * 0.5,
                edgecolor=colours(k % 10),
                lw=1.5,
            )
        )
    ax.plot([0], [0], "+", color="#c0392b", ms=8, mew=1.5)
    for side in (-1, 1):
        x = side * (half + 0.04 * reach)
        ax.add_patch(
            Rectangle(
                (x if side > 0 else x - 0.12 * reach, -1.15 * reach),
                0.12 * reach,
                2.3 * reach,
                color=_JAW,
            )
        )
        ax.annotate(
            "",
            xy=(x - side * 0.02 * reach, 1.3 * reach),
            xytext=(x + side * 0.3 * reach, 1.3 * reach),
            arrowprops={"arrowstyle": "->", "color": _JAW, "lw": 1.2},
        )
    if push:
        ax.text(0, -1.45 * reach, "push, then squeeze", ha="center", fontsize=7, color=_JAW)
    ax.set_xlim(-1.6 * reach, 1.6 * reach)
    ax.set_ylim(-1.6 * reach, 1.5 * reach)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(title, fontsize=8)


def draw_squeeze_plan(part: Part, plan: sq.OrientingPlan, path: str | Path) -> None:
    """The plan with the part in the gripper after each action (every orientation still
    possible, overlaid), then the diameter and radius functions, the action's step function
    and the possible orientations along the plan; angles in degrees, as the CLI prints them."""
    f = sq.action_function(part, plan.action)
    theta = np.linspace(0, 2 * math.pi, 1441)
    deg = np.degrees(theta)
    steps = list(range(len(plan.code_sets)))
    if len(steps) > MAX_ACTION_PANELS:
        steps = [*steps[: MAX_ACTION_PANELS - 1], steps[-1]]
    fig = plt.figure(figsize=(max(7.5, 1.9 * len(steps)), 9.5))
    grid = fig.add_gridspec(4, len(steps), height_ratios=[1.25, 1, 1, 1])
    heading = 0.0
    turns = [math.degrees(b) for b in plan.rotations]
    for column, k in enumerate(steps):
        heading = sum(turns[: k + 1])
        ax = fig.add_subplot(grid[0, column])
        outcomes = sorted(f.values[i] % f.period for i in plan.code_sets[k])
        ax_title = (
            f"action {k + 1}: turn {turns[k]:.2f}°\n(gripper at {heading % 360:.2f}°), "
            f"{len(outcomes)} possible"
        )
        _gripper_panel(ax, part, outcomes, ax_title, push=plan.action != "squeeze")
    top = fig.add_subplot(grid[1, :])
    top.plot(deg, diameter_function(part, theta), label="diameter d")
    top.plot(deg, radius_function(part, theta), label="radius r")
    top.legend(fontsize=8)
    top.set_ylabel("length (part units)")
    top.set_title(
        f"{plan.action}: {plan.length} action(s), final orientation "
        f"{math.degrees(plan.final_orientation) % 360:.2f}° (part vs gripper)",
        fontsize=10,
    )
    middle = fig.add_subplot(grid[2, :])
    values = [math.degrees(f(t) % (2 * math.pi)) for t in theta]
    middle.plot(deg, values, ".", ms=1.5)
    middle.set_ylabel("after action (deg)")
    for b in f.boundaries:
        for k in range(round(2 * math.pi / f.period)):
            middle.axvline(math.degrees(b + k * f.period), color="#bbbbbb", lw=0.6)
    for ax in (top, middle):
        ax.set_xlim(0, 360)
        ax.set_xticks(range(0, 361, 45))
    middle.set_xlabel("part orientation θ relative to the gripper (deg)")
    bottom = fig.add_subplot(grid[3, :])
    for depth, codes in enumerate(plan.code_sets):
        ys = [math.degrees(f.values[i] % f.period) for i in codes]
        bottom.plot([depth] * len(ys), ys, "o")
    bottom.set_xlim(-0.5, len(plan.code_sets) - 0.5)
    bottom.set_xticks(range(len(plan.code_sets)), [str(k + 1) for k in range(len(plan.code_sets))])
    bottom.set_xlabel("after action")
    bottom.set_ylabel("possible orientations (deg)")
    fig.tight_layout()
    fig.savefig(path, dpi=110, format="png")
    plt.close(fig)
