"""Issue 17: ``ik --input`` honours CSV headers, batch failures cannot pass for answers, ``-o .npy``,
``--all`` does not flood; issue 22 item 6: names that are formulas stay text in CSV output.

Every expected value is computed here from robokin's FK of configurations drawn here."""

from __future__ import annotations

import csv
import io
import json
import re

import numpy as np
import pytest

import robokin
from robokin.kinematics.transforms import quat_xyzw_from_matrix, rpy_from_matrix
from tests.cli.conftest import ROBOTS

PANDA = ROBOTS / "panda.urdf"
UR5 = ROBOTS / "ur5.urdf"
TIP = "panda_link8"


@pytest.fixture(scope="module")
def targets() -> tuple[robokin.Robot, np.ndarray]:
    """Five reachable Panda targets (from configurations within the limits)."""
    robot = robokin.load(PANDA)
    Q = np.random.default_rng(7).uniform(robot.compiled.lower, robot.compiled.upper, (5, 7)) * 0.8
    return robot, robot.fk(Q, link=TIP)


def _write(path, header: str | None, rows) -> None:  # type: ignore[no-untyped-def]
    lines = ([header] if header else []) + [",".join(repr(float(v)) for v in r) for r in rows]
    path.write_text("\n".join(lines) + "\n")


def _solved(path) -> list[dict]:  # type: ignore[no-untyped-def]
    return [json.loads(line) for line in path.read_text().splitlines()]


def _assert_reached(robot, items, T) -> None:  # type: ignore[no-untyped-def]
    for item, t in zip(items, T):
        assert item["success"], item
        q = np.array([item["joints"][n] for n in robot.joint_names])
        np.testing.assert_allclose(robot.fk(q, link=TIP), t, atol=1e-6)


def test_a_wxyz_header_is_read_by_name(run, tmp_path, targets) -> None:  # type: ignore[no-untyped-def]
    robot, T = targets
    rows = [[*t[:3, 3], q[3], q[0], q[1], q[2]] for t, q in ((t, quat_xyzw_from_matrix(t)) for t in T)]
    src = tmp_path / "poses.csv"
    _write(src, "x,y,z,qw,qx,qy,qz", rows)
    out = tmp_path / "q.jsonl"
    r = run("ik", PANDA, "--tip", TIP, "--input", src, "--output", out)
    assert r.exit_code == 0, r.stderr  # read by position the orientations were up to pi off
    _assert_reached(robot, _solved(out), T)


@pytest.mark.parametrize("layout", ["rpy", "matrix", "shuffled"])
def test_named_layouts_in_any_column_order(run, tmp_path, targets, layout) -> None:  # type: ignore[no-untyped-def]
    robot, T = targets
    if layout == "matrix":
        names = [f"m{r}{c}" for r in range(4) for c in range(4)][::-1]
        rows = [t.reshape(-1)[::-1] for t in T]
    else:
        names = ["x", "y", "z", "roll", "pitch", "yaw"]
        rows = [[*t[:3, 3], *rpy_from_matrix(t)] for t in T]
        if layout == "shuffled":
            order = [5, 0, 3, 1, 4, 2]
            names, rows = [names[i] for i in order], [[r[i] for i in order] for r in rows]
    src = tmp_path / "poses.csv"
    _write(src, ",".join(names), rows)
    out = tmp_path / "q.jsonl"
    assert run("ik", PANDA, "--tip", TIP, "--input", src, "--output", out).exit_code == 0
    _assert_reached(robot, _solved(out), T)


@pytest.mark.parametrize("text, needle", [
    ("x,y,z,rx,ry,rz\n0.4,0,0.5,0,0,0\n", ":1: unknown header column 'rx'; a header names x y z roll pitch yaw"),
    ("x,y,z,roll\n0.4,0,0.5,0\n", ":1: the header's columns x, y, z, roll do not make a target"),
    ("x,y,z,x\n0.4,0,0.5,0\n", ":1: header column 'x' appears twice"),
    ("x,y,z\n0.4,0,0.5\n0.4,0\n", ":3: 2 values; the header has 3 columns"),
    ("0.4,0,0.5,0,0,0\n0.4,0,0.5,0,0\n", ":2: 5 values; the first target has 6"),
    ("x,y,z,roll,pitch,yaw\n", ":1: the file has a header and no targets"),
    ("0.4,,0.5\n", ":1: an empty cell"),
])
def test_bad_csv_is_one_line_naming_the_line(run, tmp_path, text, needle) -> None:  # type: ignore[no-untyped-def]
    src = tmp_path / "poses.csv"
    src.write_text(text)
    r = run("ik", PANDA, "--tip", TIP, "--input", src, "--output", tmp_path / "q.csv")
    assert r.exit_code == 2 and r.stderr.count("\n") == 1, r.stderr
    assert f"{src}{needle}" in r.stderr, r.stderr
    assert not (tmp_path / "q.csv").exists()


