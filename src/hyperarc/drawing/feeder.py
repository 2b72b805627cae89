"""The fence parts feeder seen from above, with simulated parts (seed V, Fig. 12).

`draw_feeder` draws the belt (its direction arrowed), each fence placed by
`hyperarc.manipulation.fences.feeder_layout` with its number, side and push angle, and the
outlines of parts simulated through the feeder
(`hyperarc.manipulation.fences.push.simulate_feeder_paths`)
from a few initial orientations, one colour per initial orientation; the final band is stated
in the title. The picture goes through `write_with`, so a failure leaves no partial file.

Call it from a CLI as::

    draw_feeder("feeder.png", part, design.fences, design.conveyor,
                final_orientation=design.final_orientation)

Only ``path``, ``part`` and ``fences`` are required.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Patch

from hyperarc.drawing.figures import image_format, save_figure
from hyperarc.fileio.output import write_with
from hyperarc.manipulation.fences.conveyor import Conveyor, Fence, feeder_layout, fence_normal
from hyperarc.manipulation.fences.push import simulate_feeder_paths
from hyperarc.manipulation.fences.supports import SupportBatch
from hyperarc.manipulation.geometry import Part

if TYPE_CHECKING:
    from hyperarc.manipulation.fences.feeder import FeederDesign

_COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2")


@dataclass(frozen=True)
class FeederPicture:
    """One picture of a designed feeder: its file name, its caption and how it is drawn.

    Parameters
    ----------
    file : str
        The picture's file name.
    caption : str
        What it shows.
    draw : callable
        ``draw(path)`` writes it to `path`.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import hyperarc
    >>> from hyperarc.manipulation.fences.feeder import design_feeder
    >>> design = design_feeder(hyperarc.load(hyperarc.example("rectangle.yaml")))
    >>> tree = feeder_pictures(design)[2]
    >>> tree.file, tree.caption
    ('feeder_search_tree.png', 'fence-sequence search tree')
    >>> path = pathlib.Path(tempfile.mkdtemp()) / tree.file
    >>> _ = tree.draw(path)
    >>> path.read_bytes()[:4]
    b'\x89PNG'
    """

    file: str
    caption: str
    draw: Callable[[Path], object]


def feeder_pictures(design: FeederDesign) -> list[FeederPicture]:
    """The feeder's picture set, decided once for `hyperarc feeder --draw` and the feeder
    report: the first fence's map, the product of the first two maps, the search tree and the
    layout on the belt with simulated parts (in that order; a map only when the design has
    that many fences).

    Parameters
    ----------
    design : FeederDesign
        The feeder (`design_feeder`).

    Returns
    -------
    list of FeederPicture
        The pictures, not drawn yet.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import hyperarc
    >>> from hyperarc.manipulation.fences.feeder import design_feeder
    >>> design = design_feeder(hyperarc.load(hyperarc.example("rectangle.yaml")))
    >>> len(design.fences), [picture.file for picture in feeder_pictures(design)]
    (2, ['configmap_fence1.png', 'configmap_product.png',
         'feeder_search_tree.png', 'feeder_layout.png'])
    """
    from hyperarc.drawing.configmap import draw_fence_map, draw_map_product, draw_search_tree

    maps = list(design.fence_maps())
    pictures = []
    if maps:
        pictures.append(
            FeederPicture(
                "configmap_fence1.png",
                "configuration map of fence 1",
                lambda path: draw_fence_map(maps[0], path),
            )
        )
    if len(maps) >= 2:
        pictures.append(
            FeederPicture(
                "configmap_product.png",
                "product of the maps of fences 1 and 2",
                lambda path: draw_map_product(maps[0], maps[1], path, cells=720),
            )
        )
    title = f"{design.part.name}: fence-sequence search"
    pictures.append(
        FeederPicture(
            "feeder_search_tree.png",
            "fence-sequence search tree",
            lambda path: draw_search_tree(design.search, path, title=title),
        )
    )
    pictures.append(
        FeederPicture(
            "feeder_layout.png",
            "fence layout on the belt, with simulated parts",
            lambda path: draw_feeder(
                path,
                design.part,
                design.fences,
                design.conveyor,
                final_orientation=design.final_orientation,
            ),
        )
    )
    return pictures


def draw_feeder(
    path: str | os.PathLike[str],
    part: Part,
    fences: Sequence[Fence],
    conveyor: Conveyor | None = None,
    *,
    initial_orientations: Sequence[float] | None = None,
    final_orientation: tuple[float, float] | None = None,
    supports: SupportBatch | None = None,
    outlines_per_fence: int = 5,
    title: str | None = None,
) -> None:
    """Draw the feeder from above with simulated part outlines and save it to ``path``.

    ``fences`` in the order the part meets them (e.g. ``design.fences``); ``conveyor`` defaults
    to ``Conveyor()``; ``initial_orientations`` (radians) default to four spread over the full
    turn; ``supports`` (one distribution, or one per initial orientation) default to a uniform
    pressure over the footprint; ``final_orientation`` (radians, ``[low, high]``) is quoted in
    the title.

    Parameters
    ----------
    path : str or path-like
        Where to write the picture.
    part : Part
        The part.
    fences : sequence of Fence
        The fences, in belt order.
    conveyor : Conveyor, optional
        The belt and its friction.
    initial_orientations : sequence of float, optional
        The simulated parts' orientations on the belt (radians).
    final_orientation : (float, float), optional
        The promised outcome, quoted in the title.
    supports : SupportBatch, optional
        The parts' support distributions.
    outlines_per_fence : int, optional
        Part outlines drawn along each fence.
    title : str, optional
        The picture's title.

    Raises
    ------
    ValueError
        `fences` is empty.

    Examples
    --------
    Two rectangles, at 10 and 100 degrees, along one 300-unit fence:

    >>> import math, pathlib, tempfile
    >>> import hyperarc
    >>> from hyperarc.manipulation.fences import Conveyor, Fence
    >>> rectangle = hyperarc.load(hyperarc.example("rectangle.yaml"))
    >>> conveyor = Conveyor()
    >>> fence = Fence(conveyor.push_angle("left", math.radians(30)), "left", 300.0)
    >>> picture = pathlib.Path(tempfile.mkdtemp()) / "feeder.png"
    >>> draw_feeder(picture, rectangle, [fence], conveyor,
    ...             initial_orientations=[math.radians(10), math.radians(100)])
    >>> picture.read_bytes()[:4]
    b'\x89PNG'
    """
    conveyor = conveyor or Conveyor()
    if not fences:
        raise ValueError("a feeder needs at least one fence to draw")
    if initial_orientations is None:
        initial_orientations = tuple(np.linspace(0.0, 2.0 * math.pi, 4, endpoint=False) + 0.3)
    starts = initial_orientations
    poses = simulate_feeder_paths(part, fences, conveyor, starts, supports, outlines_per_fence)
    segments = feeder_layout(part, fences, conveyor)
    frame = _BeltFrame.around(conveyor, segments, poses, part.radius)

    def writer(tmp: Path) -> None:
        fig, _ = _feeder_figure(part, frame, segments, poses, starts, title, final_orientation)
        save_figure(fig, tmp, image_format(path), dpi=130)

    write_with(path, writer)


def _feeder_figure(
    part: Part,
    frame: _BeltFrame,
    segments: Sequence[Any],
    poses: Sequence[Any],
    starts: Sequence[float],
    title: str | None,
    final_orientation: tuple[float, float] | None,
) -> tuple[Any, Any]:
    """The feeder's figure and axes, not saved (tests measure where its pieces lie)."""
    fig, ax = plt.subplots(figsize=(11, 5.5))
    frame.draw(ax)
    _draw_fences(ax, segments, part.radius)
    _draw_parts(ax, part, poses, starts, len(segments))
    ax.set_title(_heading(part, title, final_orientation), fontsize=10)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xticks([])
    ax.set_yticks([])
    return fig, ax


