"""Short labels for subassemblies, so that pictures of big products stay readable.

The seed's figures name a subassembly by the one-letter names of its parts (``FPMA``). Real
part names are longer (``cartridge_001``), and joining them makes boxes wider than the page.
`PartLabels` picks one short symbol per part — the names themselves when they are one
character, else their initials when those are unique, else 1-based part indices — and, when
the symbols are not the names, the picture carries a legend table (symbol -> name).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from hyperarc.model.assembly import bits


@dataclass(frozen=True)
class PartLabels:
    """One symbol per part and how node labels are built from them."""

    names: tuple[str, ...]
    symbols: tuple[str, ...]

    @property
    def needs_legend(self) -> bool:
        return self.symbols != self.names

    @property
    def single_characters(self) -> bool:
        return all(len(s) == 1 for s in self.symbols)

    def legend(self) -> list[tuple[str, str]]:
        """``(symbol, part name)`` rows, in part order."""
        return list(zip(self.symbols, self.names, strict=True))

    def node_label(self, mask: int) -> str:
        """A subassembly's short label: ``FPMA``, ``1346``, or ``1-7,9,12`` past 9 parts."""
        members = list(bits(mask))
        if self.single_characters:
            return "".join(self.symbols[i] for i in members)
        if self.symbols == self.names:
            return "+".join(self.names[i] for i in members)
        return _ranges([i + 1 for i in members])


def _ranges(numbers: list[int]) -> str:
    """``[1, 2, 3, 5, 7, 8]`` -> ``1-3,5,7,8`` (runs of three or more collapse)."""
    pieces: list[str] = []
    k = 0
    while k < len(numbers):
        j = k
        while j + 1 < len(numbers) and numbers[j + 1] == numbers[j] + 1:
            j += 1
        if j - k >= 2:
            pieces.append(f"{numbers[k]}-{numbers[j]}")
        else:
            pieces.extend(str(n) for n in numbers[k : j + 1])
        k = j + 1
    return ",".join(pieces)


def part_labels(names: Sequence[str]) -> PartLabels:
    """Choose the symbols for parts called `names` (see the module docstring)."""
    names = tuple(names)
    if all(len(n) == 1 for n in names):
        return PartLabels(names, names)
    initials = tuple(n[:1].upper() for n in names)
    if len(set(initials)) == len(initials) and all(i.isalpha() for i in initials):
        return PartLabels(names, initials)
    return PartLabels(names, tuple(str(k + 1) for k in range(len(names))))


__all__ = ["PartLabels", "part_labels"]
