"""The corpus in figures: ``python -m tests.corpus.report`` (from the repository root).

Counts files, files robokin loads (every command), files urdfdom parses, byte-identical
``tree --format urdfdom`` outputs, files Pinocchio loads and those whose FK of every link equals
Pinocchio's (1e-9), lossless ``convert`` round trips, and the findings of ``check`` per code (files
with the code / findings).
"""

from __future__ import annotations

import collections
import io
import sys
from contextlib import redirect_stderr, redirect_stdout

import numpy as np

import robokin
from robokin.checks.engine import check_paths
from robokin.io import urdf_from_robot

from .corpus import PUBLISHERS, corpus_files, differences, expat_root, joint_table, pinocchio_q, publisher_of
from .test_corpus import TOL, urdfdom


def _fk_equal(path, robot) -> bool | None:
    import pinocchio as pin

    try:
        model = pin.buildModelFromUrdf(str(path))
    except (RuntimeError, ValueError):
        return None
    joints = joint_table(path)
    rng = np.random.default_rng(1)
    Q = rng.uniform(-1, 1, size=(8, robot.dof))
    poses = robot.fk(Q)
    data = model.createData()
    for k in range(len(Q)):
        pin.framesForwardKinematics(model, data, pinocchio_q(pin, model, joints, robot.joint_names, Q[k]))
        for link, T in poses.items():
            if np.max(np.abs(T[k] - data.oMf[model.getFrameId(link, pin.FrameType.BODY)].homogeneous)) > TOL:
                return False
    return True


def main() -> None:
    from robokin.analysis.tree import urdfdom_tree

    files = corpus_files()
    c = collections.Counter()
    per_publisher = collections.Counter(publisher_of(p) for p in files)
    for path in files:
        c["files"] += 1
        parses = urdfdom(path).returncode == 0
        c["urdfdom parses"] += parses
        try:
            with redirect_stderr(io.StringIO()), redirect_stdout(io.StringIO()):
                robot = robokin.load(path, problems=[])
                _ = robot.compiled  # kinematics compile (roots, joint types)
        except robokin.RobokinError:
            c["refused by robokin's kinematics"] += 1
            robot = None
            try:
                robot = robokin.load(path, problems=[])
            except robokin.RobokinError:
                c["not loaded at all"] += 1
        if robot is None:
            continue
        c["loaded"] += 1
        if parses and urdfdom_tree(robot) == urdfdom(path).stdout:
            c["byte-identical trees"] += 1
        text = urdf_from_robot(robot)
        if not differences(expat_root(path), _root_of(text)):
            c["lossless round trips"] += 1
        try:
            fk = _fk_equal(path, robot)
        except robokin.RobokinError:
            fk = None
        c["pinocchio loads"] += fk is not None
        c["fk equal"] += fk is True
    print("publishers:")
    for key, n in sorted(per_publisher.items()):
        print(f"  {key:22s} {n:4d}  {PUBLISHERS[key][0]}")
    print("counts:")
    for key, n in c.items():
        print(f"  {key:34s} {n}")
    report = check_paths([str(p) for p in files])
    n_files, n_found = collections.Counter(), collections.Counter()
    severity = {}
    for f in report.files:
        for code in {d.code for d in f.diagnostics}:
            n_files[code] += 1
        for d in f.diagnostics:
            n_found[d.code] += 1
            severity.setdefault(d.code, collections.Counter())[d.severity] += 1
    print("findings per code (files / findings / severities):")
    for code, n in sorted(n_files.items(), key=lambda kv: (-kv[1], kv[0])):
        sev = ", ".join(f"{s} {k}" for s, k in sorted(severity[code].items()))
        print(f"  {code:6s} {n:4d} {n_found[code]:5d}   {sev}")


def _root_of(text: str):
    import tempfile
    from pathlib import Path

    with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as fh:
        fh.write(text)
    try:
        return expat_root(Path(fh.name))
    finally:
        Path(fh.name).unlink()


if __name__ == "__main__":
    sys.exit(main())