@dataclass(frozen=True)
class _BeltFrame:
    """The stretch of belt drawn: its direction, the across direction and the extents along
    (``b``) and across (``c``) it, a margin of part radii ``a`` around fences and parts."""

    belt: np.ndarray
    across: np.ndarray
    b_lo: float
    b_hi: float
    c_lo: float
    c_hi: float
    a: float

    @classmethod
    def around(
        cls, conveyor: Conveyor, segments: Sequence[Any], poses: Sequence[Any], a: float
    ) -> _BeltFrame:
        belt = conveyor.belt_direction()
        across = np.array([-belt[1], belt[0]])
        points = [np.asarray(p) for seg in segments for p in (seg.upstream, seg.downstream)]
        points += [c for track in poses for _, c in track]
        cloud = np.array(points)
        along_span = cloud @ belt
        across_span = cloud @ across
        return cls(
            belt,
            across,
            along_span.min() - 3 * a,
            along_span.max() + 2 * a,
            across_span.min() - 2 * a,
            across_span.max() + 2 * a,
            a,
        )

    def draw(self, ax: Any) -> None:
        """The belt as a grey band with its direction arrowed."""
        belt, across, a = self.belt, self.across, self.a
        corners = np.array(
            [
                self.b_lo * belt + self.c_lo * across,
                self.b_hi * belt + self.c_lo * across,
                self.b_hi * belt + self.c_hi * across,
                self.b_lo * belt + self.c_hi * across,
            ]
        )
        ax.add_patch(plt.Polygon(corners, closed=True, facecolor="#f1f1ec", edgecolor="#888"))
        start = (self.b_lo + a) * belt + (self.c_hi - 0.8 * a) * across
        ax.annotate(
            "belt",
            xy=start + 4 * a * belt,
            xytext=start,
            arrowprops={"arrowstyle": "-|>", "color": "#666"},
            color="#666",
            va="center",
        )


