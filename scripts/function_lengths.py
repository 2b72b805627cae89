"""List the functions of src/hyperarc whose body (after the docstring) is longer than N lines.

Issue 11 asks for no function over about 80 lines unless it is one kernel explained in its
docstring; this prints the table to look at (longest first), it does not judge:

    .venv/bin/python scripts/function_lengths.py          # bodies over 80 lines
    .venv/bin/python scripts/function_lengths.py 60       # over 60
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src"


def body_lines(node: ast.FunctionDef | ast.AsyncFunctionDef) -> int:
    """Lines from the first statement after the docstring to the last one."""
    body = node.body
    first = body[0]
    if (
        isinstance(first, ast.Expr)
        and isinstance(first.value, ast.Constant)
        and isinstance(first.value.value, str)
    ):
        body = body[1:]
    if not body:
        return 0
    return (body[-1].end_lineno or body[-1].lineno) - body[0].lineno + 1


def long_functions(limit: int) -> list[tuple[int, str]]:
    rows = []
    for path in sorted((SRC / "hyperarc").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                lines = body_lines(node)
                if lines > limit:
                    rows.append((lines, f"{path.relative_to(SRC)}:{node.lineno}:{node.name}"))
    return sorted(rows, reverse=True)


def main() -> None:
    limit = int(sys.argv[1]) if len(sys.argv) > 1 else 80
    rows = long_functions(limit)
    print(f"functions with a body over {limit} lines: {len(rows)}")
    for lines, where in rows:
        print(f"{lines:6d}  {where}")


if __name__ == "__main__":
    main()
