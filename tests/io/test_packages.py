"""Package search (--package-path, upward, ROS_PACKAGE_PATH) and URI resolution."""

from __future__ import annotations

from pathlib import Path

import pytest

from robokin.io import packages
from robokin.io.packages import find_package, package_xml_name, resolve_uri


@pytest.fixture(autouse=True)
def _fresh_cache(monkeypatch):
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    packages.clear_cache()
    yield
    packages.clear_cache()


def _pkg(folder: Path, name: str | None = None) -> Path:
    """Make ``folder`` (with parents); with ``name``, give it a package.xml naming it so."""
    folder.mkdir(parents=True, exist_ok=True)
    if name is not None:
        (folder / "package.xml").write_text(
            f'<?xml version="1.0"?>\n<package format="3"><name> {name} </name>'
            "<version>1.0.0</version></package>\n")
    return folder


# -- package.xml -----------------------------------------------------------------------------

def test_package_xml_name_reads_the_name_element(tmp_path):
    assert package_xml_name(_pkg(tmp_path / "x", "real_name")) == "real_name"


def test_package_xml_name_is_none_without_a_package_root(tmp_path):
    (tmp_path / "package.xml").write_text("<robot><name>foo</name></robot>")
    assert package_xml_name(tmp_path) is None
    (tmp_path / "package.xml").write_text("<package><name>foo</name")  # malformed
    packages.clear_cache()
    assert package_xml_name(tmp_path) is None
    assert package_xml_name(tmp_path / "missing") is None


def test_package_xml_entities_are_not_resolved(tmp_path):
    secret = tmp_path / "secret.txt"
    secret.write_text("leaked")
    (tmp_path / "package.xml").write_text(
        f'<?xml version="1.0"?><!DOCTYPE package [<!ENTITY s SYSTEM "file://{secret}">]>'
        "<package><name>&s;</name></package>")
    assert package_xml_name(tmp_path) != "leaked"
    assert find_package("leaked", None, [tmp_path]) is None


# -- below a --package-path root ---------------------------------------------------------------

def test_found_by_package_xml_name_below_a_root(tmp_path):
    pkg = _pkg(tmp_path / "ws" / "src" / "folder_name", "mypkg")
    assert find_package("mypkg", None, [tmp_path / "ws"]) == pkg
    assert find_package("folder_name", None, [tmp_path / "ws"]) == pkg  # its folder name too


def test_found_by_folder_name_below_a_root(tmp_path):
    pkg = _pkg(tmp_path / "a" / "meshpkg")
    assert find_package("meshpkg", None, [str(tmp_path)]) == pkg


def test_the_root_itself_can_be_the_package(tmp_path):
    root = _pkg(tmp_path / "root_dir", "rootpkg")
    assert find_package("rootpkg", None, [root]) == root
    assert find_package("root_dir", None, [root]) == root


def test_depth_is_limited(tmp_path):
    shallow = _pkg(tmp_path / "r1" / "a" / "b" / "c" / "shallow")  # 4 levels below r1
    _pkg(tmp_path / "r2" / "a" / "b" / "c" / "d" / "deep")  # 5 levels below r2
    assert find_package("shallow", None, [tmp_path / "r1"]) == shallow
    assert find_package("deep", None, [tmp_path / "r2"]) is None


def test_hidden_and_ignored_folders_are_skipped(tmp_path):
    _pkg(tmp_path / ".cache" / "hidden_pkg", "hidden_pkg")
    _pkg(tmp_path / "ignored" / "skipped_pkg", "skipped_pkg")
    (tmp_path / "ignored" / "COLCON_IGNORE").write_text("")
    assert find_package("hidden_pkg", None, [tmp_path]) is None
    assert find_package("skipped_pkg", None, [tmp_path]) is None


def test_no_packages_inside_packages(tmp_path):
    _pkg(tmp_path / "outer", "outer")
    _pkg(tmp_path / "outer" / "nested", "nested")
    assert find_package("nested", None, [tmp_path]) is None
    assert find_package("outer", None, [tmp_path]) == tmp_path / "outer"


