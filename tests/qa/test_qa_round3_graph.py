"""Hostile round 3 (issue 24) H8: 10,000 loose parts with --max-nodes 10 (a one-node graph)
took 19 s on a quiet machine, two thirds of it turning 157-word masks into integers for the
dead-end explanation, and then 3.5 s and 400 MB in the flood fills' union tables (one full
157-word table per byte of the mask). The reproducer must answer correctly and within a
bound."""

from __future__ import annotations

import time

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hyperarc.model.masks import UnionTable, mask_int, n_words, words_of_ints


@settings(max_examples=50, deadline=None, derandomize=True, database=None)
@given(words=st.lists(st.integers(0, 2**64 - 1), min_size=1, max_size=160), flat=st.booleans())
def test_mask_int_is_the_sum_of_its_words(words, flat) -> None:
    masks = np.array([words, words[::-1]], dtype=np.uint64)
    if flat:
        assert mask_int(masks[:, 0], 1) == words[-1]
    for k, row in enumerate((words, words[::-1])):
        assert mask_int(masks, k) == sum(w << (64 * i) for i, w in enumerate(row))


@st.composite
def _neighbour_sets(draw):
    """A product of 1 to 300 parts and each part's neighbour set: empty, local (a few
    parts nearby, as contacts are) or scattered over the whole mask."""
    n = draw(st.integers(1, 300))
    kind = draw(st.sampled_from(["empty", "local", "scattered"]))
    per_part = [0] * n
    if kind != "empty":
        pairs = st.tuples(
            st.integers(0, n - 1), st.integers(-9, 9) if kind == "local" else st.integers(0, n - 1)
        )
        for i, j in draw(st.lists(pairs, max_size=4 * n)):
            per_part[i] |= 1 << (min(max(i + j, 0), n - 1) if kind == "local" else j)
    masks = draw(st.lists(st.integers(0, 2**n - 1), min_size=1, max_size=8))
    return n, per_part, masks


@settings(max_examples=80, deadline=None, derandomize=True, database=None)
@given(case=_neighbour_sets())
def test_union_table_is_the_union_of_the_members_sets(case) -> None:
    n, per_part, masks = case
    table = UnionTable(per_part, n)
    got = table.on_words(words_of_ints(masks, n_words(n)))
    for mask, row in zip(masks, got, strict=True):
        union = 0
        for i in range(n):
            if mask >> i & 1:
                union |= per_part[i]
        assert sum(int(w) << (64 * k) for k, w in enumerate(row)) == union


def test_union_tables_cover_only_the_words_the_parts_touch() -> None:
    # 10,000 parts: without contacts there is nothing to look up; along a chain each byte's
    # eight parts touch at most two words (was: 1,250 tables of 157 words, 400 MB).
    n = 10_000
    assert UnionTable([0] * n, n).tables == []
    chain = [(1 << max(i - 1, 0)) | (1 << min(i + 1, n - 1)) for i in range(n)]
    tables = UnionTable(chain, n).tables
    assert len(tables) == n // 8
    assert max(t.shape[1] for t in tables) <= 2
    assert sum(t.nbytes for t in tables) <= n // 8 * 256 * 2 * 8  # 5 MB


@pytest.mark.slow
def test_h8_ten_thousand_loose_parts_with_max_nodes_10(cli, tmp_path) -> None:
    """python3 -c "print('name: t\\nparts: [' + ', '.join(f'P{i}' for i in range(10000)) + ']')"
    > p10k.yaml; hyperarc graph p10k.yaml --max-nodes 10"""
    file = tmp_path / "p10k.yaml"
    file.write_text("name: t\nparts: [" + ", ".join(f"P{i}" for i in range(10000)) + "]\n")
    start = time.monotonic()
    run = cli("graph", file, "--max-nodes", "10")
    assert run.code == 0, run.err
    assert "nodes          1  (dead ends: 1)" in run.out
    assert time.monotonic() - start < 60  # 5.4 s on the loaded 2-core machine (main: 16 s)
