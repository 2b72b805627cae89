"""Assemblies from CAD: STEP and mesh files to contacts, free lists and blocking.

`import_cad(path, options)` reads a CAD file (or a folder of meshes), derives the model and
caches it beside the input; `CadModel.assembly()` is the `Assembly` every planner takes.
Needs the ``mesh`` extra (trimesh, cascadio, embreex).
"""

from hyperarc.cad.bodies import Body, CadWarning, is_cad_path, read_bodies
from hyperarc.cad.model import CadContact, CadModel, ImportOptions, derive_model, import_cad

__all__ = [
    "Body",
    "CadContact",
    "CadModel",
    "CadWarning",
    "ImportOptions",
    "derive_model",
    "import_cad",
    "is_cad_path",
    "read_bodies",
]
