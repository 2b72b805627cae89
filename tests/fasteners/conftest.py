"""Imports in these tests keep derived models in a temporary user cache, never the home
folder's (platformdirs honours XDG_CACHE_HOME); subprocesses inherit it."""

from __future__ import annotations

import pytest


@pytest.fixture(autouse=True, scope="session")
def _user_cache_in_a_temporary_folder(tmp_path_factory):
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("XDG_CACHE_HOME", str(tmp_path_factory.mktemp("user-cache")))
        yield
