"""urdf2dh of every serial chain (root -> each leaf) of the URDFs in robots/ reproduces its FK."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import robokin
from robokin.dh import DHConvention, dh_from_robot, fk_dh
from robokin.errors import ConversionError

ROBOTS = Path(__file__).resolve().parents[2] / "robots"


def _chains() -> list[tuple[str, str, str]]:
    out = []
    for path in sorted(ROBOTS.glob("*.urdf")):
        robot = robokin.load(str(path))
        parents = {j.parent for j in robot.joints}
        for leaf in (name for name in robot.link_names if name not in parents):
            out.append((path.name, robot.root, leaf))
    return out


CHAINS = _chains()


def _path_types(robot, tip: str) -> list[str]:  # type: ignore[no-untyped-def]
    by_child = {j.child: j for j in robot.joints}
    types, link = [], tip
    while link != robot.root:
        j = by_child[link]
        types.append("mimic" if j.mimic is not None and j.type != "fixed" else j.type)
        link = j.parent
    return types


def test_robots_folder_has_chains() -> None:
    assert {"planar3r.urdf", "puma560.urdf", "panda.urdf"} <= {c[0] for c in CHAINS}


@pytest.mark.parametrize("convention", list(DHConvention))
@pytest.mark.parametrize(("file", "base", "tip"), CHAINS)
def test_chain_fk_is_reproduced(file: str, base: str, tip: str, convention: DHConvention) -> None:
    robot = robokin.load(str(ROBOTS / file))
    types = _path_types(robot, tip)
    if any(t in ("planar", "floating", "mimic") for t in types):
        with pytest.raises(ConversionError):
            dh_from_robot(robot, base, tip, convention)
        return
    if not any(t in ("revolute", "continuous", "prismatic") for t in types):
        pytest.skip("no movable joint on this chain")
    table = dh_from_robot(robot, base, tip, convention)
    names = [r.name for r in table.rows]
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = {name: float(v) for name, v in zip(names, rng.uniform(-1.5, 1.5, len(names)))}
        q_robot = np.array([q.get(n, 0.0) for n in robot.joint_names])
        expected = robot.fk(q_robot, link=tip)
        got = fk_dh(table, np.array([q[n] for n in names]))
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9)
    # limits carried over
    for row in table.rows:
        limit = robot.joint(row.name).limit
        if robot.joint(row.name).type != "continuous" and limit is not None and limit.lower is not None:
            assert (row.lower, row.upper) == (limit.lower, limit.upper)
