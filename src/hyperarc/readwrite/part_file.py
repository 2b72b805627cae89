"""Part files: a planar part for fences, squeezes and push-grasps (seed V, Figs. 10-12).

A part file is YAML (or JSON)::

    name: L-bracket            # optional; default the file's stem
    vertices: [[0, 0], [4, 0], [4, 1], [1, 1], [1, 3], [0, 3]]
    center_of_mass: [1.2, 0.9] # optional; default the area centroid of the polygon
    description: ...           # optional, ignored

The geometry checks (simple polygon, positive area, centre of mass inside the hull) are
`hyperarc.manipulation.geometry.part_from_vertices`; this module reads the document and names
the file in every error (`hyperarc.errors.InputError`). The file itself is read by the one checked
reader, `hyperarc.fileio.reader.read_document` (size limit, UTF-8, YAML without aliases).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from hyperarc.errors import InputError, excerpt
from hyperarc.fileio.reader import read_document
from hyperarc.model.names import name_problem

if TYPE_CHECKING:
    from hyperarc.manipulation.geometry import Part

#: The keys a part file may hold.
PART_KEYS = ("vertices", "center_of_mass", "name", "description")


def load_part(path: str | Path) -> Part:
    """Read a part file (YAML or JSON; see the module docstring)."""
    path = Path(path)
    source = str(path)
    doc = read_document(path)  # regular file, size limit, UTF-8, no aliases, text keys
    return part_from_document(doc, source, default_name=path.stem)


def part_from_document(doc: object, source: str, default_name: str = "part") -> Part:
    """Build a `Part` from a parsed part-file document (a mapping; see the module docstring)."""
    if not isinstance(doc, dict):
        raise InputError(source, None, "expected a mapping with 'vertices'")
    if "vertices" not in doc:
        raise InputError(source, "vertices", "missing (expected a list of points [[x, y], ...])")
    unknown = set(doc) - set(PART_KEYS)
    if unknown:
        raise InputError(
            source, sorted(unknown)[0], "unknown field (expected vertices, center_of_mass, name)"
        )
    name = doc.get("name", default_name)
    if not isinstance(name, str):
        raise InputError(source, "name", "expected a string")
    problem = name_problem(name)
    if problem is not None:
        if "name" in doc:
            raise InputError(source, "name", f"{excerpt(name)}: {problem}")
        name = "part"  # the file's stem is no usable name; the part still is
    # imported here: reading an assembly file asks for PART_KEYS and must not load the
    # manipulation layer (tests/test_startup.py)
    from hyperarc.manipulation.geometry import part_from_vertices

    return part_from_vertices(doc["vertices"], doc.get("center_of_mass"), name=name, source=source)


__all__ = ["PART_KEYS", "load_part", "part_from_document"]
