"""Version-aware rules (URDF 1.0, 1.1, 1.2) against urdfdom 6's behaviour.

What urdfdom refuses is checked by running the real ``check_urdf`` (urdfdom 6.0) on the same
file; robokin's severity must be an error exactly where urdfdom refuses.
"""

from __future__ import annotations

import subprocess

import pytest

from robokin.checks import check
from tests.references import require_check_urdf


def check_urdf(path):
    """urdfdom 6's verdict on a file (returncode 0: it loads), by the real check_urdf."""
    return subprocess.run([require_check_urdf(), str(path)], capture_output=True, text=True, timeout=30)


INERT = '<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>'


def _robot(tmp_path, version: str | None, limit: str, joint_type: str = "revolute", name: str = "r.urdf"):
    v = "" if version is None else f' version="{version}"'
    text = (f'<?xml version="1.0"?>\n<robot name="r"{v}>\n  <link name="a">{INERT}</link>\n'
            f'  <link name="b">{INERT}</link>\n  <joint name="j" type="{joint_type}">\n'
            f'    <parent link="a"/><child link="b"/><axis xyz="0 0 1"/>\n    {limit}\n  </joint>\n</robot>\n')
    path = tmp_path / name
    path.write_text(text)
    return path


def _by_code(path, code):
    return [d for d in check(path, select=[code]) if d.code == code]


@pytest.mark.parametrize("version", ["1.0", "1.1", "1.2", "1.3", "2.0", "0.9", "1", "1.2.0", " 1.2", "1.2 ",
                                     "+1.1", "1.02", "1.-0", "v1", "1,0", "", "1."])
def test_sc02_refuses_exactly_the_versions_urdfdom_refuses(tmp_path, version):
    path = _robot(tmp_path, version, '<limit lower="-1" upper="1" effort="1" velocity="1"/>')
    urdfdom_loads = check_urdf(path).returncode == 0
    reported = bool(_by_code(path, "SC02"))
    assert reported == (not urdfdom_loads), (version, urdfdom_loads)


@pytest.mark.parametrize("version, severity", [(None, "warning"), ("1.1", "warning"), ("1.2", "error")])
def test_jl01_missing_bound_is_an_error_from_1_2(tmp_path, version, severity):
    path = _robot(tmp_path, version, '<limit upper="1" effort="1" velocity="1"/>')
    [d] = _by_code(path, "JL01")
    assert d.severity == severity
    assert (check_urdf(path).returncode == 0) == (severity != "error")


@pytest.mark.parametrize("version, severity", [(None, "error"), ("1.1", "error"), ("1.2", "warning")])
def test_sc10_missing_effort_is_allowed_from_1_2(tmp_path, version, severity):
    path = _robot(tmp_path, version, '<limit lower="-1" upper="1" velocity="1"/>')
    [d] = _by_code(path, "SC10")
    assert d.severity == severity and "effort" in d.message
    assert (check_urdf(path).returncode == 0) == (severity != "error")


@pytest.mark.parametrize("version", [None, "1.2"])
def test_sc10_no_limit_at_all_is_an_error_in_every_version(tmp_path, version):
    path = _robot(tmp_path, version, "")
    [d] = _by_code(path, "SC10")
    assert d.severity == "error"
    assert check_urdf(path).returncode != 0


def test_jl02_one_absent_bound_counts_as_zero_only_below_1_2(tmp_path):
    below = _robot(tmp_path, "1.1", '<limit lower="0.5" effort="1" velocity="1"/>', name="a.urdf")
    assert [d.severity for d in _by_code(below, "JL02")] == ["error"]  # upper defaults to 0 < 0.5
    at = _robot(tmp_path, "1.2", '<limit lower="0.5" effort="1" velocity="1"/>', name="b.urdf")
    assert _by_code(at, "JL02") == []  # unbounded in 1.2; JL01 reports the missing bound
    assert [d.severity for d in _by_code(at, "JL01")] == ["error"]
    inverted = _robot(tmp_path, "1.2", '<limit lower="1" upper="-1" effort="1" velocity="1"/>', name="c.urdf")
    assert [d.severity for d in _by_code(inverted, "JL02")] == ["error"]
    assert check_urdf(inverted).returncode != 0


@pytest.mark.parametrize("attribute", ["acceleration", "deceleration", "jerk"])
def test_jl09_negative_dynamic_limit_from_1_2_only(tmp_path, attribute):
    limit = f'<limit lower="-1" upper="1" effort="1" velocity="1" {attribute}="-2"/>'
    at = _robot(tmp_path, "1.2", limit, name="a.urdf")
    [d] = _by_code(at, "JL09")
    assert attribute in d.message and d.severity == "error"
    assert check_urdf(at).returncode != 0
    below = _robot(tmp_path, "1.1", limit, name="b.urdf")
    assert _by_code(below, "JL09") == []
    assert check_urdf(below).returncode == 0  # ignored below 1.2 ...
    [d] = _by_code(below, "SC03")  # ... and that is reported
    assert d.severity == "warning" and attribute in d.message


def test_jl09_zero_is_not_negative(tmp_path):
    path = _robot(tmp_path, "1.2", '<limit lower="-1" upper="1" effort="1" velocity="1" acceleration="0" jerk="0"/>')
    assert _by_code(path, "JL09") == []


@pytest.mark.parametrize("version, severity", [("1.1", "warning"), ("1.2", "error")])
def test_sc06_bad_acceleration_matters_from_1_2(tmp_path, version, severity):
    path = _robot(tmp_path, version, '<limit lower="-1" upper="1" effort="1" velocity="1" acceleration="fast"/>')
    [d] = _by_code(path, "SC06")
    assert d.severity == severity
    assert (check_urdf(path).returncode == 0) == (severity != "error")


def test_sc03_quaternion_before_1_1_stays_an_error(tmp_path):
    path = tmp_path / "q.urdf"
    path.write_text(f'<robot name="r"><link name="a">{INERT}</link><link name="b">{INERT}</link>'
                    '<joint name="j" type="fixed"><parent link="a"/><child link="b"/>'
                    '<origin quat_xyzw="0 0 0.7071068 0.7071068"/></joint></robot>')
    [d] = _by_code(path, "SC03")
    assert d.severity == "error" and "quat_xyzw" in d.message


@pytest.mark.parametrize("shape, version, severity", [
    ('<box size="0.1 0 0.1"/>', "1.1", "warning"), ('<box size="0.1 0 0.1"/>', "1.2", "error"),
    ('<box size="0.1 -1 0.1"/>', "1.1", "error"), ('<sphere radius="0"/>', None, "warning"),
    ('<sphere radius="0"/>', "1.2", "error"), ('<sphere radius="-1"/>', "1.0", "error"),
    ('<cylinder radius="0.1" length="0"/>', "1.2", "error"),
    ('<capsule radius="0.1" length="-0.2"/>', "1.2", "error"), ('<capsule radius="0" length="0.2"/>', "1.1", "warning"),
])
def test_ge01_zero_sizes_are_errors_where_urdfdom_refuses_them(tmp_path, shape, version, severity):
    path = tmp_path / "g.urdf"
    v = "" if version is None else f' version="{version}"'
    path.write_text(f'<robot name="r"{v}><link name="a">{INERT}'
                    f'<collision><geometry>{shape}</geometry></collision></link></robot>')
    [d] = _by_code(path, "GE01")
    assert d.severity == severity
    # urdfdom loads the link anyway (parseLink's result is ignored), but from 1.2 it drops the
    # geometry, and its log says so
    out = check_urdf(path)
    assert ("positive finite" in out.stderr + out.stdout) == (version == "1.2")
