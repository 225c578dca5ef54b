"""Bad tables: one clear ParseError each, with the row number (and line where known)."""

from __future__ import annotations

import math

import pytest

from robokin.errors import ParseError
from robokin.io.dh import read_dh_text

GOOD_ROW = "{type: revolute, a: 0, alpha: 0, d: 0, theta: 0}"


def _yaml(rows: list[str], head: str = "convention: standard\n") -> str:
    return head + "joints:\n" + "".join(f"  - {r}\n" for r in rows)


@pytest.mark.parametrize(("rows", "head", "words"), [
    ([GOOD_ROW, "{type: revolute, a: 0, alpha: 0, d: 0, theta: 0, colour: red}"], None, ["row 2", "'colour'"]),
    ([GOOD_ROW, GOOD_ROW, "{type: revolute, a: 0, alpha: 0, theta: 0}"], None, ["row 3", "missing 'd'"]),
    (["{type: revolute, a: 0, alpha: 90, d: 0, theta: 0}"], None, ["row 1", "alpha", "degrees"]),
    ([GOOD_ROW, "{type: revolute, a: 0, alpha: 0, d: 0, theta: 0, lower: -160, upper: 160}"], None,
     ["row 2", "lower", "degrees"]),
    (["{type: spherical, a: 0, alpha: 0, d: 0, theta: 0}"], None, ["row 1", "spherical"]),
    (["{type: revolute, a: x, alpha: 0, d: 0, theta: 0}"], None, ["row 1", "not a number"]),
    (["{type: revolute, a: 0, alpha: 0, d: 0, theta: 0, lower: 1, upper: -1}"], None, ["row 1", "lower"]),
    (["{type: revolute, a: 0, alpha: 0, d: 0, theta: 0, lower: 1}"], None, ["row 1", "without"]),
    (["{type: revolute, a: 0, alpha: 0, d: 0, theta: 0, mass: 0}"], None, ["row 1", "mass"]),
    (["{name: j, type: revolute, a: 0, alpha: 0, d: 0, theta: 0}", "{name: j, type: prismatic, a: 0, alpha: 0, d: 0, theta: 0}"],
     None, ["row 2", "'j'", "row 1"]),
])
def test_bad_rows(rows: list[str], head: str | None, words: list[str]) -> None:
    with pytest.raises(ParseError) as info:
        read_dh_text(_yaml(rows, head or "convention: standard\n"), "yaml", path="t.dh.yaml")
    for word in words:
        assert word in str(info.value)
    row = int(words[0].split()[1])
    assert info.value.line == 2 + row  # "convention", "joints:", then one line a row


def test_convention_is_required() -> None:
    with pytest.raises(ParseError, match="no DH convention"):
        read_dh_text(_yaml([GOOD_ROW], head=""), "yaml", path="t.dh.yaml")
    table = read_dh_text(_yaml([GOOD_ROW], head=""), "yaml", convention="modified")
    assert table.convention.value == "modified"
    with pytest.raises(ParseError, match="standard.*modified"):
        read_dh_text(_yaml([GOOD_ROW]), "yaml", convention="modified")


def test_unknown_top_level_key_and_bad_units() -> None:
    with pytest.raises(ParseError, match="'joint'"):
        read_dh_text("convention: standard\njoint: []\n", "yaml")
    with pytest.raises(ParseError, match="furlong"):
        read_dh_text("convention: standard\nunits: {length: furlong}\n" + "joints:\n  - " + GOOD_ROW, "yaml")


def test_units_mm_deg_and_pi_expressions() -> None:
    text = ("convention: standard\nunits: {length: mm, angle: deg}\nbase: {xyz: [0, 0, 100], rpy: [0, 0, 90]}\n"
            "joints:\n  - {type: revolute, a: 431.8, alpha: -90, d: 0, theta: 0, lower: -160, upper: 160, velocity: 180}\n"
            "  - {type: prismatic, a: 0, alpha: 0, d: 50, theta: 0, lower: 0, upper: 500, velocity: 100}\n")
    t = read_dh_text(text, "yaml")
    r1, r2 = t.rows
    assert r1.a == pytest.approx(0.4318) and r1.alpha == pytest.approx(-math.pi / 2)
    assert (r1.lower, r1.upper) == pytest.approx((-160 * math.pi / 180, 160 * math.pi / 180))
    assert r1.velocity == pytest.approx(math.pi)
    assert (r2.d, r2.lower, r2.upper, r2.velocity) == pytest.approx((0.05, 0.0, 0.5, 0.1))
    assert t.base[2, 3] == pytest.approx(0.1) and t.base[1, 0] == pytest.approx(1.0)
    t2 = read_dh_text("convention: modified\njoints:\n  - {type: r, a: 0, alpha: -pi/2, d: 0, theta: 2*pi/3}\n", "yaml")
    assert (t2.rows[0].alpha, t2.rows[0].theta) == pytest.approx((-math.pi / 2, 2 * math.pi / 3))


def test_csv_takes_convention_and_units_from_arguments() -> None:
    text = "# a comment\ntype,a,alpha,d,theta,lower,upper\nrevolute,0,90,0.3,0,-170,170\nprismatic,0.1,0,0,0,0,0.5\n"
    with pytest.raises(ParseError, match="no DH convention"):
        read_dh_text(text, "csv", path="t.dh.csv")
    with pytest.raises(ParseError) as info:
        read_dh_text(text, "csv", path="t.dh.csv", convention="standard")
    assert "row 1" in str(info.value) and "--units deg" in str(info.value) and info.value.line == 3
    t = read_dh_text(text, "csv", path="t.dh.csv", convention="standard", units="m,deg")
    assert t.rows[0].alpha == pytest.approx(math.pi / 2) and t.rows[1].type.value == "prismatic"
    bad = "type,a,alpha,d,theta,offset\nrevolute,0,0,0,0,1\n"
    with pytest.raises(ParseError, match="row 1.*'offset'"):
        read_dh_text(bad, "csv", path="t.dh.csv", convention="standard")


def test_toml_rows_get_line_numbers() -> None:
    text = ('convention = "standard"\n\n[[joints]]\ntype = "revolute"\na = 0\nalpha = 0\nd = 0\ntheta = 0\n\n'
            '[[joints]]\ntype = "revolute"\na = 0\nalpha = 0\nd = 0\n')
    with pytest.raises(ParseError) as info:
        read_dh_text(text, "toml", path="t.dh.toml")
    assert "row 2" in str(info.value) and "'theta'" in str(info.value) and info.value.line == 10


def test_invalid_yaml_is_a_parse_error_with_line() -> None:
    with pytest.raises(ParseError) as info:
        read_dh_text("convention: standard\njoints: [\n", "yaml", path="t.dh.yaml")
    assert info.value.line is not None
