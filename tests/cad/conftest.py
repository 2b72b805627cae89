"""The CAD tests run the CLI in-process with the QA folder's runner (loaded, not copied)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

_spec = importlib.util.spec_from_file_location(
    "hyperarc_qa_runner", Path(__file__).resolve().parents[1] / "qa" / "conftest.py"
)
assert _spec is not None and _spec.loader is not None
_qa = importlib.util.module_from_spec(_spec)
sys.modules[_spec.name] = _qa  # dataclasses look their module up there
_spec.loader.exec_module(_qa)


@pytest.fixture
def cli():
    return _qa.run_cli


@pytest.fixture
def clean_error():
    return _qa.assert_clean_error
