"""Goal objects, their residual Jacobians against finite differences, and robokin ik --goals."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import robokin
from robokin.ik import goals as G
from robokin.ik.backends.bio_model import GoalModel, problem_variables

ROOT = Path(__file__).resolve().parents[2]
ROBOTS = ROOT / "robots"
EXAMPLES = ROBOTS / "examples"


def test_every_goal_residual_jacobian_matches_finite_differences() -> None:
    robot = robokin.load(ROBOTS / "panda.urdf")
    T = robot.fk(np.full(robot.dof, 0.3), link="panda_link8")
    goals = [G.Pose("panda_link8", T, axis_weights=[1, 1, 0.5, 1, 0, 1]),
             G.Pose("panda_link8", T, base="panda_link3"),
             G.Position("panda_link4", [0.1, 0.2, 0.3]), G.Orientation("panda_link6", np.eye(3)),
             G.LookAt("panda_link7", [0, 0, 1], [0.5, 0.2, 0.3], weight=0.5),
             G.Direction("panda_link5", [1, 0, 0], [0, 1, 1]), G.JointCentre(weight=0.1),
             G.MinimalDisplacement(weight=0.2), G.Manipulability("panda_link8", weight=0.1)]
    v = problem_variables(robot, goals)
    cr = robot.compiled
    model = GoalModel(robot, goals, v, np.zeros(robot.dof), cr.lower[v], cr.upper[v])
    X = np.random.default_rng(0).uniform(cr.lower[v], cr.upper[v], (4, len(v)))
    r0, J = model.residuals(X, jacobian=True)
    h = 1e-7
    fd = np.stack([(model.residuals(X + h * np.eye(len(v))[k])[0] - r0) / h for k in range(len(v))], axis=-1)
    row = 0
    for goal, size in zip(goals, model.sizes):
        assert np.abs(J[:, row:row + size] - fd[:, row:row + size]).max() < 2e-5, goal.kind
        row += size


def test_goal_errors_are_robokins_fk_not_the_search() -> None:
    """errors() at a known configuration: the pose error of the pose itself is 0, of a shifted one the shift."""
    robot = robokin.load(ROBOTS / "ur5.urdf")
    q = np.array([0.1, -0.5, 0.7, 0.2, 0.3, 0.4])
    T = robot.fk(q, link="tool0")
    shifted = T.copy()
    shifted[:3, 3] += [0.03, -0.04, 0.0]
    goals = [G.Pose("tool0", T), G.Pose("tool0", shifted), G.Direction("tool0", [0, 0, 1], T[:3, 0])]
    v = problem_variables(robot, goals)
    model = GoalModel(robot, goals, v, q, robot.compiled.lower, robot.compiled.upper)
    e = model.errors(q)
    assert e[0, 0] < 1e-12 and e[0, 1] < 1e-12
    assert abs(e[1, 0] - 0.05) < 1e-12 and e[1, 1] < 1e-12
    assert abs(e[2, 1] - np.pi / 2) < 1e-9 and np.isnan(e[2, 0])


def test_the_example_goal_files_solve(run) -> None:  # type: ignore[no-untyped-def]
    res = run("ik", ROBOTS / "hand5.urdf", "--goals", EXAMPLES / "hand5_grasp.goals.yaml", "--format", "json")
    assert res.exit_code == 0, res.stdout + res.stderr
    doc = res.json()
    assert doc["success"] and doc["solver"] == "bio" and len(doc["goals"]) == 6
    assert all(g["met"] for g in doc["goals"][:5]) and doc["goals"][5]["met"] is None
    robot = robokin.load(ROBOTS / "hand5.urdf")
    q = [doc["joints"][n] for n in robot.joint_names]
    assert np.linalg.norm(robot.fk(q, link="index_tip")[:3, 3] - [0.0691, 0.0280, 0.1497]) < 1e-6
    text = run("ik", ROBOTS / "panda.urdf", "--goals", EXAMPLES / "panda_look.goals.yaml")
    assert text.exit_code == 0, text.stdout + text.stderr
    assert "solved" in text.stdout and "look_at" in text.stdout


def test_an_unreachable_goal_exits_1_with_the_reason(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "far.goals.yaml"
    path.write_text("goals:\n  - {type: position, link: panda_link8, xyz: [3, 0, 0.5]}\n")
    res = run("ik", ROBOTS / "panda.urdf", "--goals", path, "--timeout", "0.1")
    assert res.exit_code == 1 and "not every goal" in res.stderr
    assert "goal 1 (position panda_link8)" in res.stdout


@pytest.mark.parametrize("text, message", [
    ("goals:\n  - {type: pose, link: panda_link8}\n", ":2: goal 1: pose goal needs xyz"),
    ("goals:\n  - {type: position, link: panda_link8, xyz: [0, 0, 1]}\n  - {type: wave}\n", ":3: goal 2: unknown goal type"),
    ("goals:\n  - {type: position, link: panda_link8, xyz: [0, 0], weight: 1}\n", ":2: goal 1: position goal: "),
    ("goals:\n  - {type: position, link: nope, xyz: [0, 0, 1]}\n", "unknown link 'nope'"),
    ("goals:\n  - {type: joint_centre, colour: red}\n", ":2: goal 1: joint_centre goal: unknown key(s) colour"),
    ("goals: [\n", "not valid YAML"),
    ("targets: []\n", ":1: expected a mapping with a non-empty list 'goals:'"),
])
def test_a_bad_goal_file_is_one_line_naming_file_and_line(run, tmp_path: Path, text: str, message: str) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "bad.goals.yaml"
    path.write_text(text)
    res = run("ik", ROBOTS / "panda.urdf", "--goals", path)
    assert res.exit_code == 2
    assert message in res.stderr and res.stderr.count("\n") == 1 and "Traceback" not in res.stderr
    if "unknown link" not in message:
        assert str(path) in res.stderr
