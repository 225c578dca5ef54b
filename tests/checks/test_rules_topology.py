"""Topology, limits, xml and asset rules on inputs the case files do not cover: big loops,
hostile files, units in messages, one finding per problem."""

from __future__ import annotations

import textwrap

from robokin.checks.engine import check_paths
from robokin.checks.registry import all_rules
from robokin.checks.rule import CheckContext
from robokin.checks.rules.tp05_kinematic_cycle import find_cycles
from robokin.model import Joint, Link, Robot


def _write(tmp_path, text: str, name: str = "r.urdf"):
    path = tmp_path / name
    path.write_bytes(text.encode() if isinstance(text, str) else text)
    return str(path)


def _codes(path: str, select=None) -> list[tuple[str, int]]:
    return [(d.code, d.line) for d in check_paths([path], select=select).diagnostics]


def _robot(body: str) -> str:
    return f'<?xml version="1.0"?>\n<robot name="r">\n{textwrap.dedent(body)}\n</robot>\n'


def _chain(n: int, close: bool) -> Robot:
    links = tuple(Link(name=f"l{i}") for i in range(n))
    joints = [Joint(name=f"j{i}", type="fixed", parent=f"l{i}", child=f"l{i + 1}") for i in range(n - 1)]
    if close:
        joints.append(Joint(name="back", type="fixed", parent=f"l{n - 1}", child="l1"))
    return Robot(name="r", links=links, joints=tuple(joints))


def test_a_long_loop_is_found_once_without_recursion() -> None:
    robot = _chain(20000, close=True)
    cycles = find_cycles({j.parent: [j] for j in robot.joints})  # its speed: benchmarks/limits.py
    assert len(cycles) == 1 and len(cycles[0]) == 19999 and cycles[0][-1].name == "back"


def test_all_rules_on_a_large_robot_find_nothing_in_a_plain_chain() -> None:
    """3,000 links welded in one chain (no loops, one root, nothing physical to judge): no rule
    may report anything, nor recurse 3,000 deep (its speed: benchmarks/limits.py)."""
    robot = _chain(3000, close=False)
    rules = [r for r in all_rules() if "urdf" in r.kinds and not r.code.startswith("RK")]
    found = []
    for rule_cls in rules:
        ctx = CheckContext(path="x.urdf", kind="urdf", robot=robot, options=dict(rule_cls.options))
        found += [(rule_cls.code, f.message) for f in rule_cls().check(ctx)]
    assert found == []


def test_cycle_reports_the_loop_and_no_root(tmp_path) -> None:
    path = _write(tmp_path, _robot("""
        <link name="a"/><link name="b"/>
        <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
        <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint>"""))
    found = check_paths([path], select=["TP"]).diagnostics
    assert sorted(d.code for d in found) == ["TP02", "TP05"]
    cycle = next(d for d in found if d.code == "TP05")
    assert "'a' -> 'b' -> 'a'" in cycle.message and "'ba'" in cycle.message


def test_second_roots_are_the_smaller_trees(tmp_path) -> None:
    path = _write(tmp_path, _robot("""
        <link name="lonely"/>
        <link name="base"/><link name="arm"/>
        <joint name="j" type="fixed"><parent link="base"/><child link="arm"/></joint>"""))
    found = check_paths([path], select=["TP02"]).diagnostics
    assert len(found) == 1 and found[0].message.startswith("link 'lonely' is a second root") and found[0].line == 4


def test_limit_messages_carry_units_by_joint_type(tmp_path) -> None:
    path = _write(tmp_path, _robot("""
        <link name="a"/><link name="b"/><link name="c"/>
        <joint name="elbow" type="revolute"><parent link="a"/><child link="b"/>
          <limit lower="1.2" upper="0.5" effort="-3" velocity="1"/></joint>
        <joint name="slide" type="prismatic"><parent link="b"/><child link="c"/>
          <limit lower="0.4" upper="0.1" effort="5" velocity="-1"/></joint>"""))
    msgs = sorted(d.message for d in check_paths([path], select=["JL"]).diagnostics)
    assert msgs == ["joint 'elbow': effort -3 N m is negative",
                    "joint 'elbow': lower 1.2 rad > upper 0.5 rad",
                    "joint 'slide': lower 0.4 m > upper 0.1 m",
                    "joint 'slide': velocity -1 m/s is negative"]


