"""Drawing AND/OR graphs with Graphviz: the picture, the highlight and the error paths."""

from __future__ import annotations

import itertools
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from hyperarc.andor import AndOrGraph
from hyperarc.drawing import andor
from hyperarc.drawing.andor import draw_graph
from hyperarc.drawing.andor_dot import HIGHLIGHT
from hyperarc.errors import InputError, MissingTool
from hyperarc.plans.trees import solution_trees

needs_dot = pytest.mark.skipif(shutil.which("dot") is None, reason="needs the Graphviz dot program")
SVG = "{http://www.w3.org/2000/svg}"


def svg_groups(path: Path, kind: str) -> list[ET.Element]:
    """The SVG groups of one kind, without the legend (a node of its own)."""
    root = ET.parse(path).getroot()
    return [
        g
        for g in root.iter(f"{SVG}g")
        if g.get("class") == kind and g.findtext(f"{SVG}title") != "legend"
    ]


def texts(group: ET.Element) -> list[str]:
    return [t.text or "" for t in group.iter(f"{SVG}text")]


@pytest.mark.graphviz
@needs_dot
def test_svg_shows_every_subassembly_and_hyperarc(satellite: AndOrGraph, tmp_path: Path) -> None:
    out = tmp_path / "satellite.svg"
    draw_graph(satellite, out)
    assert out.stat().st_size > 0
    boxes = svg_groups(out, "node")
    labels = sorted(t for g in boxes for t in texts(g) if t)
    assert labels == sorted(satellite.node_name(i) for i in range(satellite.n_nodes))
    # a junction node per hyperarc, three edges per hyperarc (stem and two arrows)
    assert len(boxes) == satellite.n_nodes + satellite.n_hyperarcs
    assert len(svg_groups(out, "edge")) == 3 * satellite.n_hyperarcs
    assert HIGHLIGHT not in out.read_text()


@pytest.mark.graphviz
@needs_dot
def test_highlight_colours_exactly_the_trees_hyperarcs(
    satellite: AndOrGraph, tmp_path: Path
) -> None:
    for k, tree in enumerate(solution_trees(satellite)):
        out = tmp_path / f"tree{k}.svg"
        draw_graph(satellite, out, highlight=tree)
        lit_edges = [
            g
            for g in svg_groups(out, "edge")
            if any(p.get("stroke") == HIGHLIGHT for p in g.iter(f"{SVG}path"))
        ]
        assert len(lit_edges) == 3 * tree.n_operations
        lit_labels = {
            t
            for g in svg_groups(out, "node")
            for t in texts(g)
            if t and any(s.get("fill") == HIGHLIGHT for s in g.iter(f"{SVG}text"))
        }
        tree_nodes = {satellite.assembly.node_name(m) for m in _nodes(tree)}
        assert lit_labels == tree_nodes


def _nodes(tree):  # type: ignore[no-untyped-def]
    yield tree.node
    for child in tree.children:
        yield from _nodes(child)


@pytest.mark.graphviz
@needs_dot
@pytest.mark.parametrize(("suffix", "magic"), [(".png", b"\x89PNG"), (".pdf", b"%PDF")])
def test_png_and_pdf_by_suffix(
    satellite: AndOrGraph, tmp_path: Path, suffix: str, magic: bytes
) -> None:
    out = tmp_path / f"satellite{suffix.upper()}"
    draw_graph(satellite, out)
    assert out.read_bytes().startswith(magic)


