"""Numeric rules at their tolerances: the boundary case files are where they say, and options move the
boundary.

The ``cases/<CODE>/{pass,fail}_*`` files hold values just inside and just outside each rule's
tolerance (run by test_rules_cases.py). For IN01/IN02 the tensors are rotated, so that no entry
shows the moments, and sit within a fraction of Drake's tolerance: here the claim written beside
each tensor ("a + b - c = -1.6 tol") is checked exactly, in rational arithmetic, without numpy's
eigenvalues and without robokin. The rest of this file moves each configurable boundary through
``[check.options]`` and checks that the rule follows it, on both sides.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from robokin.checks.engine import check_paths

CASES = Path(__file__).parent / "cases"
EPS = Fraction(2) ** -52
_CLAIM = re.compile(r"(?:a \+ b - c|smallest moment) (?:=\s*)?(-?\d+(?:\.\d+)?) tol")


# --- the IN01 / IN02 tolerance cases, checked exactly ---------------------------------------

def _char_poly(I: list[list[Fraction]]):
    """det(x E - I) of a symmetric 3x3 tensor, exactly: x^3 - t x^2 + m x - d."""
    t = I[0][0] + I[1][1] + I[2][2]
    m = (I[0][0] * I[1][1] - I[0][1] ** 2) + (I[0][0] * I[2][2] - I[0][2] ** 2) + (I[1][1] * I[2][2] - I[1][2] ** 2)
    d = (I[0][0] * (I[1][1] * I[2][2] - I[1][2] ** 2) - I[0][1] * (I[0][1] * I[2][2] - I[1][2] * I[0][2])
         + I[0][2] * (I[0][1] * I[1][2] - I[1][1] * I[0][2]))
    return lambda x: ((x - t) * x + m) * x - d


def _root(p, lo: Fraction, hi: Fraction, width: Fraction) -> tuple[Fraction, Fraction]:
    """An interval of at most ``width`` around the one root of p in [lo, hi] (a sign change)."""
    assert p(lo) * p(hi) < 0, "no sign change: the bracket does not isolate one eigenvalue"
    while hi - lo > width:
        mid = (lo + hi) / 2
        if p(lo) * p(mid) <= 0:
            hi = mid
        else:
            lo = mid
    return lo, hi


def _tensors(path: Path) -> list[tuple[str, list[list[Fraction]]]]:
    """(claim comment, exact tensor) of each link, in document order."""
    text = path.read_text()
    claims = [m.group(1) for m in (_CLAIM.search(c) for c in re.findall(r"<!--(.*?)-->", text)) if m]
    out = []
    for link in ET.fromstring(text.encode()).iter("link"):
        el = link.find("inertial/inertia")
        v = {k: Fraction(float(el.get(k))) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
        out.append([[v["ixx"], v["ixy"], v["ixz"]], [v["ixy"], v["iyy"], v["iyz"]], [v["ixz"], v["iyz"], v["izz"]]])
    assert len(claims) == len(out), f"{path.name}: one claim per tensor"
    return list(zip(claims, out))


@pytest.mark.parametrize("code", ["IN01", "IN02"])
@pytest.mark.parametrize("side", ["pass", "fail"])
def test_tolerance_cases_sit_where_they_claim(code, side):
    path = CASES / code / f"{side}_tolerance.urdf"
    cases = _tensors(path)
    assert len(cases) == 2
    scales = set()
    for claim, I in cases:
        trace = I[0][0] + I[1][1] + I[2][2]
        tol = 10 * EPS * max(Fraction(1), trace / 2)
        scales.add(trace / 2 > 1)
        p = _char_poly(I)
        guess = np.linalg.eigvalsh(np.array(I, dtype=float))  # only to place the brackets
        span = Fraction(float(abs(guess).max())) * Fraction(1, 10**6)
        k = 2 if code == "IN01" else 0                        # IN01: the largest moment; IN02: the smallest
        lo, hi = _root(p, Fraction(float(guess[k])) - span, Fraction(float(guess[k])) + span, tol / 1000)
        if code == "IN01":   # a + b - c = trace - 2 c
            margin = ((trace - 2 * hi) / tol, (trace - 2 * lo) / tol)
        else:
            margin = (lo / tol, hi / tol)
        claimed = float(claim)
        assert abs(float(margin[0]) - claimed) < 0.15 and abs(float(margin[1]) - claimed) < 0.15, (claim, margin)
        # within (pass) or outside (fail) the tolerance by a clear margin, never on it
        assert (-0.8 < float(margin[0]) < 0) if side == "pass" else (float(margin[1]) < -1.3)
        # rotated: every product of inertia is far from zero, so the diagonal alone decides nothing
        assert min(abs(I[0][1]), abs(I[0][2]), abs(I[1][2])) > 1e-5 * abs(trace)
    assert scales == {False, True}, "one tensor at the absolute floor, one where trace/2 sets the tolerance"


def test_tolerance_cases_report_only_the_fail_side():
    for code in ("IN01", "IN02"):
        report = check_paths([CASES / code], select=[code])
        by_file = {Path(f.path).name: [d.code for d in f.diagnostics] for f in report.files}
        assert by_file["fail_tolerance.urdf"] == [code, code]
        assert by_file["pass_tolerance.urdf"] == []


# --- JL02 at lower == upper -----------------------------------------------------------------

def test_equal_limits_are_one_finding_that_does_not_say_inverted():
    report = check_paths([CASES / "JL02" / "pass_boundary.urdf"])
    found = [(d.code, d.message) for d in report.diagnostics if d.code.startswith("JL")]
    assert sorted(c for c, _ in found if "equal" in _ or "cannot move" in _) == ["JL03", "JL03"]
    assert not [m for c, m in found if c == "JL02" or "invert" in m or " > " in m]


# --- options move the boundary --------------------------------------------------------------

def _case(tmp_path: Path, options: str, body: str) -> Path:
    (tmp_path / "robokin.toml").write_text(options)
    path = tmp_path / "r.urdf"
    path.write_text(f'<?xml version="1.0"?>\n<robot name="r">\n{body}\n</robot>\n')
    return path


def _codes(path: Path, code: str) -> list[str]:
    return [d.code for d in check_paths([path], select=[code]).diagnostics]


_JOINT = ('<link name="a"/><link name="b"/><joint name="j" type="revolute"><parent link="a"/><child link="b"/>'
          '<axis xyz="{axis}"/><origin xyz="0 0 0" rpy="{roll} {pitch} 0"/>'
          '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>')


@pytest.mark.parametrize("tolerance,length,reported", [
    (0.01, "1.0099", False), (0.01, "1.0101", True), (0.01, "0.9901", False), (0.01, "0.9899", True),
    (1e-6, "1.0000009", False), (1e-6, "1.0000011", True),
])
def test_kn02_tolerance_option(tmp_path, tolerance, length, reported):
    path = _case(tmp_path, f"[check.options.KN02]\ntolerance = {tolerance!r}\n",
                 _JOINT.format(axis=f"0 0 {length}", roll="0", pitch="0"))
    assert _codes(path, "KN02") == (["KN02"] if reported else [])


@pytest.mark.parametrize("tolerance,offset,reported", [
    (0.01, 0.0099, True), (0.01, 0.0101, False), (1e-6, 0.9e-6, True), (1e-6, 1.1e-6, False),
])
def test_kn03_tolerance_option(tmp_path, tolerance, offset, reported):
    path = _case(tmp_path, f"[check.options.KN03]\ntolerance = {tolerance!r}\n",
                 _JOINT.format(axis="0 0 1", roll="0.3", pitch=repr(np.pi / 2 - offset)))  # roll 0.3: not rpy="0 pi/2 0"
    assert _codes(path, "KN03") == (["KN03"] if reported else [])


_BODY = ('<link name="b"><inertial><mass value="{mass}"/><inertia ixx="{ixx}" ixy="0" ixz="0" iyy="{iyy}" iyz="0" '
         'izz="{izz}"/></inertial>{collision}</link>')


@pytest.mark.parametrize("max_ratio,smallest,reported", [
    (100.0, 0.0101, False), (100.0, 0.0099, True), (1e9, 1.01e-9, False), (1e9, 0.99e-9, True),
])
def test_in04_max_ratio_option(tmp_path, max_ratio, smallest, reported):
    path = _case(tmp_path, f"[check.options.IN04]\nmax_ratio = {max_ratio!r}\n",
                 _BODY.format(mass="1", ixx="1", iyy="1", izz=repr(smallest), collision=""))
    assert _codes(path, "IN04") == (["IN04"] if reported else [])


@pytest.mark.parametrize("factor,ixx,reported", [
    (2.0, "0.0195", False), (2.0, "0.0205", True), (2.0, "0.00513", False), (2.0, "0.00487", True),
    (100.0, "0.99", False), (100.0, "1.01", True),
])
def test_in05_factor_option(tmp_path, factor, ixx, reported):
    # a 0.1 x 0.1 x 0.3 m box at 1.2 kg: ixx = iyy = 0.01, izz = 0.002 kg m^2
    body = _BODY.format(mass="1.2", ixx=ixx, iyy="0.01", izz="0.002",
                        collision='<collision><geometry><box size="0.1 0.1 0.3"/></geometry></collision>')
    ratio = float(ixx) / 0.01
    assert (max(ratio, 1 / ratio) >= factor) == reported  # the parameters straddle the factor
    path = _case(tmp_path, f"[check.options.IN05]\nfactor = {factor!r}\n", body)
    assert _codes(path, "IN05") == (["IN05"] if reported else [])


@pytest.mark.parametrize("extra,reported", [(0, False), (1, True)])
def test_xml03_size_option(tmp_path, extra, reported):
    """max_size_mb is in units of 10^6 bytes: a file of exactly the limit passes, one byte more fails."""
    (tmp_path / "robokin.toml").write_text("[check.options.XML03]\nmax_size_mb = 0.002\n")
    head, tail = '<?xml version="1.0"?>\n<robot name="r"><link name="a"/>', "</robot>\n"
    pad = 2000 + extra - len(head) - len(tail) - len("<!--") - len("-->")
    path = tmp_path / "r.urdf"
    path.write_text(head + "<!--" + "x" * pad + "-->" + tail)
    assert path.stat().st_size == 2000 + extra
    assert _codes(path, "XML03") == (["XML03"] if reported else [])