def test_breadth_first_shallowest_match_wins(tmp_path):
    _pkg(tmp_path / "a" / "b" / "dup")
    near = _pkg(tmp_path / "z" / "dup")
    assert find_package("dup", None, [tmp_path]) == near


def test_invalid_names_are_never_found(tmp_path):
    _pkg(tmp_path / "x")
    for name in ("", ".", "..", "x/y", "../x"):
        assert find_package(name, tmp_path, [tmp_path]) is None


# -- upward search and ROS_PACKAGE_PATH --------------------------------------------------------

def test_upward_search_finds_the_enclosing_package(tmp_path):
    pkg = _pkg(tmp_path / "ws" / "src" / "robot_description", "robot_pkg")
    urdf = pkg / "urdf" / "xacro"
    urdf.mkdir(parents=True)
    assert find_package("robot_pkg", urdf / "robot.urdf.xacro", ()) == pkg
    assert find_package("robot_description", urdf, ()) == pkg


def test_upward_search_finds_siblings_of_ancestors(tmp_path):
    here = _pkg(tmp_path / "ws" / "src" / "a_pkg", "a_pkg") / "urdf"
    here.mkdir()
    sibling = _pkg(tmp_path / "ws" / "src" / "b_dir", "b_pkg")
    assert find_package("b_pkg", here, ()) == sibling
    # but not grandchildren of an ancestor
    _pkg(tmp_path / "ws" / "src" / "b_dir" / "deeper", "deep_pkg")
    assert find_package("deep_pkg", tmp_path / "ws" / "src" / "a_pkg", ()) is None


def test_upward_search_needs_a_package_xml(tmp_path):
    # issue 7: a folder that only has the name is no package when searching upward ...
    start = _pkg(tmp_path / "home" / "proj" / "urdf")
    _pkg(tmp_path / "home" / "secrets")
    _pkg(tmp_path / "secrets2")
    assert find_package("secrets", start, ()) is None
    assert find_package("secrets2", start, ()) is None
    assert find_package("proj", start, ()) is None  # an ancestor by name alone, too
    # ... a package.xml makes it one, by its <name> or in a folder of that name ...
    _pkg(tmp_path / "home" / "secrets", "other_name")
    packages.clear_cache()
    assert find_package("secrets", start, ()) == tmp_path / "home" / "secrets"
    assert find_package("other_name", start, ()) == tmp_path / "home" / "secrets"
    # ... and below a --package-path root the contract's rule holds: the name is enough
    assert find_package("secrets2", start, [tmp_path]) == tmp_path / "secrets2"


def test_package_paths_take_precedence_over_the_upward_search(tmp_path):
    here = _pkg(tmp_path / "ws" / "dup", "dup")
    explicit = _pkg(tmp_path / "elsewhere" / "dup")
    assert find_package("dup", here, [tmp_path / "elsewhere"]) == explicit
    assert find_package("dup", here, ()) == here


def test_ros_package_path_is_searched_last(tmp_path, monkeypatch):
    ros = _pkg(tmp_path / "opt" / "share" / "ros_only_dir", "ros_only")
    start = _pkg(tmp_path / "home" / "proj")
    assert find_package("ros_only", start, ()) is None
    monkeypatch.setenv("ROS_PACKAGE_PATH", f"{tmp_path / 'nowhere'}:{tmp_path / 'opt'}")
    assert find_package("ros_only", start, ()) == ros
    # an explicit list replaces the environment variable
    assert find_package("ros_only", start, (), ros_paths=[]) is None
    # the upward search comes before ROS_PACKAGE_PATH
    local = _pkg(tmp_path / "home" / "ros_only_dir", "ros_only")
    packages.clear_cache()
    assert find_package("ros_only", start, ()) == local


