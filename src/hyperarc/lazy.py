"""Package attributes imported on first use (PEP 562), for start-up time (issue 12).

A package's ``__init__`` names what it offers and where each name lives; importing the package
(or any of its submodules, which runs the ``__init__``) then costs nothing until a name is
used. ``hyperarc --help`` thus loads no numpy, pydantic or networkx.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from importlib import import_module
from typing import Any


def lazy_exports(
    package: str, homes: Mapping[str, str], namespace: dict[str, Any]
) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """``(__getattr__, __dir__)`` for `package`: name -> module that defines it.

    A name, once imported, is stored in the package's `namespace` so later lookups are plain.
    """

    def __getattr__(name: str) -> Any:
        home = homes.get(name)
        if home is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(import_module(home), name)
        namespace[name] = value
        return value

    def __dir__() -> list[str]:
        return sorted(set(namespace) | set(homes))

    return __getattr__, __dir__


__all__ = ["lazy_exports"]
