"""Plans on an AND/OR graph: counts, solution trees, orders, costs and best plans.

`counting` counts solution trees and sequences exactly; `trees` enumerates solution trees,
writes and reads the seed's list syntax and gives a plan's partial order and linear
sequences; `costs` (the cost registry) and `best` (cheapest plans) choose among them.
"""

from hyperarc.plans.counting import (
    count_sequences,
    count_solution_trees,
    sequence_counts,
    tree_counts,
)
from hyperarc.plans.trees import (
    SolutionTree,
    format_tree,
    linear_sequences,
    parse_tree,
    precedence_graph,
    solution_trees,
    solvable_nodes,
    task_name,
    task_sequences,
)

__all__ = [
    "SolutionTree",
    "count_sequences",
    "count_solution_trees",
    "format_tree",
    "linear_sequences",
    "parse_tree",
    "precedence_graph",
    "sequence_counts",
    "solution_trees",
    "solvable_nodes",
    "task_name",
    "task_sequences",
    "tree_counts",
]
