"""Weights files: a weight per task, the cost ``--cost FILE`` (`plans.costs.TaskWeights`).

A weights file is YAML (or JSON), optionally under a ``weights`` key::

    FPMB|A: 5        # the task that takes A off FPMB (sides in any order, parts joined by +)
    F|P: 0

Every task the file does not name weighs 1. Sides are written as in the seed's list syntax
(`hyperarc.plans.costs.parse_side`); a weight is a finite number from 0 to
`plans.costs.MAX_WEIGHT`. The file is read through `readwrite.reader` like every input.
"""

from __future__ import annotations

import math
from pathlib import Path

from hyperarc.errors import InputError, excerpt
from hyperarc.model.assembly import Assembly
from hyperarc.plans.costs import MAX_WEIGHT, WEIGHT_RANGE, TaskWeights, parse_side
from hyperarc.readwrite.reader import read_document


def read_task_weights(assembly: Assembly, path: str | Path) -> TaskWeights:
    """A weights file: a YAML/JSON mapping of tasks ``X|Y`` to numbers >= 0 (see the module
    docstring); every other task weighs 1."""
    source = str(path)
    document = read_document(path)
    if isinstance(document, dict) and set(document) == {"weights"}:
        document = document["weights"]
    if not isinstance(document, dict) or not document:
        raise InputError(source, None, "expected a mapping of tasks 'X|Y' to numbers")
    tasks: dict[tuple[int, int], float] = {}
    names: dict[tuple[int, int], str] = {}
    for key, value in document.items():
        place = str(key)
        sides = place.split("|")
        if len(sides) != 2:
            raise InputError(source, place, "expected a task 'X|Y' (two sides joined by '|')")
        try:
            first, second = (parse_side(assembly, s) for s in sides)
        except KeyError as exc:
            raise InputError(source, place, f"unknown part or subassembly {exc}") from None
        if first == 0 or second == 0 or first & second:
            raise InputError(source, place, "expected two non-empty sides without common parts")
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise InputError(source, place, f"expected a number, got {value!r}")
        if not (math.isfinite(value) and 0 <= value <= MAX_WEIGHT):
            raise InputError(source, place, f"expected {WEIGHT_RANGE}, got {excerpt(value)}")
        parent = first | second
        key_masks = (parent, min(first, second))
        if key_masks in tasks:
            raise InputError(source, place, "task given twice")
        tasks[key_masks] = float(value)
        names[key_masks] = place
    return TaskWeights(tasks, source, names)
