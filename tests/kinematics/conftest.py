"""Fixtures for the kinematics tests: the robots of ``robots/``, loaded once per session."""

from __future__ import annotations

from pathlib import Path

import pytest

import robokin

from ..robots_test_helpers import ROBOTS_DIR, robot_urdf_paths


@pytest.fixture(scope="session")
def robots_dir() -> Path:
    """The repository's ``robots/`` folder."""
    return ROBOTS_DIR


@pytest.fixture(scope="session")
def load_robot():
    """A loader that reads each robot file once per session: ``load_robot(path) -> Robot``."""
    cache: dict[Path, robokin.Robot] = {}

    def load(path: str | Path) -> robokin.Robot:
        key = Path(path).resolve()
        if key not in cache:
            cache[key] = robokin.load(key)
        return cache[key]

    return load


def pytest_generate_tests(metafunc: pytest.Metafunc) -> None:
    """Parametrize any test taking ``robot_path`` over every ``robots/*.urdf``."""
    if "robot_path" in metafunc.fixturenames:
        paths = robot_urdf_paths()
        metafunc.parametrize("robot_path", paths, ids=[p.name for p in paths])
