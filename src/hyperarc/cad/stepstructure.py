"""A STEP file's product structure, read from its entities: how many solids it places.

The tessellator gives one mesh per product *instance*; how many solids each holds is in the
file's entities (ISO 10303-21 records ``#n = TYPE(...);``). A product definition's shape is a
representation (``SHAPE_DEFINITION_REPRESENTATION`` of its ``PRODUCT_DEFINITION_SHAPE``),
joined by ``SHAPE_REPRESENTATION_RELATIONSHIP`` s without a transformation to the
representations that hold its solids (``MANIFOLD_SOLID_BREP``, ``BREP_WITH_VOIDS``,
``FACETED_BREP``; a ``MAPPED_ITEM`` counts the solids of the representation it maps). An
assembly places its components with ``NEXT_ASSEMBLY_USAGE_OCCURRENCE`` (relating, related),
so the solids the file places are, from each root definition (one no usage relates),
its own solids plus those of every component, counted once per usage. The import compares
that count with the parts it made (issue 18 item 2).
"""

from __future__ import annotations

import re
from collections import defaultdict
from dataclasses import dataclass

_STRING = re.compile(rb"'(?:[^']|'')*'")
_RECORD = re.compile(rb"#(\d+)\s*=\s*(.*)", re.S)
_TYPE = re.compile(rb"([A-Z_][A-Z0-9_]*)\s*\(", re.I)
_REF = re.compile(rb"#(\d+)")
_SOLIDS = frozenset({b"MANIFOLD_SOLID_BREP", b"BREP_WITH_VOIDS", b"FACETED_BREP"})
_WANTED = _SOLIDS | {
    b"PRODUCT_DEFINITION",
    b"PRODUCT_DEFINITION_SHAPE",
    b"SHAPE_DEFINITION_REPRESENTATION",
    b"SHAPE_REPRESENTATION_RELATIONSHIP",
    b"REPRESENTATION_RELATIONSHIP",
    b"REPRESENTATION_RELATIONSHIP_WITH_TRANSFORMATION",
    b"NEXT_ASSEMBLY_USAGE_OCCURRENCE",
    b"MAPPED_ITEM",
    b"REPRESENTATION_MAP",
}
_RELATIONSHIPS = frozenset({b"REPRESENTATION_RELATIONSHIP", b"SHAPE_REPRESENTATION_RELATIONSHIP"})
#: Deeper assembly nesting than this is taken for a cycle (a malformed file).
_MAX_DEPTH = 64


@dataclass(frozen=True)
class SolidCount:
    """What a STEP file's product structure places.

    `instances`: solids placed, each product definition's solids times its instances;
    `solids`: solid entities in the file; `definitions`: product definitions holding solids;
    `assembly`: whether the file has assembly usages at all.
    """

    instances: int
    solids: int
    definitions: int
    assembly: bool


def _records(data: bytes) -> dict[int, tuple[tuple[bytes, ...], list[int]]]:
    """id -> (entity types, the ids it refers to in order); types only for those counted.

    Strings are blanked first, so names holding ``#12`` or ``;`` cannot be read as
    references or record ends."""
    start = data.find(b"DATA;")
    body = _STRING.sub(b"''", data[start + 5 if start >= 0 else 0 :])
    out: dict[int, tuple[tuple[bytes, ...], list[int]]] = {}
    for chunk in body.split(b";"):
        match = _RECORD.search(chunk)
        if match is None:
            continue
        text = match[2]
        types = tuple(t for t in (t.upper() for t in _TYPE.findall(text)) if t in _WANTED)
        out[int(match[1])] = (types, [int(r) for r in _REF.findall(text)])
    return out


