"""Past 20 parts the generator finds nodes by 64-bit row keys; a key naming another node
(a hash collision) must not merge two nodes. Checked with a key so weak that most collide."""

from __future__ import annotations

import sys

import numpy as np

from hyperarc.andor import generate
from hyperarc.synthetic import chain, stack


def _weak_keys(words: np.ndarray) -> np.ndarray:
    return words[:, 0] & np.uint64(7)  # eight keys for every node of the product


def test_colliding_keys_give_the_same_graph(monkeypatch) -> None:
    module = sys.modules["hyperarc.andor.generate"]
    for assembly in (chain(24), stack(70)):
        expected = generate(assembly)
        monkeypatch.setattr(module, "row_keys", _weak_keys)
        graph = generate(assembly)
        monkeypatch.undo()
        assert graph.n_nodes == expected.n_nodes
        assert graph.node_set() == expected.node_set()
        assert graph.hyperarc_set() == expected.hyperarc_set()
