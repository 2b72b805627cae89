"""A STEP file's tessellation follows each solid's size (issue 18 item 1): the whole file is
meshed at a deflection of the model's size, then each product smaller than half the model
again at the same fraction of its own size, placed where each of its instances is."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hyperarc.cad.bodies import read_bodies
from hyperarc.cad.step import (
    Conversion,
    Refined,
    _frame,
    _unframe,
    convert_step,
    read_conversion,
    read_glb,
)
from hyperarc.cad.stepstructure import definition_files

CORPUS = Path(__file__).resolve().parent / "corpus"
SPREAD = CORPUS / "synthetic_scale_spread" / "scale_spread.step"
AS1 = CORPUS / "as1_oc_214" / "as1-oc-214.stp"


def _largest_sagitta(vertices: np.ndarray, radius: float) -> float:
    """How far the chords of a z-cylinder's tessellated circle (axis at x = y = 0) fall
    inside the circle: r (1 - cos(gap / 2)) for the widest angular gap between vertices."""
    on_circle = np.abs(np.hypot(vertices[:, 0], vertices[:, 1]) - radius) < 1e-3 * radius
    angles = np.unique(np.round(np.arctan2(vertices[on_circle, 1], vertices[on_circle, 0]), 9))
    gaps = np.diff(np.r_[angles, angles[0] + 2 * np.pi])
    return float(radius * (1 - np.cos(gaps.max() / 2)))


def test_the_small_pin_is_meshed_to_its_own_size_not_the_disc_s() -> None:
    bodies = {b.name: b.mesh for b in read_bodies(SPREAD)}
    pin, disc = bodies["pin"], bodies["disc"]
    pin_diagonal = float(np.linalg.norm(pin.extents))  # metres: 1 mm pin, 1 m disc
    disc_diagonal = float(np.linalg.norm(disc.extents))
    assert disc_diagonal > 500 * pin_diagonal
    # The default deflection, 1e-4 of each solid's diagonal (1.5 % margin for the kernel).
    assert _largest_sagitta(pin.vertices, 0.0005) <= 1.015e-4 * pin_diagonal
    assert _largest_sagitta(disc.vertices, 0.5) <= 1.015e-4 * disc_diagonal
    # The model's deflection alone would leave the pin's circle about 20x coarser.
    whole = read_glb(convert_step(SPREAD.read_bytes(), "x", deflection=1e-4).glb, "x")
    coarse = next(m for m in whole if m.product == "pin")
    assert _largest_sagitta(coarse.vertices, 0.0005) > 10 * 1e-4 * pin_diagonal


def test_a_repeated_product_meshed_again_lands_on_every_instance() -> None:
    conversion = convert_step(AS1.read_bytes(), "as1")
    coarse = read_glb(conversion.glb, "as1")
    refined = {k for r in conversion.refined for k in r.meshes}
    nuts = [m for m in coarse if m.product == "nut"]
    assert len(nuts) == 8 and all(m.mesh in refined for m in nuts)
    fine = {m.path: m for m in read_conversion(conversion, "as1")}
    for nut in nuts:
        placed = fine[nut.path]
        assert len(placed.faces) > len(nut.faces)
        # Same nut, same place: the boxes agree within the coarse deflection (0.026 mm).
        assert np.abs(placed.vertices.min(0) - nut.vertices.min(0)).max() < 6e-5
        assert np.abs(placed.vertices.max(0) - nut.vertices.max(0)).max() < 6e-5


def test_a_product_alone_is_its_definition_and_what_its_shape_needs() -> None:
    data = AS1.read_bytes()
    files = definition_files(data, {"nut", "bolt", "as1", "no such product"})
    assert set(files) == {"nut", "bolt"}  # as1 is an assembly: not a leaf
    nut = files["nut"]
    assert nut.startswith(data[: data.index(b"DATA;")])  # the file's header
    assert nut.count(b"MANIFOLD_SOLID_BREP") == 1
    assert b"NEXT_ASSEMBLY_USAGE_OCCURRENCE" not in nut


def test_the_conversion_framing_reads_back() -> None:
    conversion = Conversion(b"glb bytes", (Refined((1, 4, 7), b"a"), Refined((2,), b"")))
    assert _unframe(_frame(conversion)) == conversion
