"""Shared fixtures of the self-collision tests: the vendored Panda (meshes and published SRDF)."""

from __future__ import annotations

from pathlib import Path

import pytest

pytest.importorskip("coal")

DATA = Path(__file__).parent / "data" / "example-robot-data"
PANDA_URDF = DATA / "robots" / "panda_description" / "urdf" / "panda.urdf"
PANDA_SRDF = DATA / "robots" / "panda_description" / "srdf" / "panda.srdf"
ROBOTS = Path(__file__).resolve().parents[2] / "robots"


@pytest.fixture(scope="session")
def panda_meshes():
    """(robot, geometry) of the published Panda with its collision meshes."""
    import robokin
    from robokin.collision import collision_geometry

    robot = robokin.load(PANDA_URDF)
    return robot, collision_geometry(robot, package_paths=[DATA])


from tests.cli.conftest import run  # noqa: E402,F401 - the CLI runner fixture
