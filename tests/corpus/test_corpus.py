"""Real published URDFs from six publishers (tests/corpus/README.md), through every command.

For every corpus file:

- no command prints a traceback, and every file that urdfdom (``check_urdf``) parses loads in
  every command (``tree``, ``tree --format urdfdom``, ``fk``, ``info``, ``convert``), its
  tolerated problems as ``file:line:col: warning:`` lines; a file urdfdom refuses gets at least
  one error finding from ``check``;
- where urdfdom parses it, ``tree --format urdfdom`` is byte-identical to ``check_urdf``;
- where Pinocchio loads it, the pose of every link equals Pinocchio's to 1e-9 at random
  in-limit configurations;
- ``convert`` keeps every element and attribute value (numbers compared as numbers), read back
  by ElementTree, not by robokin; and the model read back equals the model read;
- ``check`` gives no internal error (RK00) and never leaves a file unexplained.
"""

from __future__ import annotations

import functools
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

import robokin
from robokin.cli.app import app
from robokin.io import write_urdf

from ..references import require_check_urdf, require_pinocchio
from .corpus import corpus_files, differences, expat_root, joint_table, pinocchio_q, rel

FILES = corpus_files()
ENV = {"COLUMNS": "200", "NO_COLOR": "1"}
TOL = 1e-9
N_CONFIGS = 8
_WARNING_LINE = re.compile(r"^.+?(:\d+(:\d+)?)?: warning: .+$")
runner = CliRunner()


@functools.lru_cache(maxsize=None)
def urdfdom(path: Path) -> subprocess.CompletedProcess:
    return subprocess.run([require_check_urdf(), str(path)], capture_output=True, text=True, timeout=60)


@pytest.fixture(scope="module")
def report():
    from robokin.checks.engine import check_paths

    return {Path(f.path).resolve(): f for f in check_paths([str(p) for p in FILES]).files}


def _invoke(args: list[str]):
    result = runner.invoke(app, args, env=ENV)
    assert result.exception is None or isinstance(result.exception, SystemExit), (args, result.exception)
    assert "Traceback" not in result.output and "Traceback" not in result.stderr, args
    assert result.exit_code in (0, 1, 2), (args, result.exit_code)
    return result


def test_the_corpus_has_real_files_from_six_publishers():
    publishers = {rel(p).split("/", 1)[0] for p in FILES}
    assert len(publishers) >= 6 and len(FILES) >= 190


@pytest.mark.parametrize("path", FILES, ids=rel)
def test_every_command_loads_what_urdfdom_loads(path, tmp_path, report):
    loads = urdfdom(path).returncode == 0
    out = tmp_path / "out.urdf"
    commands = [["tree", str(path)], ["fk", str(path), "--format", "json"], ["info", str(path), "--format", "json"],
                ["convert", str(path), "-o", str(out)]]
    if not loads:  # where urdfdom parses it, test_urdfdom_tree_is_byte_identical runs this one
        commands.insert(1, ["tree", "--format", "urdfdom", str(path)])
    for args in commands:
        r = _invoke(args)
        if loads:
            assert r.exit_code == 0, (args, r.stderr)
        _assert_stderr_is_findings(r)
    if not loads:
        assert report[path.resolve()].count("error") > 0, urdfdom(path).stderr[-400:]


def _assert_stderr_is_findings(r) -> None:  # type: ignore[no-untyped-def]
    lines = [ln for ln in r.stderr.splitlines() if ln and not ln.startswith("wrote ")]
    if r.exit_code != 0:  # one error line, last
        assert lines and lines.pop().startswith("robokin: error: "), r.stderr
    # what it tolerated: one warning line each, nothing else
    assert all(_WARNING_LINE.match(ln) for ln in lines), lines
    assert len(lines) == len(set(lines))


URDFDOM_PARSES = [p for p in FILES if urdfdom(p).returncode == 0]


@pytest.mark.parametrize("path", URDFDOM_PARSES, ids=rel)
def test_urdfdom_tree_is_byte_identical(path):
    r = _invoke(["tree", "--format", "urdfdom", str(path)])
    assert r.exit_code == 0 and r.stdout == urdfdom(path).stdout
    _assert_stderr_is_findings(r)


def _pinocchio_model(path: Path):
    pin = require_pinocchio()
    try:
        return pin.buildModelFromUrdf(str(path))
    except (RuntimeError, ValueError):
        return None


@pytest.mark.parametrize("path", FILES, ids=rel)
def test_fk_of_every_link_equals_pinocchio(path, report):
    pin = require_pinocchio()
    model = _pinocchio_model(path)
    if model is None:  # Pinocchio (urdfdom underneath) refuses it: so does check
        assert report[path.resolve()].count("error") > 0
        return
    robot = robokin.load(path, problems=[])
    joints = joint_table(path)
    variables = robot.joint_names
    lo, hi = [], []
    for v in variables:
        j = joints.get(v)
        if j is not None and j["type"] in ("revolute", "prismatic"):  # inverted limits exist: sample between
            lo.append(min(j["lower"], j["upper"])), hi.append(max(j["lower"], j["upper"]))
        else:  # continuous, and planar or floating coordinates: beyond a turn, beyond a metre
            lo.append(-4.0), hi.append(4.0)
    rng = np.random.default_rng(abs(hash(rel(path))) % 2**32)
    Q = rng.uniform(lo, hi, size=(N_CONFIGS, len(variables)))
    poses = robot.fk(Q)
    data = model.createData()
    links = [el.get("name") for el in expat_root(path).findall("link")]
    assert set(poses) == set(links)
    for k in range(N_CONFIGS):
        pin.framesForwardKinematics(model, data, pinocchio_q(pin, model, joints, variables, Q[k]))
        for link in links:
            fid = model.getFrameId(link, pin.FrameType.BODY)
            assert fid < len(model.frames), link
            expected = data.oMf[fid].homogeneous
            assert np.max(np.abs(poses[link][k] - expected)) <= TOL, (link, k)


@pytest.mark.parametrize("path", FILES, ids=rel)
def test_convert_keeps_every_element_and_value(path, tmp_path):
    problems: list = []
    try:
        robot = robokin.load(path, problems=problems)
    except robokin.RobokinError:
        assert urdfdom(path).returncode != 0  # robokin refuses only what urdfdom refuses too
        return
    out = tmp_path / "out.urdf"  # the CLI's convert runs in the test above; this is its writer
    write_urdf(robot, out)
    assert differences(expat_root(path), expat_root(out)) == []
    again = robokin.load(out, problems=[])
    assert again == robot


@pytest.mark.parametrize("path", FILES, ids=rel)
def test_check_gives_no_internal_error(path, report):
    result = report[path.resolve()]
    codes = [d.code for d in result.diagnostics]
    assert "RK00" not in codes
    assert "RK03" not in codes  # a file that cannot be read is explained by a rule (XML01, ...)
