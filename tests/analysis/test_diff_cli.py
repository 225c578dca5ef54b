"""robokin diff on the command line: exit codes, JSON numbers, errors."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from tests.cli.conftest import ROBOTS


def test_exit_codes_follow_the_verdict_and_the_flag(run) -> None:  # type: ignore[no-untyped-def]
    same = run("diff", ROBOTS / "panda.urdf", ROBOTS / "panda.dh.yaml")
    assert same.exit_code == 0, same.stdout + same.stderr
    assert "the same" in same.stdout
    ur = run("diff", ROBOTS / "ur5.dh.yaml", ROBOTS / "ur5.urdf", "--tip-b", "tool0")
    assert ur.exit_code == 1 and "differs" in ur.stdout and "shoulder_pan_joint" in ur.stdout


def test_json_gives_the_findings_with_their_numbers(run) -> None:  # type: ignore[no-untyped-def]
    res = run("diff", ROBOTS / "ur5.dh.yaml", ROBOTS / "ur5.urdf", "--tip-b", "tool0", "--format", "json")
    assert res.exit_code == 1
    doc = res.json()
    assert doc["same"] is False and doc["chain_b"] == {"base": "base_link", "tip": "tool0"}
    base = next(f for f in doc["findings"] if f["kind"] == "base_transform")
    assert np.allclose(base["matrix"], np.diag([-1.0, -1.0, 1.0, 1.0]), atol=1e-12)
    assert abs(abs(base["rpy"][2]) - math.pi) < 1e-9
    assert np.allclose(doc["base_transform"], base["matrix"])
    assert doc["fk_error"]["after"]["position"] <= 1e-9 < doc["fk_error"]["raw"]["position"]
    assert [j["sign"] for j in doc["joints"]] == [1] * 6
    elbow = next(j for j in doc["joints"] if j["b"] == "elbow_joint")
    assert elbow["limits_b"] == [-math.pi, math.pi]


def test_bad_input_is_one_line_and_exit_2(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    missing = run("diff", ROBOTS / "ur5.urdf", tmp_path / "nope.urdf")
    assert missing.exit_code == 2 and missing.stderr.count("\n") == 1 and "nope.urdf" in missing.stderr
    bad_link = run("diff", ROBOTS / "ur5.urdf", ROBOTS / "ur5.urdf", "--tip", "nolink")
    assert bad_link.exit_code == 2 and "unknown link 'nolink'" in bad_link.stderr
    assert "Traceback" not in missing.stderr + bad_link.stderr
