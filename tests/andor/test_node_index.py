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


def test_one_batch_far_larger_than_the_table_gets_distinct_ids() -> None:
    # chain(200)'s second wave finds 20,000 nodes in one batch: the table must grow to fit
    # them at once (it once grew by a fixed factor and then probed a full table forever).
    module = sys.modules["hyperarc.andor.generate"]
    nodes = module._HashedNodes(stack(70))
    rng = np.random.default_rng(7)
    rows = np.unique(rng.integers(0, 2**63, size=(60_000, 2), dtype=np.uint64), axis=0)
    ids = nodes.keys(np.concatenate([rows, rows[::-1]]))
    assert len(np.unique(ids[: len(rows)])) == len(rows)
    assert (ids[: len(rows)] == ids[len(rows) :][::-1]).all()  # the same row, the same id
    assert (nodes.rows[ids[: len(rows)]] == rows).all()
