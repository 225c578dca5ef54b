"""Inline suppressions: an element and its children, disable-file, stale and unknown ones reported."""

from __future__ import annotations

from pathlib import Path

import pytest

from robokin.checks import check
from robokin.checks.diagnostic import Diagnostic
from robokin.checks.suppressions import apply_suppressions, parse_suppressions

DATA = Path(__file__).parent / "data_engine"


def by_code(diags) -> dict[str, list[Diagnostic]]:
    out: dict[str, list[Diagnostic]] = {}
    for d in diags:
        out.setdefault(d.code, []).append(d)
    return out


def test_suppression_covers_its_element_only(zz):
    found = by_code(check(DATA / "suppressed.urdf", select=["ZZ", "RK"]))
    assert [d.message for d in found["ZZ01"]] == ["link 'bad_reported' is bad"]
    assert "ZZ02" not in found  # covered by its rule name


def test_stale_and_unknown_suppressions_are_reported(zz):
    found = by_code(check(DATA / "suppressed.urdf", select=["ZZ", "RK"]))
    [stale] = found["RK01"]
    assert stale.line == 14 and stale.severity == "warning"
    assert "ZZ" in stale.message and "good_stale" in stale.message
    [unknown] = found["RK02"]
    assert unknown.line == 16 and "QQ77" in unknown.message


def test_stale_suppression_of_a_rule_that_did_not_run_is_not_reported(zz):
    found = by_code(check(DATA / "suppressed.urdf", select=["ZZ02", "RK01"]))
    assert "RK01" not in [d.code for d in check(DATA / "clean.urdf", select=["ZZ02", "RK01"])]
    # the ZZ01 comment names a rule that was not selected: not stale; the ZZ one is (ZZ02 ran)
    assert [d.line for d in found.get("RK01", [])] == [14]


def test_suppression_covers_children_by_path_and_by_lines(zz, tmp_path):
    f = tmp_path / "kids.urdf"
    f.write_text("""<robot name="k">
  <link name="base"/>
  <!-- robokin: disable=ZZ02 -->
  <joint name="outer" type="fixed">
    <parent link="base"/>
    <child link="tool"/>
  </joint>
  <link name="tool"/>
</robot>
""")
    sups = parse_suppressions(f.read_text())
    [sup] = sups
    assert (sup.element, sup.start_line, sup.end_line) == ("joint[@name='outer']", 4, 6)
    child = Diagnostic(str(f), 5, 5, "ZZ02", "test-warn-joint", "warning", "m",
                       "joint[@name='outer']/parent")
    by_line = Diagnostic(str(f), 6, 5, "ZZ02", "test-warn-joint", "warning", "m", "")
    sibling = Diagnostic(str(f), 8, 3, "ZZ02", "test-warn-joint", "warning", "m", "link[@name='tool']")
    other_code = Diagnostic(str(f), 5, 5, "ZZ01", "test-bad-link", "error", "m", "joint[@name='outer']/parent")
    similar = Diagnostic(str(f), 9, 1, "ZZ02", "test-warn-joint", "warning", "m", "joint[@name='outer2']")
    kept = apply_suppressions([child, by_line, sibling, other_code, similar], sups)
    assert kept == [sibling, other_code, similar]
    assert sup.used


def test_disable_file_anywhere_covers_everything(zz, tmp_path):
    f = tmp_path / "all.urdf"
    text = (DATA / "findings.urdf").read_text().replace("</robot>", "<!-- robokin: disable-file --></robot>")
    f.write_text(text)
    assert check(f, select=["ZZ", "RK"]) == []


def test_disable_file_with_codes_covers_only_those(zz, tmp_path):
    f = tmp_path / "some.urdf"
    f.write_text((DATA / "findings.urdf").read_text() + "<!-- robokin: disable-file=ZZ01,ZZ05 -->\n")
    assert {d.code for d in check(f, select=["ZZ", "RK"])} == {"ZZ02"}


def test_disable_file_covers_an_unreadable_file(tmp_path):
    f = tmp_path / "broken.urdf"
    f.write_text("<!-- robokin: disable-file -->\n<robot name='x'><link name='a'>\n")
    assert check(f) == []
    f.write_text("<robot name='x'><link name='a'>\n")
    assert [d.code for d in check(f)] == ["XML01"]


