"""The STEP conversion process starts light: it loads the kernel without trimesh (cascadio's
optional trimesh hook would import all of trimesh, about 1 s of CPU, for nothing: the
process only makes the GLB the parent reads)."""

from __future__ import annotations

import subprocess
import sys

CHECK = """
import sys
from hyperarc.cad.step import kernel
cascadio = kernel()
assert callable(cascadio.load)
print(sorted(m for m in sys.modules if m.split('.')[0] == 'trimesh'))
import trimesh  # still importable afterwards, in a process that wants it
print(trimesh.Trimesh.__name__)
"""


def test_the_kernel_loads_without_trimesh() -> None:
    done = subprocess.run(
        [sys.executable, "-c", CHECK], capture_output=True, text=True, check=True, timeout=120
    )
    assert done.stdout.splitlines() == ["[]", "Trimesh"]
