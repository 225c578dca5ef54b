"""Real 6-7 DOF arms from the corpus, for IK tests and benchmarks: path, base link, tip link.

Each entry's chain from ``base`` to ``tip`` has ``dof`` joint variables (``tests/corpus/
test_arms.py`` checks it, and that the list has a chain with continuous joints and one with
prismatic joints). Paths are absolute; the files are vendored as published (no meshes).

    from tests.corpus.arms import ARMS
    for arm in ARMS:
        robot = robokin.load(arm.path, problems=[])   # tolerant, as the CLI reads it
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

__all__ = ["Arm", "ARMS"]

_HERE = Path(__file__).resolve().parent


@dataclass(frozen=True)
class Arm:
    """One arm: ``path`` (absolute), ``base`` and ``tip`` link names, ``dof`` of the chain,
    the joint types on the chain (``kinds``), and where it comes from."""

    name: str
    path: Path
    base: str
    tip: str
    dof: int
    kinds: tuple[str, ...]
    source: str


def _arm(name: str, rel: str, base: str, tip: str, dof: int, kinds: tuple[str, ...], source: str) -> Arm:
    return Arm(name, _HERE / rel, base, tip, dof, kinds, source)


ARMS: tuple[Arm, ...] = (
    _arm("iiwa14", "drake-models/iiwa_description/urdf/iiwa14_no_collision.urdf", "iiwa_link_0", "iiwa_link_ee",
         7, ("revolute",), "KUKA LBR iiwa 14, drake_models"),
    _arm("panda", "drake-models/franka_description/urdf/panda_arm.urdf", "panda_link0", "panda_link8",
         7, ("revolute",), "Franka Emika Panda, drake_models"),
    _arm("jaco7", "drake-models/jaco_description/urdf/j2s7s300_arm.urdf", "base", "j2s7s300_link_7",
         7, ("continuous", "revolute"), "Kinova Jaco 2 7-DOF, drake_models: four continuous joints"),
    _arm("kinova6", "example-robot-data/kinova_description/robots/kinova.urdf", "base", "j2s6s200_end_effector",
         6, ("continuous", "revolute"), "Kinova Jaco 2 6-DOF, example-robot-data: three continuous joints"),
    _arm("ur5", "example-robot-data/ur_description/urdf/ur5_robot.urdf", "base_link", "tool0",
         6, ("revolute",), "Universal Robots UR5, example-robot-data"),
    _arm("xarm7", "example-robot-data/xarm_description/urdf/xarm7.urdf", "link_base", "link_eef",
         7, ("revolute",), "UFactory xArm 7, example-robot-data"),
    _arm("tiago_arm", "example-robot-data/tiago_description/robots/tiago_no_hand.urdf", "torso_lift_link",
         "arm_tool_link", 7, ("revolute",), "PAL Robotics TIAGo arm, example-robot-data"),
    _arm("stretch", "hello-robot-stretch/stretch_urdf/RE1V0/stretch_description_RE1V0_tool_stretch_gripper.urdf",
         "base_link", "link_wrist_yaw", 6, ("prismatic", "revolute"),
         "Hello Robot Stretch RE1: lift and four telescoping prismatic joints, then the wrist yaw"),
    _arm("lbr_iiwa_pybullet", "pybullet_data/kuka_iiwa/model.urdf", "lbr_iiwa_link_0", "lbr_iiwa_link_7",
         7, ("revolute",), "KUKA LBR iiwa as pybullet ships it"),
)
