"""Writing output files so that a failure never leaves a half-written file behind."""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path

from hyperarc.errors import InputError


@contextlib.contextmanager
def atomic_path(target: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path beside `target`; move it onto `target` only on success.

    Writers (matplotlib, graphviz, plain text) write to the yielded path. If they raise,
    the temporary file is removed and `target` is left as it was.
    """
    target = Path(target)
    directory = target.parent if str(target.parent) else Path(".")
    if not directory.is_dir():
        raise InputError(str(target), None, f"output folder '{directory}' does not exist")
    if target.is_dir():
        raise InputError(str(target), None, "expected a file name for the output, found a folder")
    fd, tmp_name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=target.suffix, dir=directory)
    os.close(fd)
    tmp = Path(tmp_name)
    # mkstemp makes the file private; give the result the permissions a plain open() would.
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    try:
        yield tmp
        os.replace(tmp, target)
    finally:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()


def write_text_atomically(target: str | os.PathLike[str], text: str) -> None:
    """Write `text` to `target` atomically (see `atomic_path`)."""
    with atomic_path(target) as tmp:
        tmp.write_text(text, encoding="utf-8")


def write_with(target: str | os.PathLike[str], writer: Callable[[Path], object]) -> None:
    """Call ``writer(tmp_path)`` and move the result onto `target` only if it succeeds."""
    with atomic_path(target) as tmp:
        writer(tmp)


def ensure_directory(path: str | os.PathLike[str]) -> Path:
    """Create an output folder (for ``--draw DIR``) or fail with a one-line error."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise InputError(str(path), None, "expected a folder for the drawings, found a file")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(str(path), None, f"cannot create folder: {exc.strerror}") from exc
    return path
