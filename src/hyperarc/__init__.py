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

from importlib.metadata import PackageNotFoundError, version

from hyperarc.andor import AndOrGraph, Hyperarc, generate, to_networkx
from hyperarc.errors import HyperarcError, InputError, LimitExceeded, MissingTool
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

try:
    __version__ = version("hyperarc")
except PackageNotFoundError:  # running from a source tree that was never installed
    __version__ = "0+unknown"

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
