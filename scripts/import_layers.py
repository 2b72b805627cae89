"""The layering of docs/ARCHITECTURE.md, checked: which hyperarc packages each package imports.

Every import statement counts (top level, inside functions, under ``TYPE_CHECKING``). The
script prints the table of imports per package and fails (exit 1, one line per fault) when

- a package imports one that `LAYERS` does not allow it to (a layer below may never import
  a layer above it), or
- modules import each other in a cycle (``plans.costs`` -> ``readwrite.weights_file`` ->
  ``plans.costs``), even when one side imports inside a function.

    .venv/bin/python scripts/import_layers.py

``tests/test_layers.py`` runs it, so the build fails on a new fault.
"""

from __future__ import annotations

import ast
import sys
from collections import defaultdict
from collections.abc import Iterator
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "hyperarc"

_BASE = {"errors", "lazy", "progress", "limits", "docschema", "words"}
#: Package (or top-level module) -> the packages it may import. Read bottom-up: each entry
#: names only entries above it in this table, so the table is the layer order.
LAYERS: dict[str, set[str]] = {
    "errors": set(),
    "lazy": set(),
    "docschema": set(),  # JSON Schema builders of the report documents
    "progress": {"errors"},
    "stopping": {"errors"},  # stop signals as an exception, for a program's main thread
    "terminal": {"errors", "progress"},  # progress and warning lines for a person watching
    "limits": {"errors"},  # the bounds of count options, checked where the count is taken
    "words": {"errors"},  # command-line words read as values (strict integers, non-empty paths)
    "fileio": {"errors"},  # bytes in and out: below every domain type
    "examples": {"errors"},  # the bundled example files (paths only)
    "model": {"errors", "fileio"},
    "feasibility": {"model", "errors"},
    "andor": {"model", "feasibility", *_BASE},
    "configmap": set(),
    "manipulation": {"configmap", "fileio", *_BASE},
    "plans": {"andor", "feasibility", "model", "fileio", *_BASE},
    "repair": {"andor", "feasibility", "model", "plans", "fileio", *_BASE},
    "parallel": {"errors", "limits"},
    "schedule": {"andor", "model", "plans", "parallel", "fileio", *_BASE},
    "montecarlo": {"manipulation", "parallel", *_BASE},
    # The formats: each builds or writes a type of the layers below it.
    "readwrite": {"model", "andor", "manipulation", "plans", "fileio", *_BASE},
    "synthetic": {"model", "readwrite", "fileio", *_BASE},
    "cad": {"andor", "model", "plans", "readwrite", "fileio", *_BASE},
    "drawing": {
        "andor", "cad", "configmap", "manipulation", "model", "plans", "readwrite",
        "repair", "schedule", "fileio", *_BASE,
    },
    "export": {"andor", "drawing", "readwrite", "fileio", *_BASE},
    # The manipulation commands as library calls: mechanics, Monte Carlo and pictures.
    "sensorless": {
        "configmap", "manipulation", "montecarlo", "parallel", "drawing", "readwrite",
        "fileio", *_BASE,
    },
    # Picks among the layers by what a path is.
    "inputs": {"cad", "model", "readwrite", "fileio", *_BASE},
    # The assembly commands that write files as library calls: the product read from its path
    # (after the output target is checked), the planning, then its pictures or graph export.
    "assembling": {
        "cad", "drawing", "export", "inputs", "model", "plans", "repair", "schedule", "fileio",
        *_BASE,
    },
    "report": {
        "andor", "cad", "drawing", "manipulation", "model", "plans", "repair", "readwrite",
        "inputs", "montecarlo", "parallel", "schedule", "sensorless", "fileio", *_BASE,
    },
    "batch": {
        "andor", "cad", "inputs", "parallel", "plans", "readwrite", "repair", "report",
        "fileio", *_BASE,
    },
    # Names where each report's schema is (``module:attribute`` strings, loaded on use).
    "schemas": {"errors"},
    "__init__": {
        "andor", "examples", "export", "feasibility", "inputs", "model", "plans", "readwrite",
        *_BASE,
    },
}
#: The command line and ``python -m hyperarc`` sit on top and may import anything.
TOP = {"cli", "__main__"}


