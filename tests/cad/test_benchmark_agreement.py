"""Blocking computed from the APLAN benchmark's STEP files against its ground truth.

GroundTruth/GeomConstraints_POS_{X,Y,Z}.json are directional blocking graphs ("source hits
target translating along +X"); the negative directions are the same graphs reversed. Data:
../shared/data/aplan-benchmark (martcram/FreeCAD-APLAN-benchmark, LGPL-2.1; see its SOURCE.md).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from hyperarc.andor import generate
from hyperarc.cad.agreement import compare_with_ground_truth
from hyperarc.cad.model import import_cad
from hyperarc.readwrite import read_blocking_graphs

APLAN = Path(__file__).resolve().parents[2].parent / "shared" / "data" / "aplan-benchmark"
PENS = {
    "001_bourjault_pen_simple": "asm_bourjault_ballpoint.stp",
    "002_bourjault_pen_complex": "asm_bourjault_ballpoint.stp",
}
MOLD = {"004_shear_mold": "asm_shear_mold.step"}

# Edges over the six directions, as counted by the ground truth (each positive graph twice).
EXPECTED_EDGES = {
    "001_bourjault_pen_simple": 104,
    "002_bourjault_pen_complex": 104,
    "004_shear_mold": 246,
}


def _check(folder: str, step: str, *, same_graph: bool) -> None:
    model = import_cad(APLAN / folder / step, use_cache=False)
    table = compare_with_ground_truth(model, APLAN / folder / "GroundTruth")
    assert [row.direction for row in table.rows] == ["+x", "-x", "+y", "-y", "+z", "-z"]
    assert table.truth == EXPECTED_EDGES[folder]
    # The agreement reached: every edge of every direction, nothing missing, nothing extra.
    assert (table.matched, table.missing, table.extra) == (table.truth, 0, 0), table.rows
    if not same_graph:
        return
    # Same blocking means the same AND/OR graph once contacts are treated as APLAN does
    # (every pair touching): compared with the graph of the ground-truth files.
    truth = generate(read_blocking_graphs(APLAN / folder / "GroundTruth"))
    ours = generate(model.assembly_all_in_contact())
    assert (ours.n_nodes, ours.n_hyperarcs) == (truth.n_nodes, truth.n_hyperarcs)


@pytest.mark.parametrize("folder, step", PENS.items())
def test_pen_blocking_matches_ground_truth(folder, step):
    _check(folder, step, same_graph=True)


@pytest.mark.slow
@pytest.mark.parametrize("folder, step", MOLD.items())
def test_shear_mold_blocking_matches_ground_truth(folder, step):
    # Its AND/OR graph (36 095 nodes) is implied by the blocking and takes seconds: not redone.
    _check(folder, step, same_graph=False)