def _draw_fences(ax: Any, segments: Sequence[Any], a: float) -> None:
    """Each fence as a thick segment, labelled with its number, side, push angle and length."""
    for k, seg in enumerate(segments, start=1):
        u = np.asarray(seg.upstream)
        d = np.asarray(seg.downstream)
        ax.plot([u[0], d[0]], [u[1], d[1]], color="#222", linewidth=3.5, solid_capstyle="butt")
        f = seg.fence
        normal = fence_normal(f.push_angle)
        label_at = 0.5 * (u + d) - 1.2 * a * normal
        length = "ideal" if f.length is None else f"L={f.length:.3g}"
        ax.text(
            label_at[0],
            label_at[1],
            f"{k}: {f.side}\n\u03c8={math.degrees(f.push_angle):.1f}\u00b0, {length}",
            ha="center",
            va="center",
            fontsize=8,
            bbox={"boxstyle": "round", "facecolor": "white", "edgecolor": "#aaa"},
        )


def _draw_parts(
    ax: Any,
    part: Part,
    poses: Sequence[Any],
    initial_orientations: Sequence[float],
    fences: int,
) -> None:
    """Each simulated part's track and outlines, one colour per initial orientation.

    Once the fences have oriented the parts alike their outlines and tracks lie on top of each
    other, and drawn translucent one over another the colours blended into grey and olive that
    match no legend entry. Where outlines coincide (`_coinciding`) they are drawn once per part
    in opaque dashes that take turns along the outline, so each part's colour shows."""
    groups = _coinciding(part, poses)
    colours = [_COLOURS[s % len(_COLOURS)] for s in range(len(poses))]
    for i in range(len(poses[0]) - 1 if poses else 0):
        # A stretch of track is shared when its parts coincide at both of its ends.
        for shared in _refine(groups[i], groups[i + 1]):
            stretch = np.array([[poses[s][i][1], poses[s][i + 1][1]] for s in shared])
            alone = {"linewidth": 0.7, "alpha": 0.6}
            for k, s in enumerate(shared):
                ax.plot(
                    stretch[k, :, 0],
                    stretch[k, :, 1],
                    color=colours[s],
                    **(
                        alone if len(shared) == 1 else {"linewidth": 1.0, **_dashes(k, len(shared))}
                    ),
                )
    last = len(poses[0]) - 1 if poses else 0
    for i, coinciding in enumerate(groups):
        # Filled where the part comes in and goes out, outlines in between.
        ends = i in (0, last)
        for group in coinciding:
            for k, s in enumerate(group):
                theta, centre = poses[s][i]
                outline = part.outline_at(theta, (float(centre[0]), float(centre[1])))
                if len(group) == 1:
                    style = {
                        "facecolor": colours[s] if ends else "none",
                        "alpha": 0.45 if ends else 0.5,
                        "linewidth": 1.2 if ends else 0.6,
                    }
                else:
                    # A translucent fill per part would blend again: one light fill, the
                    # parts' colours on the dashed edge.
                    style = {
                        "facecolor": "white" if ends and k == 0 else "none",
                        "linewidth": 1.6 if ends else 1.0,
                        **_dashes(k, len(group)),
                    }
                ax.add_patch(plt.Polygon(outline, closed=True, edgecolor=colours[s], **style))
    handles = [
        Patch(
            facecolor=colours[s],
            edgecolor=colours[s],
            alpha=0.45,
            label=f"\u03b8\u2080 = {math.degrees(initial_orientations[s]):.0f}\u00b0",
        )
        for s in range(len(poses))
    ]
    # Below the axes, in one row: inside them the legend lay across the belt's frame, and
    # where the parts leave the belt (lower right) it covered them. Patches of their own: the
    # first outline of a part may be a dashed one.
    ax.legend(
        handles=handles,
        loc="upper center",
        bbox_to_anchor=(0.5, -0.01),
        ncol=min(len(poses), 6),
        fontsize=8,
        frameon=False,
    )
    note = _coincidence_note(groups, fences)
    if note:
        ax.text(
            0.5,
            -0.08,
            note,
            transform=ax.transAxes,
            ha="center",
            va="top",
            fontsize=8,
            color="#444",
        )