def test_a_batch_in_degrees_without_deg_warns_and_deg_reads_it(run, tmp_path, targets) -> None:  # type: ignore[no-untyped-def]
    robot, T = targets
    src = tmp_path / "poses.csv"
    _write(src, "x,y,z,roll,pitch,yaw", [[*t[:3, 3], *np.degrees(rpy_from_matrix(t))] for t in T])
    r = run("ik", PANDA, "--tip", TIP, "--input", src, "--output", tmp_path / "a.jsonl", "--max-attempts", "2",
            "--allow-failures")
    assert "targets have a roll, pitch or yaw above 2 pi" in r.stderr and "--deg" in r.stderr
    out = tmp_path / "b.jsonl"
    r = run("ik", PANDA, "--tip", TIP, "--input", src, "--output", out, "--deg")
    assert r.exit_code == 0 and "warning" not in r.stderr, r.stderr
    _assert_reached(robot, _solved(out), T)


def _with_unreachable(tmp_path, T):  # type: ignore[no-untyped-def]
    rows = [[*t[:3, 3], *rpy_from_matrix(t)] for t in T]
    rows[2] = [3.0, 0, 0.5, 0, 0, 0]  # far beyond the Panda's reach
    src = tmp_path / "poses.csv"
    _write(src, "x,y,z,roll,pitch,yaw", rows)
    return src


def test_failed_targets_hold_empty_cells_and_the_closest_attempt_apart(run, tmp_path, targets) -> None:  # type: ignore[no-untyped-def]
    robot, T = targets
    src = _with_unreachable(tmp_path, T)
    out = tmp_path / "q.csv"
    r = run("ik", PANDA, "--tip", TIP, "--input", src, "--output", out, "--max-attempts", "20")
    assert r.exit_code == 1 and "4 of 5 targets solved" in r.stderr
    table = list(csv.DictReader(io.StringIO(out.read_text())))
    failed = [row for row in table if row["row"] == "2"]
    assert len(failed) == 1 and failed[0]["success"] == "0"
    assert all(failed[0][n] == "" for n in robot.joint_names)           # no answer where there is none
    assert failed[0]["position_error"] == failed[0]["rotation_error"] == ""
    closest = np.array([float(failed[0][f"closest_{n}"]) for n in robot.joint_names])
    assert float(failed[0]["closest_position_error"]) == pytest.approx(
        np.linalg.norm(robot.fk(closest, link=TIP)[:3, 3] - [3.0, 0, 0.5]), rel=1e-6)
    for row in table:
        if row["success"] == "1":
            assert all(row[f"closest_{n}"] == "" for n in robot.joint_names)
    assert run("ik", PANDA, "--tip", TIP, "--input", src, "--output", tmp_path / "r.csv", "--max-attempts", "20",
               "--allow-failures").exit_code == 0


def test_jsonl_and_npy_outputs_of_a_failed_target(run, tmp_path, targets) -> None:  # type: ignore[no-untyped-def]
    robot, T = targets
    src = _with_unreachable(tmp_path, T)
    jsonl = tmp_path / "q.jsonl"
    assert run("ik", PANDA, "--tip", TIP, "--input", src, "--output", jsonl, "--max-attempts", "20").exit_code == 1
    items = _solved(jsonl)
    assert items[2]["joints"] is None and items[2]["position_error"] is None
    assert set(items[2]["closest"]["joints"]) == set(robot.joint_names) and "reason" in items[2]
    npy = tmp_path / "q.npy"
    r = run("ik", PANDA, "--tip", TIP, "--input", src, "--output", npy, "--max-attempts", "20")
    assert r.exit_code == 1, r.stderr
    Q = np.load(npy)
    assert Q.shape == (5, 7) and np.isnan(Q[2]).all() and np.isfinite(np.delete(Q, 2, axis=0)).all()
    for i in (0, 1, 3, 4):
        np.testing.assert_allclose(robot.fk(Q[i], link=TIP), T[i], atol=1e-6)


def test_fk_writes_npy(run, tmp_path) -> None:  # type: ignore[no-untyped-def]
    robot = robokin.load(PANDA)
    Q = np.random.default_rng(1).uniform(robot.compiled.lower, robot.compiled.upper, (4, 7))
    np.save(tmp_path / "q.npy", Q)
    out = tmp_path / "poses.npy"
    r = run("fk", PANDA, "--input", tmp_path / "q.npy", "-o", out, "--link", TIP, "--link", "panda_link3")
    assert r.exit_code == 0, r.stderr
    P = np.load(out)
    assert P.shape == (4, 2, 4, 4)
    np.testing.assert_allclose(P[:, 0], robot.fk(Q, link=TIP), atol=1e-15)
    np.testing.assert_allclose(P[:, 1], robot.fk(Q, link="panda_link3"), atol=1e-15)


