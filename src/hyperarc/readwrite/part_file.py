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
    """Read a part file (YAML or JSON; see the module docstring).

    Parameters
    ----------
    path : str or Path
        The part file; its stem names the part when the file gives no ``name``.

    Returns
    -------
    Part
        The planar part (`hyperarc.manipulation.geometry.Part`).

    Raises
    ------
    InputError
        One line naming the file and the field.

    Examples
    --------
    >>> import hyperarc, math
    >>> rectangle = load_part(hyperarc.example("rectangle.yaml"))
    >>> rectangle.name, rectangle.vertices[2], rectangle.period == math.pi
    ('rectangle', (40.0, 20.0), True)
    """
    path = Path(path)
    source = str(path)
    doc = read_document(path)  # regular file, size limit, UTF-8, no aliases, text keys
    return part_from_document(doc, source, default_name=path.stem)


def part_from_document(doc: object, source: str, default_name: str = "part") -> Part:
    """Build a `Part` from a parsed part-file document (a mapping; see the module docstring).

    Parameters
    ----------
    doc : dict
        The parsed file: ``vertices``, optionally ``center_of_mass``, ``name``,
        ``description``.
    source : str
        What error messages name as the file.
    default_name : str, optional
        The part's name when `doc` gives none.

    Returns
    -------
    Part
        The planar part (the centre of mass defaults to the polygon's centroid).

    Raises
    ------
    InputError
        The first problem, naming `source` and the field.

    Examples
    --------
    >>> wedge = part_from_document({"vertices": [[0, 0], [4, 0], [0, 3]], "name": "wedge"}, "doc")
    >>> wedge.name, wedge.center_of_mass
    ('wedge', (1.3333333333333333, 1.0))
    >>> part_from_document({"vertices": [[0, 0], [4, 0]]}, "doc")
    Traceback (most recent call last):
    ...
    hyperarc.errors.InputError: doc: vertices: expected at least 3 vertices, got 2
    """
    if not isinstance(doc, dict):
        raise InputError(source, None, "expected a mapping with 'vertices'")
    if "vertices" not in doc and "parts" in doc:
        # An assembly given where a part goes said only "vertices: missing".
        raise InputError(source, None, "expected a part file (vertices), got an assembly file")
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
