"""robokin diff explains a geometry difference by the DH-like parameters of both chains (issue 17):
the UR5 of example-robot-data against airo-models' UR5e, an offset along an axis, renamed joints.

The parameters are checked by rebuilding FK from them with plain 4x4 products written here
(modified DH with a base and a tool row), against robokin's FK at random configurations."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

import robokin
from robokin.analysis._diff_params import chain_lines, dh_parameters
from robokin.analysis.diff import diff

ROOT = Path(__file__).resolve().parents[2]
ROBOTS = ROOT / "robots"
UR5 = ROOT / "tests/corpus/example-robot-data/ur_description/urdf/ur5_robot.urdf"
UR5E = Path(__file__).resolve().parent / "data/airo-models/ur5e.urdf"


def _load(path: Path):  # type: ignore[no-untyped-def]
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return robokin.load(path)


def _Rz(t: float) -> np.ndarray:
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _Rx(t: float) -> np.ndarray:
    c, s = math.cos(t), math.sin(t)
    return np.array([[1.0, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]])


def _T(x: float = 0.0, z: float = 0.0) -> np.ndarray:
    T = np.eye(4)
    T[0, 3], T[2, 3] = x, z
    return T


@pytest.mark.parametrize("path, tip", [(ROBOTS / "ur5.urdf", "tool0"), (ROBOTS / "panda.urdf", "panda_link8"),
                                       (ROBOTS / "puma560.urdf", "flange"), (ROBOTS / "scara.urdf.xacro", "tool0"),
                                       (UR5, "tool0"), (UR5E, "tool0"), (ROBOTS / "srs7_dh.urdf", "flange"),
                                       (ROBOTS / "stanford_dh.urdf", None)])
def test_the_parameters_rebuild_the_chain(path: Path, tip: str | None) -> None:
    """T = Rz(th0) Tz(d0) Tx(a0) Rx(al0) prod_k [Rz(th_k + q) Tz(d_k (+ q)) Tx(a_k) Rx(al_k)] Rz(th_E+1) Tz(d_E+1)."""
    robot = _load(path)
    tip = tip or robot.compiled.links[-1].name
    chain = robot.compiled.chain(None, tip)
    P = dh_parameters(chain_lines(chain))
    rng = np.random.default_rng(3)
    for _ in range(10):
        x = rng.uniform(-2.5, 2.5, chain.n)
        T = _Rz(P.theta[0]) @ _T(z=P.d[0]) @ _T(x=P.a[0]) @ _Rx(P.alpha[0])
        for e in range(len(chain.kind)):
            v = chain.mult[e] * x[chain.var[e]]
            rot, slide = (v, 0.0) if chain.kind[e] == 0 else (0.0, v)
            T = T @ _Rz(P.theta[e + 1] + rot) @ _T(z=P.d[e + 1] + slide) @ _T(x=P.a[e + 1]) @ _Rx(P.alpha[e + 1])
        T = T @ _Rz(P.theta[-1]) @ _T(z=P.d[-1])
        q = np.zeros(robot.dof)
        q[chain.variables] = x
        assert np.abs(T - robot.fk(q, link=tip)).max() < 1e-12


def _parameters(report) -> dict[str, tuple[float, float]]:  # type: ignore[no-untyped-def]
    return {f"{f.data['parameter']}{f.data['row']}": (f.data["a"], f.data["b"])
            for f in report.findings if f.kind == "parameter"}


def test_ur5_against_ur5e_names_d1_a3_d4_d5_d6_with_both_values() -> None:
    report = diff(_load(UR5), _load(UR5E), tip="tool0")
    assert not report.same
    found = _parameters(report)
    expected = {"d1": (0.089159, 0.1625), "a3": (0.39225, 0.3922), "d4": (0.10915, 0.1333),
                "d5": (0.09465, 0.0997), "d6": (0.0823, 0.0996)}
    assert found.keys() == expected.keys()
    for name, (a, b) in expected.items():
        assert found[name] == pytest.approx((a, b), abs=1e-9), name
    # the rest of the table agrees: a2 is 0.425 in both, the twists are the UR's 90 deg
    rows = {r.index: r for r in report.parameters}
    assert rows[2].a["a"] == pytest.approx(0.425) == rows[2].b["a"]
    assert [round(math.degrees(rows[k].a["alpha"])) for k in range(1, 7)] == [90, 0, 0, 90, 90, 0]


def test_ur5_against_ur5e_on_the_command_line_prints_the_table(run) -> None:  # type: ignore[no-untyped-def]
    res = run("diff", UR5, UR5E, "--tip", "tool0")
    assert res.exit_code == 1
    assert "d1 (shoulder_pan_joint): 0.089159 m in A, 0.1625 m in B" in res.stdout
    assert "d6 (wrist_3_joint): 0.0823 m in A, 0.0996 m in B" in res.stdout
    line = next(ln for ln in res.stdout.splitlines() if ln.strip().startswith("wrist_1_joint "))
    assert "0.10915 | 0.1333 *" in line
    doc = run("diff", UR5, UR5E, "--tip", "tool0", "--format", "json").json()
    row = next(r for r in doc["parameters"] if r["joint_a"] == "wrist_2_joint")
    assert row["differs"] == ["d"] and row["a"]["d"] == pytest.approx(0.09465) and row["b"]["d"] == pytest.approx(0.0997)


def test_an_offset_along_a_joint_axis_is_named(tmp_path: Path) -> None:
    """wrist_3's origin moved 1 cm further along wrist_2's axis: the axes stay parallel or meet at
    the same angles and distances, only d5 changes."""
    tree = ET.parse(ROBOTS / "ur5.urdf")
    origin = next(j for j in tree.getroot().iter("joint") if j.get("name") == "wrist_3_joint").find("origin")
    xyz = [float(v) for v in origin.get("xyz").split()]
    R = _load(ROBOTS / "ur5.urdf")
    w5 = R.compiled.chain(None, "tool0")
    assert abs(dh_parameters(chain_lines(w5)).d[5] - 0.09465) < 1e-12
    # wrist_2 turns about its own z: the wrist_3 origin is along z in wrist_2's frame
    xyz[2] += 0.01
    origin.set("xyz", " ".join(map(repr, xyz)))
    tree.write(tmp_path / "b.urdf")
    report = diff(R, _load(tmp_path / "b.urdf"), tip="tool0")
    assert not report.same
    assert _parameters(report) == {"d5": pytest.approx((0.09465, 0.10465), abs=1e-12)}


def test_renamed_joints_suggest_by_order(tmp_path: Path) -> None:
    tree = ET.parse(ROBOTS / "puma560.urdf")
    for joint in tree.getroot().iter("joint"):
        if joint.get("type") != "fixed":
            joint.set("name", "r_" + joint.get("name"))
    tree.write(tmp_path / "b.urdf")
    report = diff(_load(ROBOTS / "puma560.urdf"), _load(tmp_path / "b.urdf"), tip="flange")
    (fk,) = [f for f in report.findings if f.kind == "fk"]
    assert "--by-order" in fk.message
    assert report.parameters and not any(r.differs for r in report.parameters)   # the same arm, by position


_EXAMPLES = ROOT / "tests/corpus/example-robot-data"


def _brute_force_tips(a, b, base_a, base_b):  # type: ignore[no-untyped-def]
    """The definition, by a chain per common link (quadratic): most shared variables, then the
    closest counts, first in A's order; else each tree's leaf with the most variables, deepest, first."""
    from robokin.errors import ModelError

    best, best_key = None, (0, 0)
    for name in a.compiled.link_names:
        if name not in b.compiled.link_index:
            continue
        try:
            ca, cb = a.compiled.chain(base_a, name), b.compiled.chain(base_b, name)
        except ModelError:
            continue
        key = (len(set(ca.names) & set(cb.names)), -abs(ca.n - cb.n))
        if key[0] and key > best_key:
            best, best_key = name, key
    if best is not None:
        return best, best

    def leaf(robot, base):  # type: ignore[no-untyped-def]
        cr = robot.compiled
        parents = {link.parent for link in cr.links}
        start = cr.link_index[base] if base else 0
        keys = [(cr.chain(base, link.name).n, len(cr.ancestors(i)), -i) for i, link in enumerate(cr.links)
                if i not in parents and start in cr.ancestors(i)]
        return cr.links[-max(keys)[2]].name if keys else cr.links[start].name

    return leaf(a, base_a), leaf(b, base_b)


@pytest.mark.parametrize("pa, pb, base_a, base_b", [
    (UR5, ROBOTS / "ur5.urdf", None, None),
    (UR5, _EXAMPLES / "ur_description/urdf/ur10_robot.urdf", "shoulder_link", "shoulder_link"),
    (_EXAMPLES / "g1_description/urdf/g1_29dof_rev_1_0.urdf", _EXAMPLES / "g1_description/urdf/g1_29dof_with_hand_rev_1_0.urdf",
     None, None),
    (_EXAMPLES / "talos_data/robots/talos_reduced.urdf", _EXAMPLES / "talos_data/robots/talos_left_arm.urdf", None, None),
    (_EXAMPLES / "talos_data/robots/talos_left_arm.urdf", _EXAMPLES / "talos_data/robots/talos_reduced.urdf", "arm_left_2_link",
     None),
    (_EXAMPLES / "pr2_description/urdf/pr2.urdf", _EXAMPLES / "pr2_description/urdf/pr2.urdf", "torso_lift_link", None),
    (ROBOTS / "panda.urdf", ROBOTS / "puma560.urdf", None, None),
    (_EXAMPLES / "allegro_hand_description/urdf/allegro_left_hand.urdf",
     _EXAMPLES / "allegro_hand_description/urdf/allegro_right_hand.urdf", None, None),
])
def test_default_tips_follow_their_definition(pa: Path, pb: Path, base_a, base_b) -> None:  # type: ignore[no-untyped-def]
    from robokin.analysis._diff_tips import default_tips

    a, b = _load(pa), _load(pb)
    if base_b is None and base_a is not None:
        base_b = base_a
    assert default_tips(a.compiled, b.compiled, base_a, base_b, False) == _brute_force_tips(a, b, base_a, base_b)
