"""The report object of a part: its fence feeder design with pictures (seed V, Figs. 10-12).

The part, the shortest fence sequence that aligns it, each fence's configuration map (the
first one, and the product of the first two), the fence layout on the belt with simulated
parts, the design search tree, and a histogram of the final orientations of parts simulated
through the feeder from random orientations on random supports (the predicted final band
shaded), with how many ended inside it.
"""

from __future__ import annotations

import io
import math
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from hyperarc.errors import check_callable, check_type
from hyperarc.manipulation.fences.feeder import FeederDesign, NoDesign
from hyperarc.manipulation.fences.verify import DEFAULT_TOLERANCE, arc_excess, feeder_outcomes
from hyperarc.manipulation.geometry import Part
from hyperarc.progress import StageProgress, stage
from hyperarc.report.assembly import Picture, page_text, picture_from_bytes
from hyperarc.report.html import feeder_page
from hyperarc.sensorless.feeder import FeederDesignReport

# Simulated outcomes within this angle (radians) of the final band count as inside: the
# simulator integrates with a finite step; the same margin as `hyperarc simulate`'s checks.
OUTCOME_TOLERANCE = DEFAULT_TOLERANCE
HISTOGRAM_BIN_DEG = 2.0


@dataclass(frozen=True)
class FenceRow:
    number: int
    side: str
    push_angle_deg: float
    length: float | None


@dataclass(frozen=True)
class Outcomes:
    """Final orientations of simulated parts: how many, and how many in the final band."""

    samples: int
    inside: int
    seed: int


@dataclass(frozen=True)
class FeederReport:
    """Everything the part page shows.

    `feeder_report` builds it from a designed feeder (it simulates the parts and draws the
    pictures, which takes seconds); ``html()`` is the page, ``as_dict()`` its summary.

    Attributes
    ----------
    title : str
        The part's name.
    source : str
        The input's name.
    vertices : int
        Vertices of the part's outline.
    hull : int
        Vertices of its convex hull.
    radius : float
        The part's radius about its centre of mass.
    symmetry : int
        The order of its rotational symmetry.
    fences : tuple of FenceRow
        The fences in belt order: number, side, push angle (degrees) and length.
    final_deg : tuple of float
        The band of final orientations the design predicts, in degrees.
    tolerance_deg : float
        The design's tolerance, in degrees.
    excluded_fraction : float
        The share of starting orientations the design does not guarantee.
    search_nodes : int
        Nodes of the fence-sequence search tree.
    seconds : float
        Time taken by the design.
    outcomes : Outcomes
        The simulated parts: how many, how many ended in the final band, the seed.
    pictures : tuple of Picture
        The pictures the page inlines.
    warnings : tuple of str
        What building the report warned of, one line each.
    written : str, optional
        The page's file, once `build_report` wrote it (``out``).

    Examples
    --------
    The rectangle's design (``hyperarc.example("rectangle.yaml")``), built by hand without
    its pictures:

    >>> report = FeederReport(
    ...     title="rectangle", source="rectangle.yaml", vertices=4, hull=4, radius=22.36,
    ...     symmetry=2, fences=(FenceRow(1, "left", 190.0, 223.6),
    ...     FenceRow(2, "right", 162.7, 223.6)), final_deg=(72.7, 72.7), tolerance_deg=5.0,
    ...     excluded_fraction=0.0044, search_nodes=4, seconds=0.3,
    ...     outcomes=Outcomes(samples=10, inside=10, seed=0), pictures=())
    >>> [(f["side"], f["push_angle_deg"]) for f in report.as_dict()["fences"]]
    [('left', 190.0), ('right', 162.7)]
    >>> report.as_dict()["outcomes"]
    {'samples': 10, 'inside': 10, 'seed': 0}
    """

    title: str
    source: str
    vertices: int
    hull: int
    radius: float
    symmetry: int
    fences: tuple[FenceRow, ...]
    final_deg: tuple[float, float]
    tolerance_deg: float
    excluded_fraction: float
    search_nodes: int
    seconds: float
    outcomes: Outcomes
    pictures: tuple[Picture, ...]
    # What building the report warned of, one line each (`build_report`).
    warnings: tuple[str, ...] = ()

    # The page's file, once written (`build_report`'s ``out``).
    written: str | None = None

    def text(self) -> str:
        """What ``hyperarc report`` prints (`page_text`)."""
        return page_text(self.written, self.summary())

    def html(self) -> str:
        """The self-contained HTML page (`render_feeder_report`)."""
        return render_feeder_report(self)

    def summary(self) -> str:
        """One line of what the page holds: none beyond its name (`hyperarc report` prints
        ``wrote FILE``)."""
        return ""

    def as_dict(self) -> dict[str, Any]:
        """The page's summary as a JSON document (`REPORT_SCHEMA`, kind ``part``): the part,
        the fences, the final band, the simulated outcome, what was drawn and the warnings."""
        return {
            "kind": "part",
            "title": self.title,
            "source": self.source,
            "vertices": self.vertices,
            "hull": self.hull,
            "radius": self.radius,
            "symmetry": self.symmetry,
            "fences": [
                {
                    "number": f.number,
                    "side": f.side,
                    "push_angle_deg": f.push_angle_deg,
                    "length": f.length,
                }
                for f in self.fences
            ],
            "final_deg": list(self.final_deg),
            "tolerance_deg": self.tolerance_deg,
            "excluded_fraction": self.excluded_fraction,
            "search_nodes": self.search_nodes,
            "seconds": round(self.seconds, 3),
            "outcomes": {
                "samples": self.outcomes.samples,
                "inside": self.outcomes.inside,
                "seed": self.outcomes.seed,
            },
            "pictures": [p.caption for p in self.pictures],
            "warnings": list(self.warnings),
        }


