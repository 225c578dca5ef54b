"""The arms listed for IK (tests/corpus/arms.py) are what the list says they are."""

from __future__ import annotations

import pytest

import robokin

from .arms import ARMS
from .corpus import CORPUS


def _chain(robot, base: str, tip: str):
    """The joints from ``base`` down to ``tip``, walking up from the tip by parent joints."""
    by_child = {j.child: j for j in robot.tree_joints}
    out, link = [], tip
    while link != base:
        assert link in by_child, f"{tip} is not below {base}"
        joint = by_child[link]
        out.append(joint)
        link = joint.parent
    return out[::-1]


@pytest.mark.parametrize("arm", ARMS, ids=lambda a: a.name)
def test_each_arm_is_a_6_or_7_dof_chain_of_the_listed_kinds(arm):
    assert arm.path.is_file()
    robot = robokin.load(arm.path, problems=[])
    movable = [j for j in _chain(robot, arm.base, arm.tip) if j.is_movable and j.mimic is None]
    assert len(movable) == arm.dof and arm.dof in (6, 7)
    assert sorted({j.type for j in movable}) == sorted(arm.kinds)


def test_the_list_has_enough_variety_for_ik():
    assert len(ARMS) >= 4
    assert any("continuous" in a.kinds for a in ARMS)
    assert any("prismatic" in a.kinds for a in ARMS)
    assert len({a.path.relative_to(CORPUS).parts[0] for a in ARMS}) >= 4  # publishers
