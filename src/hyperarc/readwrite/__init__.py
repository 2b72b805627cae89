"""Reading and writing files: native assembly files, blocking graphs, parts, outputs.

`hyperarc.load` picks among these readers by what a path is; `read_product` is the native
part of it (an assembly file or a blocking-graph folder, no CAD).
"""

from pathlib import Path

from hyperarc.errors import InputError
from hyperarc.model.assembly import Assembly
from hyperarc.readwrite.assembly_file import (
    assembly_from_document,
    assembly_schema,
    read_assembly,
)
from hyperarc.readwrite.blocking_graphs import (
    find_blocking_folder,
    read_blocking_graphs,
    read_contacts,
)


def read_product(path: str | Path) -> Assembly:
    """Read a native assembly file, or a folder of blocking-graph JSON files."""
    path = Path(path)
    if path.is_dir():
        return read_blocking_graphs(path)
    if not path.exists():
        raise InputError(str(path), None, "no such file or folder")
    return read_assembly(path)


__all__ = [
    "assembly_from_document",
    "assembly_schema",
    "find_blocking_folder",
    "read_assembly",
    "read_blocking_graphs",
    "read_contacts",
    "read_product",
]
