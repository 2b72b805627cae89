"""Small CAD fixtures made with trimesh primitives (fast, exact, no files to ship)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

from hyperarc.cad.bodies import Body


def box(lo, hi) -> trimesh.Trimesh:
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    mesh = trimesh.creation.box(extents=hi - lo)
    mesh.apply_translation((lo + hi) / 2)
    return mesh


def clamp_and_block() -> tuple[Body, ...]:
    """A C-shaped clamp (open towards +x) with a block resting on its lower arm.

    The block touches only the lower arm: locally it may leave along +z, but globally +z
    runs into the upper arm (the seed's "locally free, globally blocked").
    """
    clamp = trimesh.util.concatenate(
        [box((0, 0, 0), (4, 2, 1)), box((0, 0, 1), (1, 2, 3)), box((0, 0, 3), (4, 2, 4))]
    )
    block = box((1.5, 0.5, 1), (3, 1.5, 2.5))
    return (Body("clamp", clamp), Body("block", block))


def peg_in_ring(peg_sections: int = 32, ring_sections: int = 48) -> tuple[Body, ...]:
    """A peg sliding in a ring of the same radius, tessellated differently (slivers)."""
    peg = trimesh.creation.cylinder(radius=1.0, height=3.0, sections=peg_sections)
    ring = trimesh.creation.annulus(r_min=1.0, r_max=2.0, height=1.0, sections=ring_sections)
    return (Body("peg", peg), Body("ring", ring))


def stack() -> tuple[Body, ...]:
    """Three boxes: a base, a plate on it, a cube on the plate offset to one side."""
    return (
        Body("base", box((0, 0, 0), (4, 4, 1))),
        Body("plate", box((0, 0, 1), (4, 4, 1.5))),
        Body("cube", box((0, 0, 1.5), (1, 1, 2.5))),
    )


def write_scene(bodies: tuple[Body, ...], path: Path) -> Path:
    """One multi-body file (GLB keeps the geometry names)."""
    scene = trimesh.Scene()
    for body in bodies:
        scene.add_geometry(body.mesh, geom_name=body.name, node_name=body.name)
    scene.export(path)
    return path


def write_folder(bodies: tuple[Body, ...], folder: Path, suffix: str = ".stl") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    for body in bodies:
        body.mesh.export(folder / f"{body.name}{suffix}")
    return folder
