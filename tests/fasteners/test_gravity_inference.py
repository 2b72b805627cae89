"""An inferred gravity that would leave the product no first operation is not written, and
trapped groups come from the geometry, not from what gravity cannot hold (QA round, session 5:
the shear mold's import wrote gravity +z and grouped six parts as 'trapped_1' because of it)."""

from __future__ import annotations

from pathlib import Path

import pytest

import hyperarc
from hyperarc.cad.fasteners import fasten_cad
from hyperarc.cad.model import import_cad

MOLD = (
    Path(__file__).resolve().parents[2].parent
    / "shared/data/aplan-benchmark/004_shear_mold/asm_shear_mold.step"
)


@pytest.mark.slow
@pytest.mark.skipif(not MOLD.exists(), reason="the APLAN benchmark data (../shared) is absent")
def test_the_shear_mold_gets_no_gravity_that_leaves_nothing_to_plan_and_no_false_group() -> None:
    model = import_cad(MOLD, use_cache=False)
    fastened = fasten_cad(str(MOLD), model)
    assert fastened.gravity is None
    assert "not set: under gravity +z no first operation" in fastened.gravity_reason
    assert fastened.trapped == ()
    from hyperarc.readwrite import assembly_from_document

    assembly = assembly_from_document(fastened.document, source=str(MOLD))
    assert assembly.n_parts == 17
    assert hyperarc.count_solution_trees(hyperarc.generate(assembly)) > 0