def test_an_absent_bound_counts_as_zero(tmp_path) -> None:
    path = _write(tmp_path, _robot("""
        <link name="a"/><link name="b"/>
        <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
          <limit lower="0.5" effort="1" velocity="1"/></joint>"""))
    found = {d.code: d.message for d in check_paths([path], select=["JL"]).diagnostics}
    assert set(found) == {"JL01", "JL02"}
    assert "upper 0 (absent, default) rad" in found["JL02"]


def test_mimic_chain_and_cycle_are_told_apart(tmp_path) -> None:
    def j(name, child, mimic=""):
        m = f'<mimic joint="{mimic}"/>' if mimic else ""
        return (f'<joint name="{name}" type="revolute"><parent link="base"/><child link="{child}"/>'
                f'<limit lower="-1" upper="1" effort="1" velocity="1"/>{m}</joint>')
    links = "".join(f'<link name="{n}"/>' for n in ("base", "l1", "l2", "l3", "l4"))
    path = _write(tmp_path, _robot(links + j("a", "l1", "b") + j("b", "l2", "a") + j("c", "l3") + j("d", "l4", "a")))
    found = [(d.code, d.message) for d in check_paths([path], select=["TP07", "TP09"]).diagnostics]
    codes = sorted(c for c, _ in found)
    # a <-> b is one cycle; d follows a, which is a mimic: a chain
    assert codes == ["TP07", "TP09"]


def test_hostile_files_are_xml_findings(tmp_path) -> None:
    secret = tmp_path / "secret.txt"
    secret.write_text("TOP-SECRET")
    xxe = (f'<?xml version="1.0"?>\n<!DOCTYPE r [<!ENTITY x SYSTEM "file://{secret}">]>\n'
           '<robot name="r"><link name="&x;"/></robot>\n')
    lol = ('<?xml version="1.0"?>\n<!DOCTYPE r [<!ENTITY a "aaaaaaaaaa">'
           + "".join(f'<!ENTITY {c} "{("&" + p + ";") * 10}">' for p, c in zip("abcdefgh", "bcdefghi"))
           + ']>\n<robot name="&i;"><link name="base"/></robot>\n')
    cases = {"xxe.urdf": (xxe, "XML02"), "bomb.urdf": (lol, "XML02"), "empty.urdf": ("", "XML01"),
             "garbage.urdf": (bytes(range(256)) * 4, "XML01"),
             "deep.urdf": ("<robot name='r'>" + "<a>" * 300 + "</a>" * 300 + "</robot>", "XML03")}
    for name, (text, code) in cases.items():
        path = _write(tmp_path, text, name)
        found = check_paths([path]).diagnostics  # how fast: benchmarks/limits.py
        codes = {d.code for d in found}
        assert code in codes and not codes & {"RK00", "RK03"}, (name, found)
        assert all("TOP-SECRET" not in d.message for d in found)


def test_xacro_markup_only_in_plain_urdf(tmp_path) -> None:
    text = _robot('<link name="base"><visual><geometry><box size="${w} 1 1"/></geometry></visual></link>')
    assert ("XML04", 3) in _codes(_write(tmp_path, text), select=["XML04"])


def test_one_package_not_found_per_package(tmp_path) -> None:
    vis = '<visual><geometry><mesh filename="package://nopkg_zz/m{}.stl"/></geometry></visual>'
    path = _write(tmp_path, _robot('<link name="base">' + vis.format(1) + vis.format(2) + '</link>'))
    assert [c for c, _ in _codes(path, select=["AS"])] == ["AS02"]
