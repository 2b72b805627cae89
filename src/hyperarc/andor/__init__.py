"""AND/OR graphs of assembly plans: storage and generation (seed section II)."""

from hyperarc.andor.convert import to_networkx
from hyperarc.andor.generate import Expander, Splits, expand, generate
from hyperarc.andor.graph import AndOrGraph, Hyperarc

__all__ = ["AndOrGraph", "Expander", "Hyperarc", "Splits", "expand", "generate", "to_networkx"]
