"""Modelled threads made with trimesh (no CAD kernel here): a threaded bolt whose shank is
a helical surface, and a hex nut whose bore is the same helix (the flanks touch, as in a
CAD model with modelled threads), on a plate, z up. The helix is a radius function of the
axial position and the angle, r = R - depth * tri((z / pitch - angle / 2 pi) mod 1), on a
grid closed by end caps: a watertight solid."""

from __future__ import annotations

import numpy as np
import trimesh

from hyperarc.cad.bodies import Body

from .bolted import _at, _box


def threaded_rod(
    bottom: float,
    top: float,
    *,
    radius: float = 1.0,
    pitch: float = 0.5,
    depth: float = 0.25,
    sections: int = 64,
    rows_per_pitch: int = 16,
    left_hand: bool = False,
) -> trimesh.Trimesh:
    """A solid threaded rod along z from `bottom` to `top` (crests at `radius`)."""
    turns = (top - bottom) / pitch
    rows = int(np.ceil(turns * rows_per_pitch)) + 1
    z = np.linspace(bottom, top, rows)
    angle = np.linspace(0.0, 2 * np.pi, sections, endpoint=False)
    sense = -1.0 if left_hand else 1.0
    phase = np.mod(z[:, None] / pitch - sense * angle[None, :] / (2 * np.pi), 1.0)
    r = radius - depth * np.abs(2 * phase - 1)  # crest at phase 0/1, root at 1/2
    ring = np.stack(
        [r * np.cos(angle), r * np.sin(angle), np.broadcast_to(z[:, None], r.shape)], -1
    )
    vertices = np.vstack([ring.reshape(-1, 3), [(0, 0, bottom), (0, 0, top)]])
    faces = []
    for i in range(rows - 1):
        for j in range(sections):
            a, b = i * sections + j, i * sections + (j + 1) % sections
            c, d = a + sections, b + sections
            faces += [(a, b, d), (a, d, c)]
    low, high = rows * sections, rows * sections + 1
    for j in range(sections):
        faces.append((low, (j + 1) % sections, j))
        top_row = (rows - 1) * sections
        faces.append((high, top_row + j, top_row + (j + 1) % sections))
    mesh = trimesh.Trimesh(vertices, np.asarray(faces), process=True)
    trimesh.repair.fix_normals(mesh)
    return mesh


def threaded_bolt(x: float, y: float, top: float, length: float, **thread) -> trimesh.Trimesh:
    """A threaded shank from `top - length` to `top` under a hex head 1 thick."""
    rod = _at(threaded_rod(-length, 0.05, **thread), x, y, top)
    head = _at(trimesh.creation.cylinder(radius=1.8, height=1.0, sections=6), x, y, top + 0.5)
    return trimesh.boolean.union([rod, head], engine="manifold")


def threaded_nut(x: float, y: float, top: float, **thread) -> trimesh.Trimesh:
    """A hex nut 1.5 thick below `top` whose bore is the bolt's helix."""
    prism = _at(trimesh.creation.cylinder(radius=2.0, height=1.5, sections=6), x, y, top - 0.75)
    bore = _at(threaded_rod(-3.0, 1.0, **thread), x, y, top)
    return trimesh.boolean.difference([prism, bore], engine="manifold")


def threaded_joint(names: dict[str, str] | None = None, **thread) -> tuple[Body, ...]:
    """A plate (z 0..2) with a plain hole, a threaded bolt through it from the top and a nut
    with modelled threads screwed on under the plate. `names` renames the bodies."""
    plate = _box((-5, -4, 0), (5, 4, 2))
    hole = _at(trimesh.creation.cylinder(radius=1.0, height=10, sections=64), 0, 0, 1)
    plate = trimesh.boolean.difference([plate, hole], engine="manifold")
    bodies = {
        "plate": plate,
        "bolt": threaded_bolt(0, 0, top=2.0, length=4.0, **thread),
        "nut": threaded_nut(0, 0, top=0.0, **thread),
    }
    rename = names or {}
    return tuple(Body(rename.get(n, n), m) for n, m in bodies.items())


def tapped_block(names: dict[str, str] | None = None, **thread) -> tuple[Body, ...]:
    """A block (z 0..4) with a tapped blind hole from z = 1 up and a threaded screw in it,
    its head on the block's top: no nut, the block's own thread holds it."""
    block = trimesh.boolean.difference(
        [_box((-4, -4, 0), (4, 4, 4)), threaded_rod(1.0, 5.0, **thread)], engine="manifold"
    )
    bodies = {"block": block, "screw": threaded_bolt(0, 0, top=4.0, length=3.0, **thread)}
    rename = names or {}
    return tuple(Body(rename.get(n, n), m) for n, m in bodies.items())