def test_unused_disable_file_is_reported(zz, tmp_path):
    f = tmp_path / "clean.urdf"
    f.write_text((DATA / "clean.urdf").read_text() + "<!-- robokin: disable-file -->\n")
    [diag] = check(f, select=["ZZ", "RK"])
    assert diag.code == "RK01" and "this file" in diag.message


def test_comment_before_the_root_covers_the_document(zz, tmp_path):
    f = tmp_path / "top.urdf"
    f.write_text("<?xml version='1.0'?>\n<!-- robokin: disable=ZZ01 -->\n"
                 + (DATA / "findings.urdf").read_text().split("\n", 1)[1])
    assert {d.code for d in check(f, select=["ZZ", "RK"])} == {"ZZ02", "ZZ05"}


def test_non_directive_comments_and_text_are_ignored():
    text = "<robot name='r'><!-- robokin rocks --><!-- robokin: enable=X --><link name='a'/></robot>"
    assert parse_suppressions(text) == []
    assert parse_suppressions(None) == []


def test_dh_table_hash_comments(tmp_path):
    sups = parse_suppressions("# robokin: disable-file=DH01\nname: x\n# robokin: disable=DH02\njoints: []\n", "dh")
    assert [(s.file_level, s.codes, s.start_line) for s in sups] == [(True, ("DH01",), 0), (False, ("DH02",), 4)]


# --- scope: an element and its children, never a sibling -------------------------------------

def _findings(tmp_path, body: str, select: list[str]) -> list[tuple[str, int, str]]:
    f = tmp_path / "scope.urdf"
    f.write_text(f'<?xml version="1.0"?>\n<robot name="s">\n{body}\n</robot>\n')
    return sorted((d.code, d.line, d.element) for d in check(f, select=select))


_BOX0 = '<geometry><box size="0 1 1"/></geometry>'


def test_disable_before_the_first_visual_does_not_cover_the_second(tmp_path):
    body = (f'<link name="a">\n'
            f'  <!-- robokin: disable=GE01 -->\n'
            f'  <visual>{_BOX0}</visual>\n'
            f'  <visual>{_BOX0}</visual>\n'
            f'  <visual>{_BOX0}</visual>\n'
            f'</link>')
    assert _findings(tmp_path, body, ["GE01", "RK"]) == [
        ("GE01", 6, "link[@name='a']/visual[2]/geometry/box"),
        ("GE01", 7, "link[@name='a']/visual[3]/geometry/box")]


def test_disable_before_a_later_visual_covers_only_that_one(tmp_path):
    body = (f'<link name="a">\n'
            f'  <visual>{_BOX0}</visual>\n'
            f'  <!-- robokin: disable=GE01 -->\n'
            f'  <visual>{_BOX0}</visual>\n'
            f'  <collision>{_BOX0}</collision>\n'
            f'</link>')
    assert _findings(tmp_path, body, ["GE01", "RK"]) == [
        ("GE01", 4, "link[@name='a']/visual/geometry/box"),
        ("GE01", 7, "link[@name='a']/collision/geometry/box")]


def _mass(name: str, value: str = "-1") -> str:
    return (f'<link name="{name}"><inertial><mass value="{value}"/>'
            '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>')


def _effort(name: str, child: str) -> str:
    return (f'<joint name="{name}" type="revolute"><parent link="base"/><child link="{child}"/>'
            '<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="-1" velocity="1"/></joint>')


@pytest.mark.parametrize("names", [("arm", "arm_2"), ("arm", "arm']"), ("a", "a/b"), ("arm_2", "arm")])
def test_sibling_links_sharing_a_name_prefix_do_not_cover_each_other(tmp_path, names):
    first, second = names
    body = f"<!-- robokin: disable=MS01 -->\n{_mass(first)}\n{_mass(second)}"
    found = _findings(tmp_path, body, ["MS01", "RK"])
    assert [(code, line) for code, line, _ in found] == [("MS01", 5)], found


def test_sibling_joints_sharing_a_name_prefix_do_not_cover_each_other(tmp_path):
    body = ('<link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/>\n'
            f'<!-- robokin: disable=JL04 -->\n{_effort("elbow", "l1")}\n{_effort("elbow_2", "l2")}\n'
            f'{_effort("elbow_", "l3")}')
    found = _findings(tmp_path, body, ["JL04", "RK"])
    assert [(code, line) for code, line, _ in found] == [("JL04", 6), ("JL04", 7)], found