def _ur5_target() -> str:
    robot = robokin.load(UR5)
    T = robot.fk([0.3, -1.0, 1.2, -0.5, 0.8, 0.2], link="tool0")
    return " ".join(repr(float(v)) for v in T.reshape(-1))


def test_all_folds_two_pi_copies_by_default(run) -> None:  # type: ignore[no-untyped-def]
    base = ("ik", UR5, "--tip", "tool0", "--matrix", _ur5_target(), "--all", "--solver", "analytic", "--format", "json")
    folded = run(*base).json()
    every = run(*base, "--copies").json()
    assert every["solutions_found"] == folded["solutions_found"] == len(every["solutions"]) == 256
    assert len(folded["solutions"]) == 8  # one per branch, each with its 31 copies within +-2 pi
    assert [s["copies"] for s in folded["solutions"]] == [31] * 8
    assert len({s["branch"] for s in folded["solutions"]}) == 8
    capped = run(*base, "--max-solutions", "3").json()
    assert [s["joints"] for s in capped["solutions"]] == [s["joints"] for s in folded["solutions"][:3]]
    seed = np.zeros(6)  # nearest the seed first
    dist = [np.linalg.norm(np.array(list(s["joints"].values())) - seed) for s in folded["solutions"]]
    assert dist == sorted(dist)
    text = run("ik", UR5, "--tip", "tool0", "--matrix", _ur5_target(), "--all", "--solver", "analytic")
    assert "8 solutions" in text.stdout and "+31" in text.stdout and "--copies lists them" in text.stdout


def test_a_batch_with_all_writes_one_row_per_posture(run, tmp_path) -> None:  # type: ignore[no-untyped-def]
    src = tmp_path / "poses.csv"
    src.write_text(",".join(f"m{r}{c}" for r in range(4) for c in range(4)) + "\n" + _ur5_target().replace(" ", ",")
                   + "\n")
    out = tmp_path / "q.csv"
    r = run("ik", UR5, "--tip", "tool0", "--input", src, "-o", out, "--all", "--solver", "analytic")
    assert r.exit_code == 0, r.stderr
    table = list(csv.DictReader(io.StringIO(out.read_text())))
    assert len(table) == 8 and {row["copies"] for row in table} == {"31"}
    r = run("ik", UR5, "--tip", "tool0", "--input", src, "-o", out, "--all", "--solver", "analytic", "--copies",
            "--max-solutions", "100")
    assert len(list(csv.DictReader(io.StringIO(out.read_text())))) == 100


def test_formula_names_stay_text_in_csv(run, tmp_path) -> None:  # type: ignore[no-untyped-def]
    urdf = tmp_path / "evil.urdf"
    urdf.write_text("""<robot name="evil"><link name="base"/><link name="=HYPERLINK(&quot;http://x&quot;)"/>
<joint name="@SUM(1)" type="revolute"><parent link="base"/><child link="=HYPERLINK(&quot;http://x&quot;)"/>
<axis xyz="0 0 1"/><origin xyz="0.5 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>""")
    q = tmp_path / "q.csv"
    q.write_text("0.1\n")
    out = tmp_path / "poses.csv"
    assert run("fk", urdf, "--input", q, "-o", out).exit_code == 0
    cells = [row[1] for row in csv.reader(io.StringIO(out.read_text()))][1:]
    assert cells == ["base", "'=HYPERLINK(\"http://x\")"]
    src = tmp_path / "t.csv"
    src.write_text("x,y,z\n0.3,0.4,0\n")
    r = run("ik", urdf, "--tip", '=HYPERLINK("http://x")', "--input", src, "-o", tmp_path / "q.csv")
    header = next(csv.reader(io.StringIO((tmp_path / "q.csv").read_text())))
    assert r.exit_code in (0, 1) and "'@SUM(1)" in header and not any(h.startswith("@") for h in header)
    rows = [row for row in csv.reader(io.StringIO((tmp_path / "q.csv").read_text()))][1:]
    assert all(not c.startswith("'") for row in rows for c in row)  # numbers stay numbers (-0.5, not '-0.5)


def test_ik_times_print_as_ms_or_s(run) -> None:  # type: ignore[no-untyped-def]
    from robokin.cli._common import fmt_duration

    assert [fmt_duration(s) for s in (0.00042, 0.0157, 0.157, 0.9999, 1.57, 15.7, 157.0)] == [
        "0.42 ms", "15.7 ms", "157 ms", "1.00 s", "1.57 s", "15.7 s", "157 s"]
    r = run("ik", PANDA, "--tip", TIP, "--xyz", "0.4 0.1 0.5")
    assert re.search(r", \d+(\.\d+)? (ms|s)\)", r.stdout), r.stdout
