"""The solids a STEP file's product structure places, and the import's note when the parts it
makes are not as many (issue 18 item 2)."""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import pytest

from hyperarc.cad.bodies import CadWarning
from hyperarc.cad.document import native_text
from hyperarc.cad.model import import_cad
from hyperarc.cad.stepstructure import solid_count

sys.path.insert(0, str(Path(__file__).resolve().parent))

from step_writer import Box, Instance, Product, step_text

CORPUS = Path(__file__).resolve().parent / "corpus"


@pytest.mark.parametrize(
    ("file", "instances", "solids", "definitions"),
    [
        ("as1_oc_214/as1-oc-214.stp", 18, 5, 5),  # 18 instances in nested sub-assemblies
        ("as1_pe_203/as1_pe_203.stp", 18, 5, 5),  # the same, another exporter's structure
        ("dm1_id_214/dm1-id-214.stp", 7, 3, 3),  # a bracket, 3 bolts, 3 nuts
        ("box_sides/box_sides.STEP", 10, 6, 6),  # 10 instances of 6 products
        ("synthetic_multi_solid/multi_solid.step", 4, 4, 3),  # one product of two solids
        ("multiple_shapes_at_root/stp_multiple_shp_at_root.stp", 3, 3, 3),  # 3 roots
    ],
)
def test_solids_are_counted_per_definition_times_its_instances(
    file: str, instances: int, solids: int, definitions: int
) -> None:
    count = solid_count((CORPUS / file).read_bytes())
    assert (count.instances, count.solids, count.definitions) == (instances, solids, definitions)


_MAPPED = b"""ISO-10303-21;
HEADER;
FILE_NAME('a #9 = MANIFOLD_SOLID_BREP(;', '', (''), (''), '', '', '');
ENDSEC;
DATA;
#1 = PRODUCT_DEFINITION('d', 'not #5;', #90, #91);
#2 = PRODUCT_DEFINITION_SHAPE('', '', #1);
#3 = SHAPE_DEFINITION_REPRESENTATION(#2, #4);
#4 = SHAPE_REPRESENTATION('holder', (#10, #11), #92);
#5 = MANIFOLD_SOLID_BREP('pin; #6', #93);
#6 = ADVANCED_BREP_SHAPE_REPRESENTATION('pin', (#5), #92);
#7 = REPRESENTATION_MAP(#94, #6);
#10 = MAPPED_ITEM('', #7, #95);
#11 = MAPPED_ITEM('', #7, #96);
ENDSEC;
END-ISO-10303-21;
"""


def test_a_mapped_representation_counts_once_per_mapped_item_and_strings_are_not_read() -> None:
    count = solid_count(_MAPPED)
    assert (count.instances, count.solids, count.definitions) == (2, 1, 1)
    assert not count.assembly


def _nested_file(tmp_path: Path) -> Path:
    """A base and a product of two solids, the second inside the first (an insert modelled
    in the same product): the import joins the inner solid to the outer as one part."""
    products = [
        Product("base", (Box((0, 0, 0), (40, 40, 10)),)),
        Product("insert", (Box((0, 0, 10), (20, 20, 30)), Box((5, 5, 15), (15, 15, 25)))),
    ]
    path = tmp_path / "nested.step"
    text = step_text("nested", products, [Instance("base"), Instance("insert")])
    path.write_text(text, encoding="ascii")
    return path


def test_the_import_says_when_the_parts_are_not_the_solids_the_file_places(tmp_path) -> None:
    path = _nested_file(tmp_path)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        model = import_cad(path)
    expected = (
        "the file's product structure places 3 solids (3 of 2 product definitions) and the "
        "import made 2 parts"
    )
    said = [str(w.message) for w in caught if issubclass(w.category, CadWarning)]
    assert f"{path}: {expected}" in said
    assert len(model.parts) == 2
    assert expected in model.notes and expected in model.to_json()["notes"]
    assert f"# note: {expected}\n" in native_text(model)
    with warnings.catch_warnings(record=True) as again:  # from the cache: said again
        warnings.simplefilter("always")
        cached = import_cad(path)
    assert cached.cached and f"{path}: {expected}" in [str(w.message) for w in again]


def test_no_note_when_the_parts_are_the_solids(tmp_path) -> None:
    products = [
        Product("base", (Box((0, 0, 0), (40, 40, 10)),)),
        Product("top", (Box((0, 0, 10), (20, 20, 30)),)),
    ]
    path = tmp_path / "two.step"
    text = step_text("two", products, [Instance("base"), Instance("top")])
    path.write_text(text, encoding="ascii")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        model = import_cad(path, use_cache=False)
    assert not [w for w in caught if "product structure" in str(w.message)]
    assert model.notes == ()