def _unit(module: str) -> str:
    """The package (or top-level module) of ``hyperarc.x.y``: ``x``."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(["hyperarc", *parts])


def _imported(node: ast.AST, module: str, is_package: bool) -> list[str]:
    if isinstance(node, ast.Import):
        return [alias.name for alias in node.names]
    if not isinstance(node, ast.ImportFrom):
        return []
    if node.level:  # relative: resolve against this module's package
        base = module.split(".")
        base = base if is_package else base[:-1]
        base = base[: len(base) - node.level + 1]
        stem = ".".join(base + ([node.module] if node.module else []))
    else:
        stem = node.module or ""
    # ``from hyperarc.x import y`` may name the submodule hyperarc.x.y
    return [stem] + [f"{stem}.{alias.name}" for alias in node.names]


# What holds statements: an import is a statement, so it sits in the body (or else, finally,
# handler, case) of a module, class, function or compound statement, never in an expression.
_BLOCKS = (ast.stmt, ast.excepthandler, ast.match_case)


def _statements(tree: ast.Module) -> Iterator[ast.AST]:
    """Every statement of `tree`, nested ones too, without visiting the expressions: the
    same imports as `ast.walk`, at a fraction of the nodes (the quick tier's layer test
    and `land.sh` both run this over the whole package)."""
    todo: list[ast.AST] = list(tree.body)
    while todo:
        node = todo.pop()
        yield node
        for _, value in ast.iter_fields(node):
            if isinstance(value, list):
                todo.extend(v for v in value if isinstance(v, _BLOCKS))


def module_imports() -> dict[str, set[str]]:
    """Module -> the hyperarc modules it imports (only names that are modules)."""
    files = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
    edges: dict[str, set[str]] = {}
    for module, path in files.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        is_package = path.name == "__init__.py"
        found: set[str] = set()
        for node in _statements(tree):
            for name in _imported(node, module, is_package):
                if name in files and name != module and not module.startswith(name + "."):
                    found.add(name)
        edges[module] = found
    return edges


def imports_by_unit(edges: dict[str, set[str]] | None = None) -> dict[str, set[str]]:
    by_unit: dict[str, set[str]] = defaultdict(set)
    for module, targets in (edges or module_imports()).items():
        for target in targets:
            if _unit(target) != _unit(module):
                by_unit[_unit(module)].add(_unit(target))
    return by_unit


def layer_faults(by_unit: dict[str, set[str]]) -> list[str]:
    faults = []
    for unit, others in sorted(by_unit.items()):
        if unit in TOP:
            continue
        if unit not in LAYERS:
            faults.append(f"{unit}: not in LAYERS (scripts/import_layers.py): place it")
            continue
        for other in sorted(others - LAYERS[unit]):
            faults.append(f"{unit} imports {other}, a layer it may not import")
    return faults


def cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    """The module cycles: strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []
    counter = 0

    def visit(start: str) -> None:  # iterative, so deep import chains cannot overflow
        nonlocal counter
        work = [(start, iter(sorted(edges.get(start, ()))))]
        index[start] = low[start] = counter
        counter += 1
        stack.append(start)
        on_stack.add(start)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = counter
                    counter += 1
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(edges.get(child, ())))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                if len(component) > 1:
                    found.append(sorted(component))

    for module in sorted(edges):
        if module not in index:
            visit(module)
    return found


def main() -> int:
    edges = module_imports()
    by_unit = imports_by_unit(edges)
    for unit, others in sorted(by_unit.items()):
        print(f"{unit:14s} -> {', '.join(sorted(others))}")
    faults = layer_faults(by_unit)
    faults += ["import cycle: " + " <-> ".join(c) for c in cycles(edges)]
    for fault in faults:
        print(f"import_layers: {fault}", file=sys.stderr)
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main())