def _png(draw: Callable[[Path], object]) -> bytes:
    """Run a drawing function that writes a PNG file and return the file's bytes."""
    with tempfile.TemporaryDirectory(prefix="hyperarc-report-") as folder:
        path = Path(folder) / "picture.png"
        draw(path)
        return path.read_bytes()


def _figure_png(figure: object) -> bytes:
    import matplotlib.pyplot as plt

    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=110, bbox_inches="tight")  # type: ignore[attr-defined]
    plt.close(figure)  # type: ignore[arg-type]
    return buffer.getvalue()


def _part_picture(part: Part) -> bytes:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ring = np.asarray((*part.vertices, part.vertices[0]), dtype=float)
    hull = np.vstack([part.hull, part.hull[:1]])
    fig, ax = plt.subplots(figsize=(4.2, 4.2))
    ax.fill(ring[:, 0], ring[:, 1], color="#d6e4f0", edgecolor="#1f4e79", linewidth=2)
    ax.plot(hull[:, 0], hull[:, 1], color="#888", linestyle="--", linewidth=1, label="convex hull")
    cx, cy = part.center_of_mass
    ax.plot([cx], [cy], marker="+", markersize=14, mew=2, color="#c0392b", label="centre of mass")
    ax.set_aspect("equal")
    ax.set_title(f"{part.name}: {len(part.vertices)} vertices")
    ax.legend(loc="best", fontsize=8)
    ax.grid(alpha=0.3)
    return _figure_png(fig)


def _histogram(design: FeederDesign, final: np.ndarray) -> bytes:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    degrees = np.degrees(np.mod(final, 2 * math.pi))
    bins = np.arange(0.0, 360.0 + HISTOGRAM_BIN_DEG, HISTOGRAM_BIN_DEG)
    fig, ax = plt.subplots(figsize=(7.5, 3.2))
    period = math.degrees(design.part.period)
    lo, hi = (math.degrees(v) for v in design.final_orientation)
    for k in range(round(360.0 / period)):
        # The band repeats with the part's symmetry period; at least the bin's width shows.
        start = (lo + k * period) % 360.0
        width = max(hi - lo, HISTOGRAM_BIN_DEG)
        ax.axvspan(
            start - HISTOGRAM_BIN_DEG / 2,
            start + width,
            color="#f5b7b1",
            alpha=0.7,
            label="predicted final band" if k == 0 else None,
        )
    ax.hist(degrees, bins=bins.tolist(), color="#1f4e79")
    ax.set_xlim(0, 360)
    ax.set_xticks(np.arange(0, 361, 45))
    ax.set_xlabel("final orientation (deg)")
    ax.set_ylabel("parts")
    ax.set_title(f"{len(final)} simulated parts after {len(design.fences)} fences")
    ax.legend(loc="upper right", fontsize=8)
    return _figure_png(fig)


