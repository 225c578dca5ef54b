"""Fuzzing the goal-file, batch and DH readers (issue 22): random nesting, types, sizes and aliases
give an answer or a clear RobokinError naming the file, never another exception."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import robokin
from robokin.cli._fk_batch import read_configurations
from robokin.cli._ik_targets import read_targets
from robokin.errors import RobokinError
from robokin.ik.goal_file import read_goal_file
from robokin.io.dh import read_dh_table

ROBOTS = Path(__file__).resolve().parents[2] / "robots"
CR = robokin.load(ROBOTS / "panda.urdf").compiled
FUZZ = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture,
                                                                        HealthCheck.too_slow])

_keys = st.sampled_from(["goals", "type", "link", "xyz", "rpy", "quat", "quat_wxyz", "matrix", "base", "weight",
                         "tol_pos", "tol_rot", "reference", "units", "joints", "convention", "a", "alpha", "d",
                         "theta", "lower", "upper", "name", "tool", "<<", "x", "y"])
_scalars = st.one_of(st.none(), st.booleans(), st.integers(), st.integers(-10**500, 10**500),
                     st.floats(), st.sampled_from(["pose", "position", "joint_centre", "orientation", "look_at",
                                                   "minimal_displacement", "panda_link8", "revolute", "prismatic",
                                                   "standard", "deg", "-pi/2", "2*pi", "nan", "1e999", ""]),
                     st.text(max_size=12))
_values = st.recursive(_scalars, lambda inner: st.one_of(st.lists(inner, max_size=5),
                                                         st.dictionaries(_keys, inner, max_size=6)), max_leaves=30)


def _goal_like() -> st.SearchStrategy:
    """Mostly well-formed goal files with wrong pieces, so that the checks past the first are reached."""
    goal = st.fixed_dictionaries({"type": st.sampled_from(["pose", "position", "orientation", "direction",
                                                           "look_at", "minimal_displacement", "joint_centre",
                                                           "manipulability"])},
                                 optional={k: _values for k in ("link", "xyz", "rpy", "quat", "quat_xyzw",
                                                                 "quat_wxyz", "matrix", "axis", "direction",
                                                                 "target", "base", "weight", "tol_pos", "tol_rot",
                                                                 "reference")})
    return st.one_of(_values, st.fixed_dictionaries({"goals": st.lists(st.one_of(goal, _values), max_size=4)},
                                                    optional={"units": _values}))


def _yaml_text(draw, value) -> str:  # type: ignore[no-untyped-def]
    """The value as YAML, sometimes with an anchor and an alias spliced in, or cut short."""
    try:
        text = yaml.safe_dump(value, default_flow_style=draw(st.booleans()))
    except (yaml.YAMLError, OverflowError, ValueError):
        text = "x: 1\n"
    trick = draw(st.sampled_from(["none", "alias", "cut", "merge", "dup", "tag", "deep"]))
    if trick == "alias":
        text = "a: &a [1, 2]\n" + text.replace("null", "*a", 1)
    elif trick == "cut":
        text = text[: draw(st.integers(0, max(len(text) - 1, 0)))]
    elif trick == "merge":
        text = "<<: {goals: []}\n" + text
    elif trick == "dup":
        text = text + text
    elif trick == "tag":
        text = text.replace("null", "!!python/name:os.system", 1)
    elif trick == "deep":
        text = "goals: " + "[" * draw(st.integers(1, 2000)) + "\n"
    return text


@st.composite
def goal_files(draw) -> str:  # type: ignore[no-untyped-def]
    return _yaml_text(draw, draw(_goal_like()))


@FUZZ
@given(goal_files(), st.booleans())
def test_goal_files_give_goals_or_a_clear_error(tmp_path: Path, text: str, deg: bool) -> None:
    path = tmp_path / "g.goals.yaml"
    path.write_text(text)
    try:
        result = read_goal_file(path, cr=CR, deg=deg)
    except RobokinError as exc:
        assert str(path) in str(exc) and "\n" not in str(exc) and len(str(exc)) < 2000
        return
    assert result.goals and all(isinstance(n, str) for n in result.notes)


@st.composite
def dh_files(draw) -> tuple[str, str]:  # type: ignore[no-untyped-def]
    row = st.fixed_dictionaries({}, optional={k: _values for k in ("type", "a", "alpha", "d", "theta", "lower",
                                                                    "upper", "name", "mass")})
    table = st.fixed_dictionaries({"convention": st.one_of(st.just("standard"), _values),
                                   "joints": st.one_of(st.lists(st.one_of(row, _values), max_size=4), _values)},
                                  optional={"units": _values, "base": _values, "tool": _values, "name": _values})
    value = draw(st.one_of(table, _values))
    kind = draw(st.sampled_from(["yaml", "toml", "csv"]))
    if kind == "yaml":
        return "t.dh.yaml", _yaml_text(draw, value)
    if kind == "toml":
        return "t.dh.toml", draw(toml_texts())
    cells = draw(st.lists(st.lists(st.text(max_size=8), max_size=6), max_size=5))
    return "t.dh.csv", "\n".join(",".join(c) for c in [["type", "a", "alpha", "d", "theta"], *cells])


_toml_keys = st.sampled_from(["convention", "units", "joints", "a", "alpha", "d", "theta", "type", "lower", "x",
                              '"q.t"', "a.b", "base.xyz"])
_toml_values = st.recursive(
    st.one_of(st.sampled_from(['"standard"', '"revolute"', '"deg"', "'-pi/2'", "1.5", "-3", "1e999", "nan", "inf",
                               "true", "1979-05-27", '"""a.b\n.c"""', "9" * 400]),
              st.integers().map(str)),
    lambda inner: st.one_of(st.lists(inner, max_size=4).map(lambda v: "[" + ", ".join(v) + "]"),
                            st.lists(st.tuples(_toml_keys, inner), max_size=3).map(
                                lambda kv: "{" + ", ".join(f"{k} = {v}" for k, v in kv) + "}")),
    max_leaves=12)


@st.composite
def toml_texts(draw) -> str:  # type: ignore[no-untyped-def]
    """TOML-like text: key = value lines, [[joints]] and [table] headers, deep brackets, long dotted keys."""
    lines = ['convention = "standard"'] if draw(st.booleans()) else []
    for _ in range(draw(st.integers(0, 8))):
        kind = draw(st.sampled_from(["pair", "pair", "rows", "table", "deep", "dotted"]))
        if kind == "pair":
            lines.append(f"{draw(_toml_keys)} = {draw(_toml_values)}")
        elif kind == "rows":
            lines.append("[[joints]]")
        elif kind == "table":
            lines.append(f"[{draw(_toml_keys)}]")
        elif kind == "deep":
            n = draw(st.integers(1, 3000))
            lines.append("x = " + "[" * n + "]" * draw(st.sampled_from([n, 0])))
        else:
            lines.append("k" + ".k" * draw(st.integers(1, 5000)) + " = 1")
    return "\n".join(lines) + "\n"


@FUZZ
@given(dh_files())
def test_dh_tables_give_a_robot_or_a_clear_error(tmp_path: Path, case: tuple[str, str]) -> None:
    name, text = case
    path = tmp_path / name
    path.write_text(text)
    try:
        robot = robokin.load(path) if not name.endswith(".csv") else None
        if robot is None:
            read_dh_table(path, convention="standard")
        else:
            robot.fk(np.zeros(robot.dof))
    except RobokinError as exc:
        assert "\n" not in str(exc) and len(str(exc)) < 2000
    from robokin.checks import check

    assert all(d.code != "RK00" for d in check(path)), [d.message for d in check(path)]


@st.composite
def batch_files(draw) -> tuple[str, bytes]:  # type: ignore[no-untyped-def]
    kind = draw(st.sampled_from(["csv", "jsonl", "npy"]))
    numbers = st.one_of(st.floats(), st.integers(-10**30, 10**30), st.just(1e308))
    if kind == "csv":
        header = draw(st.one_of(st.none(), st.lists(st.sampled_from(["x", "y", "z", "roll", "pitch", "yaw", "qx",
                                                                     "qy", "qz", "qw", "m00", "m33", "rx", ""]),
                                                    max_size=8)))
        cells = st.one_of(numbers.map(repr), st.text(max_size=6))
        rows = draw(st.lists(st.lists(cells, max_size=8), max_size=6))
        text = "\n".join(",".join(r) for r in ([header] if header is not None else []) + rows)
        return "t.csv", text.encode("utf-8", "surrogatepass")
    if kind == "jsonl":
        lines = draw(st.lists(st.one_of(_values, st.lists(numbers, max_size=17),
                                        st.fixed_dictionaries({}, optional={"xyz": _values, "rpy": _values,
                                                                            "quat_wxyz": _values,
                                                                            "matrix": _values})), max_size=5))
        return "t.jsonl", "\n".join(json.dumps(v, default=str) for v in lines).encode()
    shape = draw(st.lists(st.integers(0, 17), max_size=3))
    dtype = draw(st.sampled_from(["<f8", ">f4", "<i2", "|b1", "<U3", "<c16"]))
    import io

    buffer = io.BytesIO()
    np.save(buffer, np.zeros(shape, dtype=dtype))
    data = buffer.getvalue()
    cut = draw(st.sampled_from([None, 0, 10, len(data) - 1]))
    return "t.npy", data if cut is None else data[:cut]


@FUZZ
@given(batch_files(), st.booleans())
def test_batch_files_give_rows_or_a_clear_error(tmp_path: Path, case: tuple[str, bytes], deg: bool) -> None:
    name, data = case
    path = tmp_path / name
    path.write_bytes(data)
    for read in (lambda: read_targets(path, deg), lambda: read_configurations(path, CR, deg) if name != "t.jsonl"
                 else None):
        try:
            read()
        except RobokinError as exc:
            assert "\n" not in str(exc) and len(str(exc)) < 2000
