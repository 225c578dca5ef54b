"""Goal files: units (issue 17), quaternion orders (issue 17), hostile YAML and wrong types (issue 22
items 10, 11, 18, 20, 21). Every malformed file is one clear line naming the file, exit 2."""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest

import robokin
from robokin.ik import goals as G
from robokin.ik.goal_file import MAX_GOALS, GoalFileError, read_goal_file
from robokin.kinematics.transforms import matrix_from_quat_xyzw, matrix_from_rpy

ROBOTS = Path(__file__).resolve().parents[2] / "robots"
PANDA = ROBOTS / "panda.urdf"


def _file(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "g.goals.yaml"
    path.write_text(text)
    return path


def test_deg_applies_to_goal_rpy_and_units_deg_says_so_in_the_file(tmp_path: Path) -> None:
    body = "goals:\n  - {type: orientation, link: panda_link8, rpy: [180, 0, 90], tol_rot: 0.5}\n"
    expected = matrix_from_rpy((math.pi, 0.0, math.pi / 2))
    for text, deg in ((body, True), ("units: deg\n" + body, False)):
        [goal] = read_goal_file(_file(tmp_path, text), deg=deg).goals
        np.testing.assert_allclose(goal.R, expected, atol=1e-12)
        assert goal.tol_rot == pytest.approx(math.radians(0.5))
    [goal] = read_goal_file(_file(tmp_path, "units: rad\n" + body), deg=True).goals  # the file's word wins
    np.testing.assert_allclose(goal.R, matrix_from_rpy((180.0, 0.0, 90.0)), atol=1e-12)


def test_rpy_above_two_pi_without_deg_is_a_note_naming_the_line(tmp_path: Path) -> None:
    path = _file(tmp_path, "goals:\n  - {type: position, link: panda_link8, xyz: [0.4, 0, 0.5]}\n"
                           "  - {type: orientation, link: panda_link8, rpy: [180, 0, 0]}\n")
    [note] = read_goal_file(path).notes
    assert note.startswith(f"{path}:3: goal 2") and "units: deg" in note and "--deg" in note


def test_quaternion_orders(tmp_path: Path) -> None:
    q = np.array([0.1, -0.3, 0.5, 0.8])
    q /= np.linalg.norm(q)
    expected = matrix_from_quat_xyzw(tuple(q))
    for key, values in (("quat", q), ("quat_xyzw", q), ("quat_wxyz", [q[3], *q[:3]])):
        text = f"goals:\n  - {{type: orientation, link: panda_link8, {key}: [{', '.join(map(repr, map(float, values)))}]}}\n"
        [goal] = read_goal_file(_file(tmp_path, text)).goals
        np.testing.assert_allclose(goal.R, expected, atol=1e-12, err_msg=key)


def test_reference_values_are_joint_values(tmp_path: Path) -> None:
    cr = robokin.load(PANDA).compiled
    path = _file(tmp_path, "units: deg\ngoals:\n  - {type: minimal_displacement, reference: {panda_joint4: -90, "
                           "panda_joint1: 200}}\n")
    result = read_goal_file(path, cr=cr)
    [goal] = result.goals
    assert goal.reference == {"panda_joint4": pytest.approx(-math.pi / 2), "panda_joint1": pytest.approx(math.radians(200))}
    [note] = result.notes
    assert "reference joint 'panda_joint1' = 200 deg is outside its limits [-166.003, 166.003] deg" in note
    with pytest.raises(GoalFileError, match="unknown joint variable 'nope'"):
        read_goal_file(_file(tmp_path, "goals:\n  - {type: minimal_displacement, reference: {nope: 1}}\n"), cr=cr)


@pytest.mark.parametrize("text, message", [
    ("goals:\n  - {type: [pose], link: a}\n", ":2: goal 1: unknown goal type a list of 1; known: pose"),
    ("goals:\n  - {type: position, link: panda_link8, base: [a, b], xyz: [0, 0, 1]}\n",
     ":2: goal 1: position goal: base must be a link name, not a list of 2"),
    ("goals:\n  - 'just text'\n", ":2: goal 1: a goal is a mapping with a type"),
    ("goals: 'text'\n", ":1: expected a mapping with a non-empty list 'goals:'"),
    ("goals:\n  - {type: position, link: panda_link8, xyz: 5}\n", "xyz takes 3 numbers, not int 5"),
    ("goals:\n  - {type: position, link: panda_link8, xyz: [0, 0, true]}\n", "xyz must be a number, not bool True"),
    ("goals:\n  - {type: position, link: panda_link8, xyz: [0, 0, " + "9" * 400 + "]}\n", "xyz is too large for a double"),
    ("goals:\n  - {type: position, link: panda_link8, xyz: [0, 0, " + "9" * 5000 + "]}\n", "too many digits"),
    ("goals:\n  - {type: pose, link: panda_link8, xyz: [0, 0, 1], matrix: 5}\n", "matrix must be 3x3 or 4x4"),
    ("goals:\n  - {type: position, link: panda_link8, xyz: [0, 0, 1], weight: heavy}\n", "weight must be a number"),
    ("goals:\n  - {type: minimal_displacement, reference: [1, 2]}\n", "reference is a mapping joint -> value"),
    ("goals:\n  - {type: position, link: panda_link8, xyz: [0, 0, 1]}\ngoals:\n  - {type: joint_centre}\n",
     ":3:1: duplicate key 'goals' (first at line 1)"),
    ("<<: {goals: [{type: joint_centre}]}\n", ":1:1: merge keys (<<) are not allowed"),
    ("x: &g [{type: joint_centre}]\ngoals: *g\n", ":2:8: YAML aliases (*g) are not allowed"),
    ("goals: " + "[" * 40 + "]" * 40 + "\n", "nested deeper than 32 levels"),
    ("goals:\n  - !!python/object/apply:os.system [ls]\n", "the YAML tag"),
    ("units: degrees\ngoals:\n  - {type: joint_centre}\n", ":1: units must be deg or rad"),
])
def test_a_malformed_goal_file_is_one_clear_line(run, tmp_path: Path, text: str, message: str) -> None:  # type: ignore[no-untyped-def]
    path = _file(tmp_path, text)
    r = run("ik", PANDA, "--goals", path)
    assert r.exit_code == 2, r.stdout + r.stderr
    assert r.stderr.count("\n") == 1 and "internal error" not in r.stderr and str(path) in r.stderr
    assert message in r.stderr, r.stderr


def test_billion_laughs_is_refused_at_the_first_alias(tmp_path: Path) -> None:
    lines = ['a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    lines += [f"{chr(98 + i)}: &{chr(98 + i)} [{','.join(['*' + chr(97 + i)] * 9)}]" for i in range(8)]
    path = _file(tmp_path, "\n".join(lines) + "\ngoals: *i\n")
    assert path.stat().st_size < 600
    with pytest.raises(GoalFileError, match=r":2:\d+: YAML aliases \(\*a\)"):
        read_goal_file(path)


def test_too_many_goals_is_a_clear_error(tmp_path: Path) -> None:
    path = _file(tmp_path, "goals:\n" + "  - {type: joint_centre}\n" * (MAX_GOALS + 1))
    with pytest.raises(GoalFileError, match=f"{MAX_GOALS + 1:,} goals; robokin solves at most {MAX_GOALS:,}"):
        read_goal_file(path)
    assert len(read_goal_file(_file(tmp_path, "goals:\n" + "  - {type: joint_centre}\n" * MAX_GOALS)).goals) == MAX_GOALS


@pytest.mark.parametrize("make", ["fifo", "dev_zero", "folder", "big"])
def test_a_goal_file_that_is_not_a_small_regular_file_is_refused(run, tmp_path: Path, make: str) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "g.goals.yaml"
    if make == "fifo":
        os.mkfifo(path)
    elif make == "dev_zero":
        path.symlink_to("/dev/zero")
    elif make == "folder":
        path.mkdir()
    else:
        path.write_text("goals:\n" + "  - {type: joint_centre}   # padding padding padding\n" * 30_000)
    r = run("ik", PANDA, "--goals", path)
    assert r.exit_code == 2 and r.stderr.count("\n") == 1 and str(path) in r.stderr
    assert {"fifo": "a FIFO", "dev_zero": "a device", "folder": "directory", "big": "over the 1 MiB limit"}[make] \
        in r.stderr


def test_the_bio_models_separability_test_is_linear_and_unchanged() -> None:
    """2,000 goals: 5.5 s before (every goal against every other), now milliseconds; same parts."""
    import time

    from robokin.ik.backends.bio_model import GoalModel, problem_variables

    robot = robokin.load(ROBOTS / "hand5.urdf")
    tips = [n for n in robot.link_names if n.endswith("tip")]
    cr = robot.compiled

    def model(goals):  # type: ignore[no-untyped-def]
        v = problem_variables(robot, goals)
        return GoalModel(robot, goals, v, np.zeros(cr.dof), cr.lower[v], cr.upper[v])

    def reference(m):  # type: ignore[no-untyped-def]  # the quadratic definition
        spatial, row = [], 0
        for goal, size in zip(m.goals, m.sizes):
            if isinstance(goal, G.SPATIAL) and goal.has_tolerance and goal.weight > 0:
                mask = np.zeros(m.n, dtype=bool)
                _, columns = m._chains[cr.link_index[goal.link]]
                mask[columns[columns >= 0]] = True
                spatial.append((slice(row, row + size), mask))
            row += size
        out = []
        for k, (rows, mask) in enumerate(spatial):
            others = np.zeros(m.n, dtype=bool)
            for j, (_, other) in enumerate(spatial):
                if j != k:
                    others |= other
            if (mask & ~others).any() and others.any():
                out.append((rows, mask & ~others))
        return out

    for chosen in ([tips[0], tips[1]], [tips[0], tips[0]], tips, [tips[0]]):
        m = model([G.Position(t, [0.05, 0.01, 0.1]) for t in chosen] + [G.JointCentre()])
        got, want = m.separable(), reference(m)
        assert [r for r, _ in got] == [r for r, _ in want]
        assert all(np.array_equal(a, b) for (_, a), (_, b) in zip(got, want))
    many = model([G.Position(tips[i % len(tips)], [0.05, 0.01, 0.1]) for i in range(2000)])
    start = time.perf_counter()
    many.separable()
    assert time.perf_counter() - start < 1.0