def _pictures(feeder: FeederDesignReport, design: FeederDesign, final: np.ndarray) -> list[Picture]:
    """The page's pictures, in order: the part, the feeder's picture set
    (`FeederDesignReport.pictures`, as `feeder --draw` writes it) with the histogram of
    `final` orientations before the search tree."""
    drawn = {p.file: picture_from_bytes(p.caption, _png(p.draw)) for p in feeder.pictures()}
    search = drawn.pop("feeder_search_tree.png")
    return [
        picture_from_bytes("the part", _part_picture(design.part)),
        *drawn.values(),
        picture_from_bytes("simulated final orientations", _histogram(design, final)),
        search,
    ]


def feeder_report(
    feeder: FeederDesignReport,
    *,
    source: str = "",
    samples: int = 1000,
    seed: int = 0,
    progress: StageProgress | None = None,
) -> FeederReport:
    """The page of a designed feeder: `samples` parts simulated through it from random
    orientations (`feeder_outcomes`, seeded) and the pictures the page inlines.

    Parameters
    ----------
    feeder : FeederDesignReport
        The design as `hyperarc feeder` prints it
        (`hyperarc.sensorless.feeder.feeder_design_report`).
    source : str, optional
        The input's name, shown in the report.
    samples : int, optional
        Parts simulated through the feeder.
    seed : int, optional
        Seed of the simulated parts.
    progress : callable, optional
        ``progress(stage)`` as each stage starts (simulating, drawing):
        `hyperarc.progress.StageProgress`.

    Returns
    -------
    FeederReport
        The design, the simulated outcome and the pictures.

    Raises
    ------
    TypeError
        `feeder` is not a `FeederDesignReport`.
    NoDesign
        `feeder` found no design (its ``no_design_reason`` is the message).

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.sensorless.feeder import feeder_design_report
    >>> design = feeder_design_report(hyperarc.load(hyperarc.example("rectangle.yaml")))
    >>> report = feeder_report(design, samples=10)
    >>> len(report.fences), [round(d, 1) for d in report.final_deg]
    (2, [72.7, 72.7])
    """
    check_type(feeder, FeederDesignReport, "feeder")
    check_type(source, str, "source")
    check_callable(progress, "progress")
    design = feeder.design
    if design is None:  # a page shows a design: without one it is not made (the reason)
        raise NoDesign(feeder.no_design_reason)
    part = design.part
    stage(progress, "simulating the feeder")  # short: the line names the file too
    _, final = feeder_outcomes(design, samples, seed)
    lo, hi = design.final_orientation
    excess = arc_excess(final, np.array(lo), np.array(hi), part.period)
    inside = int((excess <= OUTCOME_TOLERANCE).sum())

    stage(progress, "drawing the pictures")
    pictures = _pictures(feeder, design, final)
    return FeederReport(
        title=part.name,
        source=source,
        vertices=len(part.vertices),
        hull=len(part.hull),
        radius=float(part.radius),
        symmetry=int(part.symmetry_order),
        fences=tuple(
            FenceRow(k, f.side, math.degrees(f.push_angle), f.length)
            for k, f in enumerate(design.fences, 1)
        ),
        final_deg=(math.degrees(lo), math.degrees(hi)),
        tolerance_deg=math.degrees(design.tolerance),
        excluded_fraction=float(design.excluded_fraction),
        search_nodes=len(design.search.nodes),
        seconds=float(design.seconds),
        outcomes=Outcomes(samples=samples, inside=inside, seed=seed),
        pictures=tuple(pictures),
    )


def render_feeder_report(report: FeederReport) -> str:
    """The HTML page of a part's feeder design.

    Parameters
    ----------
    report : FeederReport
        What the page shows (`feeder_report`).

    Returns
    -------
    str
        One self-contained HTML page.

    Raises
    ------
    TypeError
        `report` is not a `FeederReport`.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.sensorless.feeder import feeder_design_report
    >>> design = feeder_design_report(hyperarc.load(hyperarc.example("rectangle.yaml")))
    >>> render_feeder_report(feeder_report(design, samples=10)).startswith("<!DOCTYPE html>")
    True
    """
    # Checked here, beside the type: `hyperarc.report.html` importing this module back
    # would be an import cycle.
    check_type(report, FeederReport, "report")
    return feeder_page(report)


__all__ = ["FeederReport", "feeder_report", "render_feeder_report"]
