"""hyperarc: robotic task planning with AND/OR graphs and configuration maps.

The system follows the paper "Task Planning for Robotic Manipulation in Space
Applications" (the seed paper): assembly, disassembly and repair
planning on the AND/OR graph of assembly plans, and discrete manipulation planning with
configuration maps on bounding sets.

The names below are the assembly side's public API; each subpackage lists its own in
``__all__`` (the manipulation side: `hyperarc.manipulation`).

>>> import hyperarc
>>> from hyperarc.synthetic import chain
>>> graph = hyperarc.generate(chain(4))
>>> hyperarc.count_solution_trees(graph), hyperarc.count_sequences(graph)
(5, 6)
>>> hyperarc.format_tree(graph, next(hyperarc.solution_trees(graph)))
'(d0+d1+d2+d3 d0+d1+d2|d3 (d0+d1+d2 d0+d1|d2 (d0+d1 d0|d1 (d0) (d1)) (d2)) (d3))'
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from hyperarc.errors import HyperarcError, InputError, LimitExceeded, MissingTool
from hyperarc.lazy import lazy_exports

if TYPE_CHECKING:
    from hyperarc.andor import AndOrGraph, Hyperarc, generate, to_networkx
    from hyperarc.examples import example
    from hyperarc.export import write_graph
    from hyperarc.feasibility import (
        PredicateChecker,
        PruningChecker,
        SplitChecker,
        default_checkers,
    )
    from hyperarc.inputs import load, load_assembly, register_loader
    from hyperarc.model import Assembly, Attachment, Contact
    from hyperarc.plans.counting import count_sequences, count_solution_trees
    from hyperarc.plans.trees import (
        SolutionTree,
        format_tree,
        linear_sequences,
        parse_tree,
        precedence_graph,
        solution_trees,
        task_sequences,
    )

# Where each public name lives. They are imported on first use (PEP 562), so that
# ``import hyperarc.cli`` or ``hyperarc --help`` does not load numpy, networkx or the
# manipulation side before a command needs them (start-up time, issue 12).
_HOMES = {
    "AndOrGraph": "hyperarc.andor",
    "Hyperarc": "hyperarc.andor",
    "generate": "hyperarc.andor",
    "to_networkx": "hyperarc.andor",
    "example": "hyperarc.examples",
    "write_graph": "hyperarc.export",
    "PredicateChecker": "hyperarc.feasibility",
    "PruningChecker": "hyperarc.feasibility",
    "SplitChecker": "hyperarc.feasibility",
    "default_checkers": "hyperarc.feasibility",
    "load": "hyperarc.inputs",
    "load_assembly": "hyperarc.inputs",
    "register_loader": "hyperarc.inputs",
    "Assembly": "hyperarc.model",
    "Attachment": "hyperarc.model",
    "Contact": "hyperarc.model",
    "count_sequences": "hyperarc.plans.counting",
    "count_solution_trees": "hyperarc.plans.counting",
    "SolutionTree": "hyperarc.plans.trees",
    "format_tree": "hyperarc.plans.trees",
    "linear_sequences": "hyperarc.plans.trees",
    "parse_tree": "hyperarc.plans.trees",
    "precedence_graph": "hyperarc.plans.trees",
    "solution_trees": "hyperarc.plans.trees",
    "task_sequences": "hyperarc.plans.trees",
}


_exported, __dir__ = lazy_exports(__name__, _HOMES, globals())


def __getattr__(name: str) -> Any:
    if name != "__version__":
        return _exported(name)
    from importlib.metadata import PackageNotFoundError, version

    try:
        value = version("hyperarc")
    except PackageNotFoundError:  # a source tree that was never installed
        value = "0+unknown"
    globals()[name] = value
    return value


__all__ = [
    "AndOrGraph",
    "Assembly",
    "Attachment",
    "Contact",
    "Hyperarc",
    "HyperarcError",
    "InputError",
    "LimitExceeded",
    "MissingTool",
    "PredicateChecker",
    "PruningChecker",
    "SolutionTree",
    "SplitChecker",
    "__version__",
    "count_sequences",
    "count_solution_trees",
    "default_checkers",
    "example",
    "format_tree",
    "generate",
    "linear_sequences",
    "load",
    "load_assembly",
    "parse_tree",
    "precedence_graph",
    "register_loader",
    "solution_trees",
    "task_sequences",
    "to_networkx",
    "write_graph",
]
