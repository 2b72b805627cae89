"""JSON documents compared in tests: what differs between two runs of the same call taken out."""

from __future__ import annotations

from typing import Any


def timeless(document: Any) -> Any:
    """`document` without its wall times (every ``seconds`` key, at any depth), which
    differ between two runs of the same call."""
    if isinstance(document, dict):
        return {k: timeless(v) for k, v in document.items() if k != "seconds"}
    if isinstance(document, list):
        return [timeless(v) for v in document]
    return document
