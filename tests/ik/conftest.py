"""Arms for the IK tests: every root-to-leaf chain with joint variables of every robot in robots/,
and the solvers to run them with (every registered backend that is available)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

import robokin
from tests.cli.conftest import run  # noqa: F401 - the CLI runner fixture

ROBOTS = Path(__file__).resolve().parents[2] / "robots"
SOLVERS = ("lm", "newton", "trac", "pinocchio", "analytic")


@lru_cache(maxsize=None)
def load(name: str) -> robokin.Robot:
    return robokin.load(ROBOTS / name)


def chains() -> list[tuple[str, str]]:
    """(robot file, tip) for the deepest leaf of each robot with movable joints."""
    out = []
    for path in sorted([*ROBOTS.glob("*.urdf"), *ROBOTS.glob("*.urdf.xacro")]):
        robot = load(path.name)
        cr = robot.compiled
        best = None
        for link in cr.links:
            if any(other.parent == cr.link_index[link.name] for other in cr.links):
                continue  # not a leaf
            n = cr.chain(None, link.name).n
            if n and (best is None or n > best[1]):
                best = (link.name, n)
        if best is not None:
            out.append((path.name, best[0]))
    return out


def sampling_bounds(robot: robokin.Robot) -> tuple[np.ndarray, np.ndarray]:
    """Limits, with unbounded angles in [-pi, pi] and unbounded lengths in [-0.5, 0.5] m."""
    cr = robot.compiled
    lo = np.where(np.isfinite(cr.lower), cr.lower, np.where(cr.angular, -np.pi, -0.5))
    hi = np.where(np.isfinite(cr.upper), cr.upper, np.where(cr.angular, np.pi, 0.5))
    return lo, hi


def random_q(robot: robokin.Robot, n: int, seed: int) -> np.ndarray:
    lo, hi = sampling_bounds(robot)
    return np.random.default_rng(seed).uniform(lo, hi, (n, robot.dof))


@pytest.fixture(params=SOLVERS)
def solver(request):  # type: ignore[no-untyped-def]
    """Every built-in backend; one that is not available must say why (pinocchio is a test extra, so
    in CI every one of them runs)."""
    entry = next(e for e in robokin.available_solvers() if e.name == request.param)
    assert entry.available, f"solver {request.param} is unavailable: {entry.error or entry.missing()}"
    return request.param


@pytest.fixture
def propose():  # type: ignore[no-untyped-def]
    """The guarantee tests' proposing backend (tests/ik/_proposing.py), registered through
    robokin.ik.register, the path built-ins and plugins take, for one test."""
    from robokin.ik import registry

    from ._proposing import NAME, ProposingBackend

    backend = ProposingBackend()
    robokin.ik.register(backend)
    yield backend
    registry.unregister(NAME)
