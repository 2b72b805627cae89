"""The 3D viewer's data (no browser): decimation, colours, the scene and the page it goes into."""

from __future__ import annotations

import base64
import itertools
import json
import re

import numpy as np
import pytest

from hyperarc.andor import generate
from hyperarc.drawing.meshes import face_budget, light_mesh, part_colours, simplified
from hyperarc.plans.labels import part_labels
from hyperarc.readwrite import assembly_from_document

trimesh = pytest.importorskip("trimesh", reason="the mesh extra is not installed")


def test_sixty_part_colours_are_told_apart():
    colours = np.array(part_colours(60))
    distances = [np.abs(a - b).max() for a, b in itertools.combinations(colours, 2)]
    assert min(distances) > 0.045  # no two alike to the eye on a swatch next to its name
    # Neither grey (the base side of a step) nor red (a collision).
    for reserved in ((0.7, 0.7, 0.72), (0.85, 0.1, 0.1)):
        assert np.abs(colours - np.array(reserved)).max(axis=1).min() > 0.12
    assert len(set(part_colours(5))) == 5


def test_decimation_keeps_the_shape_within_the_budget():
    pytest.importorskip("fast_simplification", reason="the decimation package is missing")
    sphere = trimesh.creation.icosphere(subdivisions=5)  # 20480 faces
    light = light_mesh(sphere, 2000)
    assert len(light.faces) <= 2300 and light.original_faces == 20480
    # The surface stays where it was: every kept vertex is on the unit sphere (1 %).
    radii = np.linalg.norm(light.vertices, axis=1)
    assert np.abs(radii - 1).max() < 0.01
    assert np.allclose(light.vertices.min(axis=0), -1, atol=0.02)
    # Small meshes are left alone.
    box = trimesh.creation.box()
    assert len(simplified(box.vertices, box.faces, 100).faces) == 12


def test_face_budget_shares_the_scene_between_parts():
    assert face_budget(1) == 6000 and face_budget(60) == 2000 and face_budget(10_000) == 400


def _two_block_product():
    from hyperarc.cad.bodies import Body

    doc = {
        "name": "blocks",
        "parts": ["bottom", "top"],
        "contacts": [{"parts": ["top", "bottom"], "free": ["+z", "+x"]}],
    }
    graph = generate(assembly_from_document(doc, "blocks"))
    bottom = trimesh.creation.box((2, 2, 1))
    top = trimesh.creation.box((2, 2, 1))
    top.apply_translation((0, 0, 1))
    return graph, [Body("bottom", bottom), Body("top", top)]


def test_the_scene_moves_the_moving_side_along_its_direction():
    from hyperarc.report.viewer import viewer_scene

    graph, bodies = _two_block_product()
    labels = part_labels(graph.assembly.parts)
    arc = graph.arcs_of(0)[0]
    h = graph.hyperarc(arc)
    mover = graph.assembly.parts.index(graph.assembly.node_name(h.moving))
    direction = h.directions[0]
    scene = viewer_scene(graph, bodies, labels, [("disassembly", arc, direction, "out", "in")])
    data = scene.as_data()
    (move,) = data["plan"]
    start, end = (np.array(k) for k in move["keys"])
    assert move["moving"] == [mover] and move["text"] == "out" and move["undo"] == "in"
    assert np.allclose(start, 0) and np.allclose(end[1 - mover], 0)
    travel = end[mover]
    unit = np.array(next(d.vector for d in graph.assembly.directions if d.name == direction))
    assert np.linalg.norm(travel) > 1.0 and np.allclose(travel / np.linalg.norm(travel), unit)
    # Meshes travel as little-endian float32 / uint32 arrays.
    part = data["parts"][0]
    vertices = np.frombuffer(base64.b64decode(part["positions"]), "<f4").reshape(-1, 3)
    faces = np.frombuffer(base64.b64decode(part["indices"]), "<u4").reshape(-1, 3)
    assert len(faces) == 12 and faces.max() < len(vertices)
    # What the side panel shows: free directions and the blocking parts of the others.
    top = data["parts"][graph.assembly.parts.index("top")]
    assert set(top["free"]) >= {"+z", "+x"} and top["blocked"]["-z"] == ["bottom"]
    assert part["colour"] != top["colour"]


def test_a_reassembly_move_ends_where_its_base_is():
    from hyperarc.report.viewer import viewer_scene

    graph, bodies = _two_block_product()
    arc = graph.arcs_of(0)[0]
    d = graph.hyperarc(arc).directions[0]
    ops = [("disassembly", arc, d, "remove", ""), ("reassembly", arc, d, "insert", "")]
    scene = viewer_scene(graph, bodies, part_labels(graph.assembly.parts), [], ops)
    out, back = scene.repair
    assert len(back.keyframes) == 3  # from where it was, out along d, then in
    assert np.allclose(back.keyframes[0], out.keyframes[-1])
    assert np.allclose(back.keyframes[-1], 0)


def test_the_page_inlines_three_js_or_says_it_has_none(monkeypatch):
    from hyperarc.report import assembly_report, render_assembly_report
    from hyperarc.report import viewer as viewer_module
    from hyperarc.report.viewer import viewer_scene

    graph, bodies = _two_block_product()
    arc = graph.arcs_of(0)[0]
    d = graph.hyperarc(arc).directions[0]
    scene = viewer_scene(
        graph, bodies, part_labels(graph.assembly.parts), [("disassembly", arc, d, "x", "y")]
    )
    report = assembly_report(graph, plans=1)
    report = type(report)(**{**report.__dict__, "viewer": scene})
    html = render_assembly_report(report)
    assert 'id="viewer3d"' in html and 'id="viewer-data"' in html
    island = html.split('id="viewer-data">', 1)[1].split("</script>", 1)[0]
    assert json.loads(island)["plan"][0]["text"] == "x"
    if viewer_module.three_js() is not None:
        assert 'id="three-core"' in html and 'id="three-module"' in html
    # Nothing is fetched from the network: no external script, style sheet or image.
    assert not re.search(r"""<(script|img|link)[^>]+(src|href)\s*=\s*["']?(https?:)?//""", html)

    monkeypatch.setattr(viewer_module, "three_js", lambda: None)
    bare = render_assembly_report(report)
    assert 'id="three-core"' not in bare and 'id="viewer3d-note"' in bare
    assert "no bundled three.js" in bare  # the script's message, shown by the page