def solid_count(data: bytes) -> SolidCount:
    """The solids a STEP file's product structure places (module docstring)."""
    records = _records(data)
    solids = {k for k, (types, _) in records.items() if _SOLIDS.intersection(types)}
    shape_of: dict[int, int] = {}  # PRODUCT_DEFINITION_SHAPE -> what it defines
    reps_of: dict[int, list[int]] = defaultdict(list)  # product definition -> representations
    linked: dict[int, set[int]] = defaultdict(set)  # representation <-> representation
    usages: list[tuple[int, int]] = []
    maps: dict[int, int] = {}  # REPRESENTATION_MAP -> the representation it maps
    mapped: dict[int, int] = {}  # MAPPED_ITEM -> its REPRESENTATION_MAP
    definitions = set()
    for k, (types, refs) in records.items():
        if b"PRODUCT_DEFINITION" in types:
            definitions.add(k)
        elif b"PRODUCT_DEFINITION_SHAPE" in types and refs:
            shape_of[k] = refs[-1]
        elif b"NEXT_ASSEMBLY_USAGE_OCCURRENCE" in types and len(refs) >= 2:
            usages.append((refs[0], refs[1]))
        elif b"REPRESENTATION_MAP" in types and len(refs) >= 2:
            maps[k] = refs[1]
        elif b"MAPPED_ITEM" in types and refs:
            mapped[k] = refs[0]
        elif b"REPRESENTATION_RELATIONSHIP_WITH_TRANSFORMATION" in types:
            continue  # a component's placement in an assembly, not the product's own shape
        elif _RELATIONSHIPS.intersection(types) and len(refs) >= 2:
            linked[refs[0]].add(refs[1])
            linked[refs[1]].add(refs[0])
    for types, refs in records.values():
        if b"SHAPE_DEFINITION_REPRESENTATION" in types and len(refs) >= 2:
            defined = shape_of.get(refs[0])
            if defined in definitions:
                reps_of[defined].append(refs[1])
    group = _RepresentationGroups(records, linked, solids, mapped, maps)
    own = {d: group.count(reps_of[d], 0) for d in definitions}
    components: dict[int, list[int]] = defaultdict(list)
    for relating, related in usages:
        if relating in definitions and related in definitions:
            components[relating].append(related)
    memo: dict[int, int] = {}

    def placed(definition: int, depth: int) -> int:
        if depth > _MAX_DEPTH:
            return 0
        if definition not in memo:
            memo[definition] = own[definition] + sum(
                placed(c, depth + 1) for c in components[definition]
            )
        return memo[definition]

    components_anywhere = {b for _, b in usages}
    roots = [d for d in sorted(definitions) if d not in components_anywhere]
    instances = sum(placed(d, 0) for d in roots) if definitions else len(solids)
    return SolidCount(
        instances=instances,
        solids=len(solids),
        definitions=sum(1 for d in definitions if own[d]),
        assembly=bool(usages),
    )


class _RepresentationGroups:
    """Solids held by representations: a representation and those linked to it without a
    transformation are one shape (each solid counted once); a ``MAPPED_ITEM`` in it adds the
    solids of the representation it maps, once per mapped item (an instance)."""

    def __init__(
        self,
        records: dict[int, tuple[tuple[bytes, ...], list[int]]],
        linked: dict[int, set[int]],
        solids: set[int],
        mapped: dict[int, int],
        maps: dict[int, int],
    ) -> None:
        self.records, self.linked, self.solid_ids = records, linked, solids
        self.mapped, self.maps = mapped, maps

    def count(self, reps: list[int], depth: int) -> int:
        if depth > _MAX_DEPTH:
            return 0
        seen: set[int] = set()
        stack = list(reps)
        found: set[int] = set()
        instances: list[int] = []
        while stack:
            rep = stack.pop()
            if rep in seen:
                continue
            seen.add(rep)
            stack.extend(self.linked.get(rep, ()))
            record = self.records.get(rep)
            for item in record[1] if record else ():
                if item in self.solid_ids:
                    found.add(item)
                elif item in self.mapped and self.mapped[item] in self.maps:
                    instances.append(self.maps[self.mapped[item]])
        return len(found) + sum(self.count([r], depth + 1) for r in instances)


__all__ = ["SolidCount", "solid_count"]
