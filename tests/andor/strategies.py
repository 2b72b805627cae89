"""Hypothesis strategies: random small assemblies as native documents."""

from __future__ import annotations

from hypothesis import strategies as st

AXES = ["+x", "-x", "+y", "-y", "+z", "-z"]


@st.composite
def assembly_documents(draw, min_parts: int = 2, max_parts: int = 8) -> dict:
    """A random but valid assembly document.

    Contacts get random `free` lists; declared blocking may also block a locally free
    direction (the global stage then restricts the local one);
    some attachments are permanent; the stability mode and the all-in-contact flag vary.
    """
    n = draw(st.integers(min_parts, max_parts))
    # Sometimes two declared diagonal directions besides the axes (with their opposites).
    extra = draw(st.booleans())
    axes = AXES + (["+d", "-d", "+e", "-e"] if extra else [])
    parts = [f"p{k}" for k in range(n)]
    pairs = [(i, j) for i in range(n) for j in range(i + 1, n)]
    chosen = (
        draw(st.lists(st.sampled_from(pairs), unique=True, max_size=len(pairs))) if pairs else []
    )
    contacts = []
    for i, j in chosen:
        if draw(st.booleans()):
            i, j = j, i
        if draw(st.integers(0, 2)) == 0:
            contacts.append([parts[i], parts[j]])
        else:
            free = draw(st.lists(st.sampled_from(axes), unique=True, min_size=0, max_size=4))
            contacts.append({"parts": [parts[i], parts[j]], "free": free})
    blocking: dict[str, dict[str, list[str]]] = {}
    for _ in range(draw(st.integers(0, 3 * n))):
        d = draw(st.sampled_from(axes))
        i = draw(st.integers(0, n - 1))
        j = draw(st.integers(0, n - 1))
        if i == j:
            continue
        hits = blocking.setdefault(d, {}).setdefault(parts[i], [])
        if parts[j] not in hits:
            hits.append(parts[j])
    attachments = []
    for i, j in draw(st.lists(st.sampled_from(pairs), unique=True, max_size=3)) if pairs else []:
        attachments.append(
            {"parts": [parts[i], parts[j]], "kind": "weld" if draw(st.booleans()) else "bolt"}
        )
    document = {
        "directions": {"+d": [1, 1, 0], "+e": [0, 1, -1]} if extra else {},
        "parts": parts,
        "contacts": contacts,
        "blocking": blocking,
        "attachments": attachments,
        "stability": draw(st.sampled_from(["contacts", "contacts", "attachments", "none"])),
        "all_in_contact": draw(st.booleans()) if not contacts else False,
    }
    if n >= 3 and draw(st.booleans()):
        group = draw(st.lists(st.sampled_from(parts), unique=True, min_size=2, max_size=3))
        document["unstable"] = [group]
    return document
