"""Suppression comments as a denial of service (issue 22, item 9), and the trailing comment on an
element's own line (issue 17, "Inline suppressions").

Before: one comment with 60,000 selectors took a minute (each selector was compared with every
rule and with every other selector), 400,000 selectors in a 3 MB file gave 113 MB of JSON in
985 MB, and a DH table with 20,000 directives took a minute (each looked for its next line from
scratch). Now selectors are deduplicated and capped, comments are capped, and both are reported
once by RK04. Each case runs in a wrapper process that measures its time and peak memory.
"""

from __future__ import annotations

import json
import time

import pytest

from robokin.checks import check, check_paths
from robokin.checks.diagnostic import Diagnostic
from robokin.checks.suppressions import MAX_SELECTORS, MAX_SUPPRESSIONS, Suppression, apply_suppressions

from ..measure_helpers import baseline_mb, run_measured


@pytest.fixture(scope="module")
def base_mb() -> float:
    return baseline_mb()


def _measured_check(path, base_mb, seconds=30.0, mb=300):
    m = run_measured(f"""
import json
from robokin.checks import check_paths
from robokin.checks.formats import format_report
report = check_paths([{str(path)!r}])
text = format_report(report, "json")
codes = {{}}
for d in report.diagnostics:
    codes[d.code] = codes.get(d.code, 0) + 1
outcome["result"] = {{"codes": codes, "json_bytes": len(text.encode()),
                      "rk04": [d.message for d in report.diagnostics if d.code == "RK04"]}}
""", timeout_s=180)
    assert m.error is None, m.error
    assert m.seconds < seconds, m
    assert m.self_mb < base_mb + mb, (m.self_mb, base_mb)
    return m.result


def _urdf(tmp_path, selectors: str, links: int = 100):
    body = "\n".join(f'<link name="l{i}"/>' for i in range(links))
    path = tmp_path / "flood.urdf"
    path.write_text(f'<robot name="r">\n<!-- robokin: disable={selectors} -->\n<link name="base"/>\n{body}\n</robot>\n')
    return path


def test_sixty_thousand_selectors_in_one_comment(tmp_path, base_mb):
    # known and unknown codes alternating: every unknown one was compared with every known one
    sel = ",".join("IN01" if i % 2 else f"Z{i}" for i in range(60_000))
    result = _measured_check(_urdf(tmp_path, sel), base_mb)
    assert result["codes"].get("RK02", 0) <= MAX_SELECTORS, result["codes"]
    [limit] = result["rk04"]
    assert f"29,901 more distinct selectors than the {MAX_SELECTORS}" in limit, limit  # 30,001 distinct


def test_four_hundred_thousand_selectors_in_three_megabytes(tmp_path, base_mb):
    path = _urdf(tmp_path, ",".join(f"Z{i}" for i in range(400_000)), links=1)
    assert path.stat().st_size > 3_000_000
    result = _measured_check(path, base_mb)
    assert result["json_bytes"] < 200_000, result["json_bytes"]  # was 113 MB
    assert result["codes"]["RK02"] == MAX_SELECTORS and len(result["rk04"]) == 1


def test_a_dh_table_with_twenty_thousand_directives(tmp_path, base_mb):
    lines = ["name: t", "convention: standard", "units: {length: m, angle: rad}", "joints:"]
    lines += ["# robokin: disable=DH06"] * 20_000
    lines += ["  - {type: revolute, a: 0, alpha: 0, d: 0, theta: 0, velocity: 0}"]
    path = tmp_path / "flood.dh.yaml"
    path.write_text("\n".join(lines) + "\n")
    result = _measured_check(path, base_mb)
    assert "DH06" not in result["codes"]  # the comments read still cover the row after them
    assert "RK01" not in result["codes"]
    [limit] = result["rk04"]
    assert f"10,000 suppression comments past the first {MAX_SUPPRESSIONS:,}" in limit, limit


def test_a_hundred_thousand_comments_before_one_element(tmp_path, base_mb):
    parts = ['<robot name="r">', '<link name="base">']
    parts += ["<!--robokin:disable-->"] * 100_000
    parts += ['<visual><geometry><box size="0 1 1"/></geometry></visual></link>', "</robot>"]
    path = tmp_path / "stacked.urdf"
    path.write_text("\n".join(parts))
    result = _measured_check(path, base_mb)
    assert "GE01" not in result["codes"]
    assert result["codes"]["RK04"] == 1 and "90,000 suppression comments" in result["rk04"][0]


def test_matching_many_suppressions_of_one_element_is_linear():
    """10,000 suppressions of one element and 10,000 findings in it: asked pair by pair that is
    10^8 checks; here each suppression is one lookup."""
    diags = [Diagnostic("f.urdf", 5 + i, 1, "GE01", "size-not-positive", "error", "m",
                        f"link[@name='a']/visual[{i}]/geometry/box") for i in range(10_000)]
    diags += [Diagnostic("f.urdf", 7, 1, "GE01", "size-not-positive", "error", "m", "")] * 2_000
    sups = [Suppression(2 + i, 1, ("GE01", "GE", "size-not-positive"), False, "link[@name='a']", 3, 10_006)
            for i in range(10_000)]
    start = time.perf_counter()
    kept = apply_suppressions(diags, sups)
    assert time.perf_counter() - start < 3.0
    assert kept == [] and all(s.used for s in sups)