def _dashes(k: int, count: int) -> dict[str, Any]:
    """Matplotlib line keywords for the `k`-th of `count` coinciding lines: opaque dashes of
    one length with gaps for the others, each shifted by one dash, so the colours take turns
    along the line."""
    dash = 4.0
    return {"alpha": 1.0, "linestyle": (k * dash, (dash, (count - 1) * dash))}


def _coinciding(part: Part, poses: Sequence[Any], tolerance: float = 0.02) -> list[list[list[int]]]:
    """Per pose (index along the tracks), the simulated parts grouped by where they are: two
    parts are together when every corner of one outline lies within `tolerance` part radii of
    a corner of the other (corners as a set, so a symmetric part turned by its period counts
    as the same). Groups in order of their first part, parts in order within a group."""
    limit = tolerance * part.radius
    per_pose: list[list[list[int]]] = []
    for i in range(len(poses[0]) if poses else 0):
        outlines = [
            np.asarray(part.outline_at(theta, (float(c[0]), float(c[1]))))
            for theta, c in (poses[s][i] for s in range(len(poses)))
        ]
        groups: list[list[int]] = []
        for s, outline in enumerate(outlines):
            for group in groups:
                other = outlines[group[0]]
                gaps = np.linalg.norm(outline[:, None, :] - other[None, :, :], axis=2)
                if max(gaps.min(axis=1).max(), gaps.min(axis=0).max()) <= limit:
                    group.append(s)
                    break
            else:
                groups.append([s])
        per_pose.append(groups)
    return per_pose


def _refine(here: list[list[int]], there: list[list[int]]) -> list[list[int]]:
    """The parts together at both of two poses, grouped (groups in order of first part)."""
    where = {s: g for g, group in enumerate(there) for s in group}
    refined: dict[tuple[int, int], list[int]] = {}
    for g, group in enumerate(here):
        for s in group:
            refined.setdefault((g, where[s]), []).append(s)
    return sorted(refined.values())


def _coincidence_note(groups: list[list[list[int]]], fences: int) -> str | None:
    """The line under the legend saying how coinciding traces are drawn and from which fence
    on every part shares one (`fences` fences, the same number of poses along each and one
    past the last), or None when no two parts ever coincide."""
    if all(len(group) == 1 for coinciding in groups for group in coinciding):
        return None
    note = "coinciding parts: outlines and tracks dashed in each part's colour in turn"
    # The first pose from which on every pose holds a single group.
    together = len(groups)
    while together > 0 and len(groups[together - 1]) == 1:
        together -= 1
    if len(groups[0][0]) > 1 or together == len(groups):
        return note
    per_fence = max(1, (len(groups) - 1) // max(1, fences))
    fence, along = divmod(together, per_fence)
    if fence >= fences:
        where = "past the last fence"
    elif along == 0:
        where = f"from fence {fence + 1} on"
    else:
        where = f"by the end of fence {fence + 1}"
    return f"{note}; all {len(groups[-1][0])} together {where}"


def _heading(part: Part, title: str | None, final_orientation: tuple[float, float] | None) -> str:
    heading = title or f"Fence feeder for '{part.name}' (simulated, quasi-static)"
    if final_orientation is not None:
        lo, hi = (math.degrees(v) for v in final_orientation)
        heading += f" \u2014 final orientation [{lo:.1f}\u00b0, {hi:.1f}\u00b0]"
        if part.symmetry_order > 1:
            heading += f" mod {math.degrees(part.period):.0f}\u00b0"
    return heading


__all__ = ["FeederPicture", "draw_feeder", "feeder_pictures"]
