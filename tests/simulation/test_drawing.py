"""`draw_feeder`: a Fig. 12-like picture, written atomically."""

import math
from pathlib import Path

import matplotlib.colors
import numpy as np
import pytest

from hyperarc.drawing.feeder import draw_feeder, feeder_layout, simulate_feeder_paths
from hyperarc.errors import InputError
from hyperarc.manipulation.fences import Conveyor, Fence
from hyperarc.readwrite.part_file import load_part

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "parts"


def two_fences(part):
    conveyor = Conveyor()
    length = 8 * part.radius
    return conveyor, [
        Fence(conveyor.push_angle("left", math.radians(30)), "left", length),
        Fence(conveyor.push_angle("right", math.radians(30)), "right", length),
    ]


@pytest.mark.slow
def test_draw_feeder_writes_a_png(tmp_path):
    part = load_part(EXAMPLES / "l_bracket.yaml")
    conveyor, fences = two_fences(part)
    target = tmp_path / "feeder.png"
    draw_feeder(target, part, fences, conveyor, initial_orientations=[0.2, 2.0])
    assert target.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_paths_follow_the_simulation_and_end_aligned():
    part = load_part(EXAMPLES / "rectangle.yaml")
    conveyor, fences = two_fences(part)
    poses = simulate_feeder_paths(part, fences, conveyor, [0.3, 1.4, 2.9])
    assert len(poses) == 3
    final = np.array([track[-1][0] for track in poses])
    assert np.ptp(np.mod(final, part.period)) < 1e-6  # long fences: all end on one stable edge
    start = [track[0][0] for track in poses]
    np.testing.assert_allclose(start, [0.3, 1.4, 2.9])


def test_a_failed_drawing_leaves_no_file(tmp_path):
    part = load_part(EXAMPLES / "rectangle.yaml")
    conveyor, fences = two_fences(part)
    with pytest.raises(InputError):
        draw_feeder(tmp_path / "nowhere" / "f.png", part, fences, conveyor)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name", ["l_bracket.yaml", "rectangle.yaml"])