def test_lookups_are_cached_until_cleared(tmp_path):
    pkg = _pkg(tmp_path / "cached_pkg")
    assert find_package("cached_pkg", None, [tmp_path]) == pkg
    pkg.rmdir()
    assert find_package("cached_pkg", None, [tmp_path]) == pkg
    packages.clear_cache()
    assert find_package("cached_pkg", None, [tmp_path]) is None


# -- resolve_uri ---------------------------------------------------------------------------------

def test_package_uri_resolves_inside_the_package(tmp_path):
    pkg = _pkg(tmp_path / "src" / "desc_dir", "desc")
    r = resolve_uri("package://desc/meshes/base.stl", tmp_path / "robots", [tmp_path / "src"])
    assert (r.kind, r.path, r.problem, r.package, r.ok) == (
        "package", pkg / "meshes" / "base.stl", None, "desc", True)


def test_package_uri_of_a_missing_package_is_not_found(tmp_path):
    r = resolve_uri("package://ghost/meshes/base.stl", tmp_path)
    assert r.kind == "package" and r.path is None and not r.ok
    assert r.problem_kind == "not-found"
    assert "package 'ghost' not found" in r.problem


@pytest.mark.parametrize("uri, why", [
    ("package:/x/mesh.stl", "expected package://NAME/PATH"),
    ("package:", "expected package://NAME/PATH"),
    ("package://", "no package name"),
    ("package:///x/mesh.stl", "no package name"),
    ("package://bad name/x.stl", "invalid package name"),
    ("package://pkg/../../etc/passwd", "leaves the package"),
])
def test_malformed_package_uris_are_distinguished_from_missing_packages(tmp_path, uri, why):
    _pkg(tmp_path / "pkg")
    r = resolve_uri(uri, tmp_path, [tmp_path])
    assert r.kind == "package" and r.path is None
    assert r.problem_kind == "malformed"
    assert r.problem.startswith("malformed package:// URI") and why in r.problem


@pytest.mark.parametrize("uri", ["http://example.com/a.stl", "https://x/y.dae", "ftp://h/f"])
def test_remote_uris_are_not_fetched(tmp_path, uri):
    r = resolve_uri(uri, tmp_path)
    assert (r.kind, r.path, r.problem_kind) == ("remote", None, "remote")
    assert "remote URIs are not fetched" in r.problem


def test_unknown_schemes_are_unsupported(tmp_path):
    r = resolve_uri("model://gazebo_model/mesh.dae", tmp_path)
    assert (r.kind, r.path, r.problem_kind) == ("unsupported", None, "unsupported")
    assert "'model'" in r.problem


@pytest.mark.parametrize("uri, expected", [
    ("file:///abs/mesh.stl", "/abs/mesh.stl"),
    ("file://localhost/abs/mesh.stl", "/abs/mesh.stl"),
    ("file:///with%20space/m.stl", "/with space/m.stl"),
    ("/plain/abs.stl", "/plain/abs.stl"),
])
def test_file_uris_and_absolute_paths(tmp_path, uri, expected):
    r = resolve_uri(uri, tmp_path)
    assert (r.kind, r.path, r.problem) == ("file", Path(expected), None)


def test_file_uri_with_a_remote_host_is_malformed(tmp_path):
    r = resolve_uri("file://server/share/m.stl", tmp_path)
    assert r.path is None and r.problem_kind == "malformed" and "'server'" in r.problem


@pytest.mark.parametrize("uri, rel", [("meshes/a.stl", "meshes/a.stl"),
                                      ("./meshes/../a.stl", "a.stl"),
                                      ("file:meshes/b.stl", "meshes/b.stl")])
def test_relative_paths_resolve_against_the_base_folder(tmp_path, uri, rel):
    r = resolve_uri(uri, tmp_path / "robots")
    assert (r.kind, r.path, r.problem) == ("relative", tmp_path / "robots" / rel, None)


def test_empty_filename_is_malformed(tmp_path):
    r = resolve_uri("  ", tmp_path)
    assert r.path is None and r.problem_kind == "malformed"
