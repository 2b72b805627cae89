"""Which hyperarc packages each package imports (every import statement, also inside functions).

The layering of docs/ARCHITECTURE.md is read off this table:

    .venv/bin/python scripts/import_layers.py
"""

from __future__ import annotations

import ast
from collections import defaultdict
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "hyperarc"


def _unit(module: str) -> str:
    """The package (or top-level module) of ``hyperarc.x.y``: ``x``."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def imports_by_unit() -> dict[str, set[str]]:
    edges: dict[str, set[str]] = defaultdict(set)
    for path in PACKAGE.rglob("*.py"):
        relative = path.relative_to(PACKAGE).with_suffix("").parts
        unit = relative[0]
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module]
            elif isinstance(node, ast.Import):
                names = [alias.name for alias in node.names]
            else:
                continue
            for name in names:
                if name.startswith("hyperarc.") and _unit(name) != unit:
                    edges[unit].add(_unit(name))
    return edges


def main() -> None:
    for unit, others in sorted(imports_by_unit().items()):
        print(f"{unit:14s} -> {', '.join(sorted(others))}")


if __name__ == "__main__":
    main()
