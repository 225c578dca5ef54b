"""No rule ever raises: random odd models (None everywhere, duplicates, dangling names, cycles),
randomly mutated case files through the whole engine, and random DH mappings."""

from __future__ import annotations

import math
import os
import tempfile
from pathlib import Path

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from robokin.checks.registry import all_rules
from robokin.checks.rule import CheckContext, Finding
from robokin.model import (
    Box,
    Collision,
    Cylinder,
    Geometry,
    Inertia,
    Inertial,
    Joint,
    JointLimit,
    Link,
    Material,
    Mesh,
    Mimic,
    Pose,
    Robot,
    SafetyController,
    SourceSpan,
    Sphere,
    Visual,
)

RULES = [r for r in all_rules() if r.__module__.startswith("robokin.checks.rules.") and not r.code.startswith("RK")]
URDF_RULES = [r for r in RULES if "urdf" in r.kinds]
DH_RULES = [r for r in RULES if "dh" in r.kinds]
CASES = Path(__file__).parent / "cases"

names = st.sampled_from(["a", "b", "c", "d", "", None])
nums = st.one_of(st.none(), st.sampled_from([0.0, -0.0, 1.0, -1.0, 1e-12, 1e12, -5.0, math.pi / 2, 0.5]),
                 st.floats(-1e3, 1e3, allow_nan=False))
vec3 = st.one_of(st.none(), st.tuples(nums.filter(lambda x: x is not None), nums.filter(lambda x: x is not None),
                                      nums.filter(lambda x: x is not None)))
spans = st.one_of(st.none(), st.builds(SourceSpan, st.just("x.urdf"), st.integers(0, 50), st.integers(0, 9)))
pose = st.one_of(st.none(), st.builds(Pose, xyz=vec3, rpy=vec3, span=spans,
                                      quat_xyzw=st.one_of(st.none(), st.just((0.0, 0.0, 0.0, 1.0)))))
filenames = st.sampled_from(["meshes/x.stl", "package://p/x.stl", "package:/p/x.stl", "package://", "",
                             "http://example.com/x.stl", "model://m/x.dae", "file://host/x.stl", "/abs/x.stl"])
shape = st.one_of(st.builds(Box, size=vec3), st.builds(Cylinder, radius=nums, length=nums),
                  st.builds(Sphere, radius=nums), st.builds(Mesh, filename=st.one_of(st.none(), filenames), scale=vec3))
geometry = st.one_of(st.none(), st.builds(Geometry, shapes=st.lists(shape, max_size=3).map(tuple)))
material = st.one_of(st.none(), st.builds(Material, name=names, texture=st.one_of(st.none(), filenames),
                                          color=st.one_of(st.none(), st.just((1.0, 0.0, 0.0, 1.0)), st.just((0.0, 0.0, 1.0, 1.0)))))
inertia = st.one_of(st.none(), st.builds(Inertia, ixx=nums, ixy=nums, ixz=nums, iyy=nums, iyz=nums, izz=nums))
inertial = st.one_of(st.none(), st.builds(Inertial, origin=pose, mass=nums, inertia=inertia))
link = st.builds(Link, name=names, inertial=inertial, span=spans,
                 visuals=st.lists(st.builds(Visual, origin=pose, geometry=geometry, material=material), max_size=2).map(tuple),
                 collisions=st.lists(st.builds(Collision, origin=pose, geometry=geometry), max_size=2).map(tuple))
joint = st.builds(
    Joint, name=names, parent=names, child=names, origin=pose, axis=vec3, span=spans,
    type=st.sampled_from(["revolute", "continuous", "prismatic", "fixed", "floating", "planar", "hinge", None]),
    limit=st.one_of(st.none(), st.builds(JointLimit, lower=nums, upper=nums, effort=nums, velocity=nums)),
    mimic=st.one_of(st.none(), st.builds(Mimic, joint=names, multiplier=nums, offset=nums)),
    safety_controller=st.one_of(st.none(), st.builds(SafetyController, soft_lower_limit=nums, soft_upper_limit=nums)),
)
robots = st.builds(Robot, name=names, version=st.sampled_from([None, "1.0", "1.1", "2", "x.y", ""]),
                   links=st.lists(link, max_size=6).map(tuple), joints=st.lists(joint, max_size=6).map(tuple),
                   materials=st.lists(material.filter(lambda m: m is not None), max_size=2).map(tuple))


