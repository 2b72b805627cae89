"""The cache of derived CAD models: where a model is kept, and reading and writing it.

Deriving a model sweeps every part against every other along every direction, which takes
seconds to minutes; the result is kept as JSON in the user's cache folder (``platformdirs``:
``~/.cache/hyperarc`` on Linux, ``$XDG_CACHE_HOME/hyperarc`` when that is set), under a name
keyed by the content, the options and `CACHE_VERSION` — never beside the input, whose folder
may be read-only shared data or a repository (issue 24, P2). A cache file is input like any
other: it is read through `hyperarc.fileio.reader` (regular file, size limit, checked JSON),
and one that cannot be read or does not hold a model is reported as a `CadWarning` and
derived again.
"""

from __future__ import annotations

import hashlib
import json
import warnings
from pathlib import Path
from typing import Any

from hyperarc.cad.bodies import CadWarning, read_cad_bytes
from hyperarc.errors import InputError
from hyperarc.fileio.kinds import mesh_files

#: Bump when the derivation changes, so that old cache files are not reused.
CACHE_VERSION = 4


def content_hash(path: Path) -> str:
    """SHA-256 of a CAD file, or of a folder's mesh files (names and bytes, in name order)."""
    digest = hashlib.sha256()
    files = mesh_files(path) if path.is_dir() else [path]
    for file in files:
        digest.update(file.name.encode() + b"\0")
        digest.update(read_cad_bytes(file))
    return digest.hexdigest()


def cache_folder() -> Path:
    """The user's cache folder for derived models (created when a model is first written)."""
    import platformdirs

    return Path(platformdirs.user_cache_dir("hyperarc", appauthor=False))


def cache_path(path: Path, options_key: str) -> Path:
    """Where the derived model of `path` is cached: in `cache_folder`, never beside it.

    The name holds the input's name and the first 16 hex digits of SHA-256 over its content
    hash, the options (`ImportOptions.key`) and the derivation's version; any change to one
    of them is a different file.
    """
    key = hashlib.sha256(f"{content_hash(path)}|{options_key}|{CACHE_VERSION}".encode()).hexdigest()
    return cache_folder() / f"{path.name}.{key[:16]}.json"


def read_cache(target: Path) -> dict[str, Any] | None:
    """The cached model document at `target` (`CadModel.to_json`), or None when there is
    none, it is of another version, or it cannot be read (then a `CadWarning` says why)."""
    from hyperarc.fileio.reader import read_document

    if not target.is_file():
        return None
    try:
        data = read_document(target, json_only=True)
    except InputError as exc:
        damaged(str(exc))
        return None
    if not isinstance(data, dict):
        damaged(f"{target}: expected a JSON object")
        return None
    if data.get("cache_version") != CACHE_VERSION:
        return None
    return data


def damaged(reason: str) -> None:
    """Say that a cache file is not used, and why (`reason` names the file); it is derived
    again and replaced."""
    warnings.warn(f"damaged cache file, derived again: {reason}", CadWarning, stacklevel=3)


def write_cache(target: Path, data: dict[str, Any]) -> None:
    """Best effort: a cache that cannot be written only costs the next run its time."""
    import contextlib

    from hyperarc.fileio.output import write_text_atomically

    with contextlib.suppress(OSError, InputError):
        target.parent.mkdir(parents=True, exist_ok=True)
        write_text_atomically(target, json.dumps(data))


__all__ = [
    "CACHE_VERSION",
    "cache_folder",
    "cache_path",
    "content_hash",
    "damaged",
    "read_cache",
    "write_cache",
]
