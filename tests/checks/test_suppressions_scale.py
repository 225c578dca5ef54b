"""Suppression comments in hostile numbers: the scan, the directive parser and the matching stay
linear, and give exactly what the straightforward versions give (checked against them).

Before, an unterminated ``<!--`` repeated through a file made the comment regex quadratic (a
1 MiB file: most of an hour), a long run of spaces did the same to the directive regex, and every
finding was compared with every suppression (3,000 suppressed links: 27 million comparisons).
"""

from __future__ import annotations

import re

from hypothesis import given, settings
from hypothesis import strategies as st

from robokin.checks import suppressions as sup_mod
from robokin.checks.diagnostic import Diagnostic
from robokin.checks.engine import check_paths
from robokin.checks.suppressions import Suppression, apply_suppressions

_OLD_COMMENT = re.compile(r"<!--(.*?)-->", re.S)
_OLD_DIRECTIVE = re.compile(r"^\s*robokin:\s*(disable-file|disable)\b\s*(?:=\s*(.*?))?\s*$", re.S)


def _old_parse(comment: str):
    """The old regex's reading, with the selectors deduplicated (as they are now) and no cap hit."""
    m = _OLD_DIRECTIVE.match(comment)
    if m is None:
        return None
    codes = tuple(dict.fromkeys(c.strip() for c in (m.group(2) or "").split(",") if c.strip()))
    return m.group(1) == "disable-file", codes, 0


pieces = st.lists(st.sampled_from(["<!--", "-->", "<", "!", "-", " ", "\n", "a", "robokin:",
                                   " disable=", "IN01", ",", "disable-file"]), max_size=40).map("".join)


@settings(max_examples=400, deadline=None)
@given(pieces)
def test_the_comment_scan_finds_what_the_regex_found(text):
    assert [body for _, _, body in sup_mod._xml_comments(text)] == \
        [m.group(1) for m in _OLD_COMMENT.finditer(text)]


@settings(max_examples=400, deadline=None)
@given(pieces)
def test_the_directive_parser_reads_what_the_regex_read(comment):
    assert sup_mod._parse_directive(comment) == _old_parse(comment)


def test_an_unterminated_comment_flood_is_linear(tmp_path):
    import time

    text = "<!--" * 250_000 + " robokin: disable-file"  # 1 MiB, not XML
    start = time.perf_counter()
    assert list(sup_mod._xml_comments(text)) == []
    spaced = "A" + " " * 200_000 + "B"
    assert sup_mod._parse_directive(f"robokin: disable={spaced}" + " " * 100_000) == (False, (spaced,), 0)
    path = tmp_path / "flood.urdf"
    path.write_text(text)
    report = check_paths([path])
    assert report.diagnostics and report.diagnostics[0].severity == "error"
    assert time.perf_counter() - start < 60  # was most of an hour


places = st.tuples(st.integers(0, 6), st.integers(0, 6), st.sampled_from(["", "robot", "link[@name='a']",
                                                                          "link[@name='a']/visual",
                                                                          "link[@name='a/b']", "joint[@name='j']"]))
selectors = st.lists(st.sampled_from(["IN01", "IN", "I", "in", "ALL", "all", "joint-axis-zero", "KN",
                                      "kn01", "XX99", " IN01 "]), max_size=3).map(tuple)


@st.composite
def sups(draw):
    start, span, element = draw(places)
    return Suppression(draw(st.integers(1, 9)), 1, draw(selectors), draw(st.booleans()) and draw(st.booleans()),
                       element, start, start + span - 1 if span else -1,
                       draw(st.booleans()) and draw(st.booleans()) and draw(st.booleans()))


diags = st.builds(lambda line, code_name, element: Diagnostic("f.urdf", line, 1, code_name[0], code_name[1],
                                                              "error", "m", element),
                  st.integers(0, 8), st.sampled_from([("IN01", "inertia-triangle"), ("KN01", "joint-axis-zero"),
                                                      ("IN02", "inertia-not-positive-definite")]),
                  st.sampled_from(["", "link[@name='a']", "link[@name='a']/visual/geometry",
                                   "link[@name='a/b']/collision", "link[@name='ab']", "joint[@name='j']/axis"]))


def _naive(diagnostics, suppressions):
    kept = []
    for d in diagnostics:
        hit = False
        for s in suppressions:
            if s.covers(d):
                s.used = hit = True
        if not hit:
            kept.append(d)
    return kept


@settings(max_examples=400, deadline=None)
@given(st.lists(diags, max_size=12), st.lists(sups(), max_size=12))
def test_the_index_changes_nothing_but_the_work(ds, ss):
    import copy

    ss2 = copy.deepcopy(ss)
    assert apply_suppressions(ds, ss) == _naive(ds, ss2)
    assert [s.used for s in ss] == [s.used for s in ss2]


def test_many_suppressions_and_findings_take_work_in_proportion(tmp_path, monkeypatch):
    calls = []
    real = Suppression.covers

    def counting(self, diag):
        calls.append(1)
        return real(self, diag)

    monkeypatch.setattr(Suppression, "covers", counting)
    n = 1500
    parts = ['<robot name="r">', '<link name="base"/>']
    for i in range(n):
        parts.append(f'<!-- robokin: disable=GE01 -->\n<link name="l{i}"><visual><geometry>'
                     '<box size="0 1 1"/></geometry></visual></link>')
    parts.append("</robot>")
    path = tmp_path / "many.urdf"
    path.write_text("\n".join(parts))
    report = check_paths([path])
    assert not [d for d in report.diagnostics if d.code == "GE01"]  # every one suppressed
    findings = len(report.diagnostics) + n
    assert len(calls) < 10 * findings, (len(calls), findings)  # the product would be ~5 million
