"""Merging the splits found along several directions: one row per (node, moving set).

`closed_sets._merge_directions` groups rows by a sort on packed keys; past 64 parts the key
is a hash, and rows whose hashes agree are compared word by word. Checked against a
dictionary, also with a hash so weak that most keys collide.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hyperarc.andor import closed_sets
from hyperarc.model.masks import mask_ints


def _reference(owner, moving, bits) -> dict[tuple[int, int], int]:
    out: dict[tuple[int, int], int] = {}
    for o, m, b in zip(owner.tolist(), mask_ints(moving), bits.tolist(), strict=True):
        out[(o, m)] = out.get((o, m), 0) | b
    return out


@st.composite
def _rows(draw, words: int):
    n_rows = draw(st.integers(1, 60))
    distinct = draw(
        st.lists(st.integers(0, 2 ** (64 * words) - 1), min_size=1, max_size=8, unique=True)
    )
    owner = np.array(draw(st.lists(st.integers(0, 5), min_size=n_rows, max_size=n_rows)))
    picks = draw(st.lists(st.sampled_from(distinct), min_size=n_rows, max_size=n_rows))
    moving = np.array(
        [[(p >> (64 * w)) & (2**64 - 1) for w in range(words)] for p in picks], dtype=np.uint64
    )
    bits = np.array(
        draw(st.lists(st.integers(1, 63), min_size=n_rows, max_size=n_rows)), dtype=np.uint64
    )
    return np.sort(owner).astype(np.int64), moving, bits


def _check(owner, moving, bits) -> None:
    got_o, got_m, got_b = closed_sets._merge_directions(owner, moving.copy(), bits)
    got = dict(zip(zip(got_o.tolist(), mask_ints(got_m), strict=True), got_b.tolist(), strict=True))
    assert len(got) == len(got_o)  # one row per (owner, moving)
    assert got == _reference(owner, moving, bits)
    assert (np.diff(got_o) >= 0).all()  # grouped by owner


@pytest.mark.parametrize("words", [1, 2, 3])
@settings(max_examples=60, deadline=None)
@given(data=st.data())
def test_merge_equals_a_dictionary(words: int, data) -> None:
    _check(*data.draw(_rows(words)))


@settings(max_examples=60, deadline=None)
@given(rows=_rows(2))
def test_merge_is_exact_when_keys_collide(rows) -> None:
    original = closed_sets.row_keys
    closed_sets.row_keys = lambda words: (words[:, 0] & np.uint64(3)) << np.uint64(60)
    try:
        _check(*rows)
    finally:
        closed_sets.row_keys = original