def test_siblings_on_one_line_do_not_cover_each_other(tmp_path):
    """A file written on one line (as generators write them): the disable covers the next element
    only, not every finding on its line."""
    body = f"<!-- robokin: disable=MS01 -->{_mass('arm')}{_mass('arm_2')}{_mass('hand')}"
    found = _findings(tmp_path, body, ["MS01", "RK"])
    assert [element for _, _, element in found] == ["link[@name='arm_2']/inertial/mass",
                                                    "link[@name='hand']/inertial/mass"]



def test_stacked_comments_before_one_element_all_cover_it(tmp_path):
    """Two directives (with an ordinary comment between) right before one link: both apply (the
    arm has a negative mass and a box of no size)."""
    arm = _mass("arm").replace("</inertial>", f"</inertial><visual>{_BOX0}</visual>")
    body = (f"<!-- robokin: disable=MS01 -->\n<!-- the old arm -->\n<!-- robokin: disable=GE01 -->\n{arm}\n"
            + _mass("hand").replace("</inertial>", f"</inertial><visual>{_BOX0}</visual>"))
    found = _findings(tmp_path, body, ["MS01", "GE01", "RK"])
    assert [(code, element) for code, _, element in found] == [
        ("GE01", "link[@name='hand']/visual/geometry/box"), ("MS01", "link[@name='hand']/inertial/mass")]


def _dh(tmp_path, rows: list[str], tail: str = "") -> list[tuple[str, int]]:
    f = tmp_path / "t.dh.yaml"
    f.write_text("convention: standard\nunits: {length: m, angle: rad}\njoints:\n"
                 + "".join(f"  - {r}\n" for r in rows) + tail)
    return sorted((d.code, d.line) for d in check(f, select=["DH06", "RK"]))


_BAD_ROW = "{type: revolute, a: 0, alpha: 0, d: 0, theta: 0, velocity: 0}"


def test_dh_trailing_comment_covers_its_own_row_not_the_next(tmp_path):
    found = _dh(tmp_path, [_BAD_ROW + "  # robokin: disable=DH06", _BAD_ROW, _BAD_ROW])
    assert found == [("DH06", 5), ("DH06", 6)]


def test_dh_comment_on_its_own_line_covers_the_next_row_only(tmp_path):
    f = tmp_path / "t.dh.yaml"
    f.write_text("convention: standard\nunits: {length: m, angle: rad}\njoints:\n"
                 f"  - {_BAD_ROW}\n  # robokin: disable=DH06\n\n  - {_BAD_ROW}\n  - {_BAD_ROW}\n")
    assert sorted((d.code, d.line) for d in check(f, select=["DH06", "RK"])) == [("DH06", 4), ("DH06", 8)]


def test_a_disable_with_nothing_after_it_covers_nothing(tmp_path):
    """Nothing follows the last comment: it is stale, and findings of the whole file (line 0) stay."""
    found = _dh(tmp_path, [_BAD_ROW], tail="# robokin: disable=DH06\n")
    assert found == [("DH06", 4), ("RK01", 5)]
    [sup] = parse_suppressions("joints: []\n# robokin: disable=DH05\n", "dh")
    whole_file = Diagnostic("t.dh.yaml", 0, 0, "DH05", "dh-table-invalid", "error", "m", "")
    assert apply_suppressions([whole_file], [sup]) == [whole_file] and not sup.used


def test_only_disable_file_applies_to_a_file_that_was_not_read(tmp_path):
    """A root that is not <robot>: there is no tree, so a disable before the root (which would cover
    a readable document) does not hide why this one was not read; disable-file does."""
    f = tmp_path / "wrong.urdf"
    f.write_text('<?xml version="1.0"?>\n<!-- robokin: disable=SC01 -->\n<robt name="x"><link name="a"/></robt>\n')
    assert [(d.code, d.line) for d in check(f)] == [("SC01", 3)]
    f.write_text('<?xml version="1.0"?>\n<!-- robokin: disable-file=SC01 -->\n<robt name="x"><link name="a"/></robt>\n')
    assert check(f) == []
