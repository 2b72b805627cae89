"""`hyperarc.load` reads CAD files and mesh folders as the planning commands do."""

from __future__ import annotations

import hyperarc
from hyperarc.cad import import_cad

from .shapes import stack, write_folder


def test_load_reads_a_mesh_folder_like_import_cad(tmp_path):
    folder = write_folder(stack(), tmp_path / "stack")
    loaded = hyperarc.load(folder)
    direct = import_cad(folder, use_cache=False).assembly()
    assert isinstance(loaded, hyperarc.Assembly)
    assert loaded.parts == direct.parts and loaded.contacts == direct.contacts
    graph = hyperarc.generate(loaded)
    assert hyperarc.count_solution_trees(graph) > 0
    assert hyperarc.load_assembly(folder).parts == loaded.parts