def test_selectors_are_deduplicated(tmp_path):
    path = _urdf(tmp_path, ",".join(["IN01"] * 5_000 + ["QQ99"] * 5_000), links=1)
    found = check(path)
    assert [d.code for d in found if d.code in ("RK02", "RK04")] == ["RK02"]  # QQ99 once, no cap hit
    unused = [d.message for d in found if d.code == "RK01"]
    assert unused == ["suppression of IN01, QQ99 matches no finding in <link[@name='base']>; remove it"]


# --- a trailing comment at the end of the element's own line (issue 17) -----------------------

def _findings(tmp_path, body: str, select: list[str]) -> list[tuple[str, int, str]]:
    f = tmp_path / "trail.urdf"
    f.write_text(f'<?xml version="1.0"?>\n<robot name="s">\n<link name="base"/>\n{body}\n</robot>\n')
    return sorted((d.code, d.line, d.element) for d in check(f, select=select))


_EFFORT = ('<joint name="{n}" type="revolute">{c}\n  <parent link="base"/><child link="{child}"/>\n'
           '  <axis xyz="0 0 1"/>\n  <limit lower="-1" upper="1" effort="-1" velocity="1"/>\n</joint>')


def test_a_trailing_comment_after_the_start_tag_covers_the_element_and_its_children(tmp_path):
    body = ('<link name="l1"/><link name="l2"/>\n'
            + _EFFORT.format(n="a", c="  <!-- robokin: disable=JL04 -->", child="l1") + "\n"
            + _EFFORT.format(n="b", c="", child="l2"))
    found = _findings(tmp_path, body, ["JL04", "RK"])
    assert found == [("JL04", 13, "joint[@name='b']/limit")], found


def test_a_trailing_comment_after_an_empty_element_covers_it_not_the_next_line(tmp_path):
    mass = '<link name="{n}"><inertial>\n  <mass value="-1"/>{c}\n  <inertia ixx="1" ixy="0" ixz="0" iyy="1" ' \
           'iyz="0" izz="1"/>\n</inertial></link>'
    body = (mass.format(n="a", c="  <!-- robokin: disable=MS01 -->") + "\n"
            + mass.format(n="b", c=""))
    found = _findings(tmp_path, body, ["MS01", "RK"])
    assert found == [("MS01", 9, "link[@name='b']/inertial/mass")], found


def test_a_trailing_comment_after_a_closing_tag_covers_that_element(tmp_path):
    box = '<link name="{n}">\n  <visual><geometry><box size="0 1 1"/></geometry></visual>\n</link>{c}'
    body = box.format(n="a", c=" <!-- robokin: disable=GE01 -->") + "\n" + box.format(n="b", c="")
    found = _findings(tmp_path, body, ["GE01", "RK"])
    assert found == [("GE01", 8, "link[@name='b']/visual/geometry/box")], found


def test_a_comment_followed_by_an_element_on_its_line_stands_before_that_element(tmp_path):
    box = '<link name="{n}"><visual><geometry><box size="0 1 1"/></geometry></visual></link>'
    body = box.format(n="a") + "<!-- robokin: disable=GE01 -->" + box.format(n="b")
    found = _findings(tmp_path, body, ["GE01", "RK"])
    assert [e for _, _, e in found] == ["link[@name='a']/visual/geometry/box"], found


def test_a_trailing_comment_that_covers_nothing_is_reported_stale(tmp_path):
    found = _findings(tmp_path, '<link name="quiet"/> <!-- robokin: disable=GE01 -->', ["GE01", "RK"])
    assert found == [("RK01", 4, "")]
    message = [d.message for d in check(tmp_path / "trail.urdf", select=["GE01", "RK"])][0]
    assert "in <link[@name='quiet']>" in message, message


def test_the_hostile_corpus_file_with_trailing_comments(tmp_path):
    """Trailing comments in a run on one line, after a comment, and after the XML declaration."""
    f = tmp_path / "mixed.urdf"
    f.write_text('<?xml version="1.0"?><!-- robokin: disable=SC02 -->\n'
                 '<robot name="m" version="9.9">\n<link name="base"/>\n'
                 '<link name="a"><visual><geometry><box size="0 1 1"/></geometry></visual></link>'
                 '<!-- note --><!-- robokin: disable=GE01 --><!-- more -->\n</robot>\n')
    assert [d.code for d in check(f, select=["SC02", "GE01", "RK"])] == []
    report = json.loads(json.dumps([d.to_dict() for d in check_paths([f]).diagnostics]))
    assert all(d["code"] != "RK00" for d in report)