def _run_all(ctx: CheckContext, rules) -> list[Finding]:
    out: list[Finding] = []
    for rule_cls in rules:
        ctx.options = dict(rule_cls.options)
        found = list(rule_cls().check(ctx))
        for f in found:
            assert isinstance(f, Finding) and isinstance(f.message, str) and f.message
            assert f.severity in (None, "error", "warning", "info")
        out.extend(found)
    return out


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(robot=robots, target=st.sampled_from([None, "mujoco", "gazebo"]))
def test_rules_never_raise_on_odd_models(robot: Robot, target: str | None) -> None:
    ctx = CheckContext(path="/nonexistent/dir/x.urdf", kind="urdf", robot=robot, target=target)
    _run_all(ctx, URDF_RULES)


_CASE_TEXTS = [p.read_text() for p in sorted(CASES.glob("*/*.urdf"))]


@st.composite
def mutated_urdf(draw) -> str:
    text = draw(st.sampled_from(_CASE_TEXTS))
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(["delete", "duplicate", "number", "name"]))
        lines = text.splitlines()
        i = draw(st.integers(0, max(len(lines) - 1, 0)))
        if op == "delete" and len(lines) > 3:
            del lines[i]
        elif op == "duplicate":
            lines.insert(i, lines[i])
        elif op == "number":
            lines[i] = lines[i].replace("1", draw(st.sampled_from(["-1", "0", "1e308", "nan", "1,5", ""])), 1)
        else:
            lines[i] = lines[i].replace('"arm"', draw(st.sampled_from(['"base"', '""', '"zzz"'])), 1)
        text = "\n".join(lines)
    return text


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(text=mutated_urdf())
def test_mutated_case_files_give_findings_not_internal_errors(text: str) -> None:
    from robokin.checks.engine import check_paths

    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "mutated.urdf")
        with open(path, "w") as fh:
            fh.write(text)
        report = check_paths([path])
    assert not [x for x in report.diagnostics if x.code == "RK00"], report.diagnostics


cells = st.one_of(st.none(), st.integers(-400, 400), st.floats(allow_nan=False, allow_infinity=False, width=32),
                  st.sampled_from(["q1", "pi/2", "-pi", "", "x", "1e999", [1, 2], {"a": 1}, True]))
dh_rows = st.one_of(st.dictionaries(st.sampled_from(["type", "a", "alpha", "d", "theta", "lower", "upper",
                                                     "velocity", "mass", "offset"]),
                                    st.one_of(cells, st.sampled_from(["revolute", "prismatic", "p", "hinge"])),
                                    max_size=9),
                    cells)
dh_tables = st.one_of(
    st.fixed_dictionaries({}, optional={
        "convention": st.sampled_from(["standard", "modified", "craig", "weird", 3]),
        "units": st.one_of(st.sampled_from(["deg", "mm,deg", "furlong"]),
                           st.dictionaries(st.sampled_from(["length", "angle", "time"]),
                                           st.sampled_from(["m", "mm", "deg", "rad", "s"]), max_size=3)),
        "joints": st.one_of(st.lists(dh_rows, max_size=4), cells),
        "extra": cells,
    }),
    cells, st.lists(cells, max_size=3),
)


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(table=dh_tables, form=st.sampled_from(["yaml", "csv"]))
def test_dh_rules_never_raise_on_odd_tables(table, form: str) -> None:
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, f"t.dh.{form}")
        with open(path, "w") as fh:
            if form == "yaml":
                yaml.safe_dump(table, fh)
            else:
                rows = table.get("joints") if isinstance(table, dict) and isinstance(table.get("joints"), list) else []
                keys = sorted({k for r in rows if isinstance(r, dict) for k in r})
                fh.write(",".join(keys) + "\n")
                for r in rows:
                    fh.write(",".join(str(r.get(k, "")) if isinstance(r, dict) else "" for k in keys) + "\n")
        ctx = CheckContext(path=path, kind="dh", robot=None, error=Exception("x"))
        _run_all(ctx, DH_RULES)