def test_missing_dot_is_reported(
    satellite: AndOrGraph, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(shutil, "which", lambda name, *a, **k: None)
    out = tmp_path / "satellite.svg"
    with pytest.raises(MissingTool) as caught:
        draw_graph(satellite, out)
    assert "Graphviz 'dot' program is not installed" in str(caught.value)
    assert "graphviz" in str(caught.value)
    assert list(tmp_path.iterdir()) == []


def test_missing_dot_on_an_empty_path(
    satellite: AndOrGraph, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("PATH", str(tmp_path))
    with pytest.raises(MissingTool):
        draw_graph(satellite, tmp_path / "satellite.png")
    assert list(tmp_path.iterdir()) == []


def test_too_large_graphs_are_refused(satellite: AndOrGraph, tmp_path: Path) -> None:
    out = tmp_path / "satellite.svg"
    with pytest.raises(InputError) as caught:
        draw_graph(satellite, out, max_nodes=satellite.n_nodes - 1)
    message = str(caught.value)
    assert message.startswith(f"{out}: ")
    assert "too large to draw" in message
    assert "a .dot file" in message and "--" not in message  # the library names no flag
    assert list(tmp_path.iterdir()) == []


def test_other_suffixes_are_refused(satellite: AndOrGraph, tmp_path: Path) -> None:
    out = tmp_path / "satellite.dot"
    with pytest.raises(InputError, match=r"expected a \.svg, \.png or \.pdf file name"):
        draw_graph(satellite, out)
    assert list(tmp_path.iterdir()) == []


def test_too_many_hyperarcs_are_refused(satellite: AndOrGraph, tmp_path: Path) -> None:
    out = tmp_path / "satellite.svg"
    with pytest.raises(InputError, match="too large to draw"):
        draw_graph(satellite, out, max_hyperarcs=satellite.n_hyperarcs - 1)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.graphviz
@needs_dot
def test_large_graphs_get_the_coarse_layout(
    satellite: AndOrGraph, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    seen: list[dict] = []
    real = andor.dot_text

    def spy(graph, **options):  # type: ignore[no-untyped-def]
        seen.append(dict(options["graph_attributes"]))
        return real(graph, **options)

    monkeypatch.setattr(andor, "dot_text", spy)
    draw_graph(satellite, tmp_path / "small.svg")
    monkeypatch.setattr(andor, "FAST_LAYOUT_ARCS", satellite.n_hyperarcs - 1)
    draw_graph(satellite, tmp_path / "large.svg")
    assert seen[0] == andor.PICTURE_SPACING
    assert seen[1] == {**andor.PICTURE_SPACING, **andor.FAST_LAYOUT}
    assert (tmp_path / "large.svg").stat().st_size > 0


@pytest.mark.graphviz
@needs_dot
def test_junctions_sit_under_their_own_parent(tmp_path: Path) -> None:
    """Each hyperarc's junction is closer (in x) to its parent than to any other node of the
    parent's rank, and lies between the parent's rank and the next (the 4-part drawing used to
    put junction dots under the wrong box)."""
    import subprocess

    from hyperarc.andor import generate
    from hyperarc.drawing.andor_dot import dot_text
    from hyperarc.readwrite import read_product

    root = Path(__file__).resolve().parents[2]
    for product in ("four_part.yaml", "satellite.yaml", "bourjault_pen"):
        graph = generate(read_product(root / "examples" / product))
        text = dot_text(graph, group_junctions=True)
        plain = subprocess.run(
            ["dot", "-Tplain"], input=text, capture_output=True, text=True, check=True
        ).stdout
        where = {}
        for line in plain.splitlines():
            fields = line.split()
            if fields and fields[0] == "node":
                where[fields[1].strip('"')] = (float(fields[2]), float(fields[3]))
        sizes = graph.node_sizes.tolist()
        for arc in range(graph.n_hyperarcs):
            parent = int(graph.arc_parent[arc])
            jx, jy = where[f"h{arc}"]
            py = where[f"n{parent}"][1]
            rank = [n for n in range(graph.n_nodes) if sizes[n] == sizes[parent]]
            nearest = min(rank, key=lambda n: abs(where[f"n{n}"][0] - jx))
            assert nearest == parent, (product, arc)
            child_y = max(
                where[f"n{int(graph.arc_base[arc])}"][1], where[f"n{int(graph.arc_moving[arc])}"][1]
            )
            assert child_y < jy < py, (product, arc)


@pytest.mark.graphviz
@needs_dot
def test_no_edge_crosses_a_box_it_does_not_join() -> None:
    """Graphviz routes every stem and arrow around the other boxes (sampled along each
    edge's cubic B-spline; a box's border margin of 10 % is allowed for touching curves)."""
    import numpy as np

    from hyperarc.andor import generate
    from hyperarc.drawing.andor import plain_layout
    from hyperarc.readwrite import read_product

    root = Path(__file__).resolve().parents[2]
    t = np.linspace(0.0, 1.0, 25)[:, None]
    for product in ("four_part.yaml", "satellite.yaml", "bourjault_pen"):
        graph = generate(read_product(root / "examples" / product))
        layout = plain_layout(graph)
        boxes = {k: v for k, v in layout.boxes.items() if k.startswith("n")}
        assert len(layout.edges) == 3 * graph.n_hyperarcs
        for tail, head, ctrl in layout.edges:
            points = np.asarray(ctrl)
            curve = np.vstack(
                [
                    (1 - t) ** 3 * points[k]
                    + 3 * (1 - t) ** 2 * t * points[k + 1]
                    + 3 * (1 - t) * t**2 * points[k + 2]
                    + t**3 * points[k + 3]
                    for k in range(0, len(points) - 3, 3)
                ]
            )
            for name, (x, y, w, h) in boxes.items():
                if name in (tail, head):
                    continue
                inside = (np.abs(curve[:, 0] - x) < 0.45 * w) & (np.abs(curve[:, 1] - y) < 0.45 * h)
                assert not inside.any(), (product, tail, head, name)


def test_draw_command_points_to_report_and_dot_export_for_a_large_graph(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from hyperarc.cli import main

    root = Path(__file__).resolve().parents[2]
    pump = root.parent / "shared" / "data" / "aplan-benchmark" / "005_centrifugal_pump"
    out = tmp_path / "pump.png"
    with pytest.raises(SystemExit) as stop:
        main(["draw", str(pump), "--out", str(out)])
    assert stop.value.code == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "too large to draw" in err
    assert f"hyperarc report {pump} --out report.html" in err
    assert f"hyperarc graph {pump} --out graph.dot" in err
    assert not out.exists()


def test_draw_product_refuses_another_suffix_before_the_work(tmp_path: Path) -> None:
    from hyperarc.drawing.andor import check_drawing_path, draw_product
    from hyperarc.synthetic import chain

    with pytest.raises(InputError, match=r"x\.gif: expected a \.svg, \.png or \.pdf file name"):
        check_drawing_path(tmp_path / "x.gif")
    with pytest.raises(InputError, match="too large to draw") as refused:
        draw_product(chain(30), tmp_path / "chain.svg", source="chain.yaml")
    assert "`hyperarc report chain.yaml --out report.html`" in str(refused.value)
    assert not (tmp_path / "chain.svg").exists()


@pytest.mark.graphviz
@needs_dot
def test_draw_notes_a_graph_past_the_readable_size(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from hyperarc.cli import main
    from hyperarc.drawing.andor import READABLE_NODES

    product = tmp_path / "chain.yaml"  # 11 parts in a row: 66 nodes, 220 hyperarcs
    names = [f"p{k}" for k in range(11)]
    pairs = "\n".join(f"  - [{a}, {b}]" for a, b in itertools.pairwise(names))
    product.write_text(f"parts: [{', '.join(names)}]\ncontacts:\n{pairs}\n")
    out = tmp_path / "chain.svg"
    with pytest.raises(SystemExit) as stop:
        main(["draw", str(product), "--out", str(out)])
    assert stop.value.code == 0
    captured = capsys.readouterr()
    assert captured.out == f"wrote {out}\n" and out.exists()
    assert captured.err.startswith("note: 66 nodes are more than a static drawing shows")
    assert f"(about {READABLE_NODES}); explore the graph with `hyperarc report {product}" in (
        captured.err
    )
