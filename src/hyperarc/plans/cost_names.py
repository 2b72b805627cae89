"""The names of the built-in costs, light to import (the CLI's help texts; start-up).

`hyperarc.plans.costs.COSTS` registers a factory under each of these names (a test checks
they agree); `register_cost` adds a user's own at run time, which the help cannot know.
"""

from __future__ import annotations

#: The built-in costs, in the order the help lists them.
BUILT_IN_COSTS = ("operations", "attachments", "complexity", "freedom", "entropy")


def cost_help(lead: str = "") -> str:
    """The ``--cost`` help text: the registry's built-in names, then the other forms.

    >>> cost_help("Cost: ")[:44]
    'Cost: operations | attachments | complexity '
    """
    names = " | ".join(BUILT_IN_COSTS)
    return (
        f"{lead}{names} | name:key=value,... | a weights file (task X|Y -> number, other tasks 1)."
    )


__all__ = ["BUILT_IN_COSTS", "cost_help"]
