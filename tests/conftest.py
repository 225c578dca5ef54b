"""Fixtures for the whole suite."""

from __future__ import annotations

import pytest


@pytest.fixture(autouse=True, scope="session")
def _private_mesh_cache(tmp_path_factory):
    """The mesh cache of the test run lives in a temporary folder, never in the user's cache."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("ROBOKIN_CACHE_DIR", str(tmp_path_factory.mktemp("robokin-cache")))
        mp.delenv("ROBOKIN_NO_CACHE", raising=False)
        yield