def test_the_legend_lies_clear_of_the_belt_and_inside_the_figure(name):
    """qa (session 8): the θ₀ legend sat across the belt frame's border. Boxes are measured
    with matplotlib's renderer after the layout save_figure applies."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from hyperarc.drawing.feeder import _BeltFrame, _feeder_figure, feeder_layout

    part = load_part(EXAMPLES / name)
    conveyor, fences = two_fences(part)
    starts = [0.3, 1.9, 3.5, 5.1]
    poses = simulate_feeder_paths(part, fences, conveyor, starts, outlines_per_fence=3)
    segments = feeder_layout(part, fences, conveyor)
    frame = _BeltFrame.around(conveyor, segments, poses, part.radius)
    fig, ax = _feeder_figure(part, frame, segments, poses, starts, None, None)
    try:
        fig.tight_layout()
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        legend = ax.get_legend().get_window_extent(renderer)
        belt = ax.patches[0].get_window_extent(renderer)  # the belt is drawn first
        assert not legend.overlaps(belt), (legend, belt)
        assert not legend.overlaps(ax.get_window_extent(renderer))
        assert legend.x0 >= 0 and legend.y0 >= 0 and legend.x1 <= fig.bbox.width
        assert len(ax.get_legend().get_texts()) == len(starts)
    finally:
        plt.close(fig)


def test_a_recorded_push_does_not_integrate_the_flush_slide_and_ends_the_same():
    """`hyperarc report PART` spent most of its time drawing four parts: recording disabled
    the stop at a flush edge, so every step of the slide to the fence's end was integrated
    (884 rows here, 45 now)."""
    from hyperarc.manipulation.fences.push import push_over_fence
    from hyperarc.manipulation.fences.supports import SupportBatch, uniform_support

    part = load_part(EXAMPLES / "l_bracket.yaml")
    conveyor = Conveyor()
    fence = Fence(conveyor.push_angle("left", math.radians(30)), "left", 10 * part.radius)
    one = uniform_support(part)
    supports = SupportBatch(np.repeat(one.points, 4, axis=0), np.repeat(one.pressures, 4, axis=0))
    starts = np.radians([10.0, 100.0, 190.0, 280.0])
    recorded = push_over_fence(part, supports, starts, fence, conveyor, record=True)
    plain = push_over_fence(part, supports, starts, fence, conveyor)
    np.testing.assert_allclose(recorded.orientation, plain.orientation, atol=1e-12)
    assert recorded.released.all()
    np.testing.assert_allclose(recorded.trace.along[-1], fence.length)  # drawn leaving the fence
    assert recorded.trace.orientation.shape[0] < 100


def test_the_drawn_poses_are_spread_evenly_along_each_fence():
    part = load_part(EXAMPLES / "l_bracket.yaml")
    conveyor, fences = two_fences(part)
    [poses] = simulate_feeder_paths(part, fences[:1], conveyor, [0.3], outlines_per_fence=5)
    centres = np.array([c for _, c in poses[:5]])
    gaps = np.linalg.norm(np.diff(centres, axis=0), axis=1)
    assert gaps.min() > 0.5 * gaps.max()  # not bunched where the part turns


def _bracket_feeder_figure():
    """The l_bracket feeder of `hyperarc simulate` (fences 10 part radii long) as drawn, with
    its simulated poses."""
    from hyperarc.drawing.feeder import _BeltFrame, _feeder_figure, feeder_layout
    from hyperarc.manipulation.fences.feeder import design_feeder

    part = load_part(EXAMPLES / "l_bracket.yaml")
    design = design_feeder(part, fence_length=10 * part.radius)
    starts = [math.radians(d) for d in (17.0, 107.0, 197.0, 287.0)]
    poses = simulate_feeder_paths(part, design.fences, design.conveyor, starts)
    segments = feeder_layout(part, design.fences, design.conveyor)
    frame = _BeltFrame.around(design.conveyor, segments, poses, part.radius)
    fig, ax = _feeder_figure(part, frame, segments, poses, starts, None, None)
    return part, poses, fig, ax


@pytest.mark.slow
def test_every_colour_shows_where_the_oriented_parts_lie_on_top_of_each_other():
    """qa (session 10): once oriented, the four parts' outlines lay on top of each other and
    their translucent colours blended into grey and olive, none of the legend's. Around the
    last pose, where all four coincide, each legend colour must show itself, unmixed."""
    import matplotlib.pyplot as plt

    from hyperarc.drawing.feeder import _COLOURS

    part, poses, fig, ax = _bracket_feeder_figure()
    try:
        last = np.array([track[-1][1] for track in poses])
        assert np.ptp(last, axis=0).max() < 1e-6  # the case at hand: all four end together
        fig.tight_layout()
        fig.canvas.draw()
        pixels = np.asarray(fig.canvas.buffer_rgba())[:, :, :3].astype(float)
        height = pixels.shape[0]
        (x0, y0), (x1, y1) = ax.transData.transform(
            [last[0] - 1.2 * part.radius, last[0] + 1.2 * part.radius]
        )
        window = pixels[int(height - y1) : int(height - y0), int(x0) : int(x1)].reshape(-1, 3)
        for s in range(len(poses)):
            colour = 255 * np.array(matplotlib.colors.to_rgb(_COLOURS[s]))
            near = np.linalg.norm(window - colour, axis=1) < 30
            assert near.sum() >= 20, f"colour of part {s} ({_COLOURS[s]}): {near.sum()} pixels"
        texts = [t.get_text() for t in ax.texts]
        assert any("coinciding parts" in t and "all 4 together" in t for t in texts), texts
    finally:
        plt.close(fig)


def test_parts_coincide_when_their_outlines_do_also_turned_by_the_symmetry():
    from hyperarc.drawing.feeder import _coinciding, _refine

    part = load_part(EXAMPLES / "rectangle.yaml")  # symmetric under a half turn
    here, there = np.array([0.0, 0.0]), np.array([50.0, 0.0])
    poses = [
        [(0.3, here), (0.3, there)],
        [(0.3 + math.pi, here), (0.3, there)],  # the same outline, corners in another order
        [(0.3, here + 0.5 * part.radius), (0.3, there)],  # half a radius away, then together
        [(1.0, here), (1.2, there)],
    ]
    groups = _coinciding(part, poses)
    assert groups == [[[0, 1], [2], [3]], [[0, 1, 2], [3]]]
    assert _refine(groups[0], groups[1]) == [[0, 1], [2], [3]]


def test_no_note_when_no_two_parts_coincide():
    from hyperarc.drawing.feeder import _coincidence_note

    assert _coincidence_note([[[0], [1]], [[0], [1]]], fences=1) is None
    assert _coincidence_note([[[0], [1]], [[0], [1]], [[0, 1]]], fences=1).endswith(
        "all 2 together past the last fence"
    )
    assert _coincidence_note([[[0], [1]], [[0, 1]], [[0, 1]]], fences=1).endswith(
        "all 2 together by the end of fence 1"
    )


def test_parts_slide_along_an_ideal_fence_to_its_drawn_end():
    """qa (session 10): `feeder --ideal --draw` drew every pose at the fences' upstream ends
    (an ideal fence's trace stops where the part lies flush), so the parts hopped from one
    fence's start to the next. The poses now reach the drawn end, 12 radii along."""
    from hyperarc.manipulation.fences.conveyor import fence_tangent

    part = load_part(EXAMPLES / "l_bracket.yaml")
    conveyor = Conveyor()
    fence = Fence(conveyor.push_angle("left", math.radians(30)), "left", None)
    [segment] = feeder_layout(part, [fence], conveyor)
    tangent = fence_tangent(conveyor, fence.push_angle)
    for track in simulate_feeder_paths(part, [fence], conveyor, [0.3, 2.0], outlines_per_fence=5):
        along = [float((c - np.asarray(segment.upstream)) @ tangent) for _, c in track[:5]]
        assert along[-1] == pytest.approx(12.0 * part.radius)
        assert np.all(np.diff(along) > 0.5 * part.radius)  # spread along, not bunched
