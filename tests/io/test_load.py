"""robokin.io.load: dispatch by extension, clear errors for the rest."""

from __future__ import annotations

import sys
import types
from pathlib import Path

import pytest

import robokin.io
from robokin.errors import ParseError
from robokin.io import load
from robokin.io.problems import ParseProblem
from robokin.model import Robot

DATA = Path(__file__).parent / "data"
URDF_TEXT = (DATA / "everything.urdf").read_text()


def test_urdf_and_xml(tmp_path):
    for name in ("r.urdf", "r.URDF", "r.xml"):
        f = tmp_path / name
        f.write_text(URDF_TEXT)
        robot = load(f)
        assert robot.name == "everything" and robot.source == str(f)


def test_problems_are_passed_on(tmp_path):
    f = tmp_path / "bad.urdf"
    f.write_text('<robot name="r"><link name="a"><inertial><mass value="1_000"/></inertial></link></robot>')
    problems: list[ParseProblem] = []
    robot = load(f, problems=problems)
    assert robot.links[0].inertial.mass is None and [p.kind for p in problems] == ["number"]
    with pytest.raises(ParseError, match="digit separators"):
        load(f)


def test_missing_file():
    with pytest.raises(ParseError) as info:
        load("/no/such/robot.urdf")
    assert str(info.value) == "/no/such/robot.urdf: no such file"


def test_unknown_extension_lists_the_accepted(tmp_path):
    f = tmp_path / "robot.sdf"
    f.write_text("<sdf/>")
    with pytest.raises(ParseError) as info:
        load(f)
    for ext in (".urdf", ".xml", ".xacro", ".urdf.xacro", ".dh.yaml", ".dh.yml", ".dh.toml", ".dh.csv"):
        assert ext in info.value.reason


def test_directory_is_refused(tmp_path):
    with pytest.raises(ParseError, match="directory"):
        load(tmp_path)


@pytest.fixture
def fake_xacro(monkeypatch):
    """A stand-in for the sandbox module (written by another helper), recording its calls."""
    calls = []
    module = types.ModuleType("robokin.io.xacro_sandbox")

    def expand_xacro_document(path, args, package_paths, allow_eval=False):
        calls.append((path, args, list(package_paths), allow_eval))
        text = '<robot name="expanded" xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="a"/></robot>'
        return types.SimpleNamespace(text=text, origins=(), includes=())

    module.expand_xacro_document = expand_xacro_document
    monkeypatch.setitem(sys.modules, "robokin.io.xacro_sandbox", module)
    monkeypatch.setattr(robokin.io, "xacro_sandbox", module, raising=False)
    return calls


@pytest.mark.parametrize("name", ["arm.xacro", "arm.urdf.xacro"])
def test_xacro_goes_through_the_sandbox(tmp_path, fake_xacro, name):
    f = tmp_path / name
    f.write_text("<robot/>")
    robot = load(f, package_paths=[tmp_path], xacro_args={"prefix": "l_"}, allow_eval=True)
    assert robot.name == "expanded" and robot.source_format == "xacro" and robot.source == str(f)
    assert fake_xacro == [(str(f), {"prefix": "l_"}, [str(tmp_path)], True)]


@pytest.mark.parametrize("name", ["arm.dh.yaml", "arm.dh.yml", "arm.dh.toml", "arm.dh.csv"])
def test_dh_tables_go_to_load_dh(tmp_path, monkeypatch, name):
    module = types.ModuleType("robokin.io.dh")
    seen = []
    module.load_dh = lambda path: seen.append(path) or Robot(name="dh", source_format="dh")
    monkeypatch.setitem(sys.modules, "robokin.io.dh", module)
    monkeypatch.setattr(robokin.io, "dh", module, raising=False)
    f = tmp_path / name
    f.write_text("joints: []")
    assert load(f).name == "dh" and seen == [str(f)]


def test_public_api():
    assert set(robokin.io.__all__) >= {"load", "read_urdf", "robot_from_urdf_string", "urdf_from_robot",
                                      "write_urdf", "atomic_write_text", "ParseProblem"}
