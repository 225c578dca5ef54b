"""``package://`` fan-out (issue 22, item 17): a description chooses how many package lookups a
run makes. 20,000 distinct names (2.2 MB) took 70 s and 3,000 names next to 3,000 package folders
88 s, since every name searched every root and every ancestor afresh. Now each root and each
ancestor's children are read once a run, every answer (a miss too) is kept, and at most
MAX_PACKAGES distinct names are looked up.
"""

from __future__ import annotations

import os

import pytest

from robokin.io import packages
from robokin.io.packages import MAX_PACKAGES, find_package, resolve_uri

from ..measure_helpers import baseline_mb, run_measured


@pytest.fixture(autouse=True)
def _fresh(monkeypatch):
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    packages.clear_cache()
    yield
    packages.clear_cache()


@pytest.fixture
def listings(monkeypatch):
    """How many times a folder is listed (os.scandir)."""
    calls: list[str] = []
    real = os.scandir

    def counting(path="."):
        calls.append(os.fspath(path))
        return real(path)

    monkeypatch.setattr(packages.os, "scandir", counting)
    return calls


def _workspace(root, n: int):
    for i in range(n):
        d = root / "ws" / f"f{i}"
        d.mkdir(parents=True)
        (d / "package.xml").write_text(f"<package><name>real{i}</name></package>")
    return root / "ws"


def test_many_missing_names_list_each_folder_once(tmp_path, listings):
    ws = _workspace(tmp_path, 300)
    start = ws / "robot.urdf"
    for i in range(300):
        assert find_package(f"missing{i}", start, [ws]) is None
    assert len(listings) <= 2 * len(set(listings)), len(listings)  # each folder about once
    assert len(set(listings)) < 300 + 20  # the workspace's folders and the ancestors
    before = len(listings)
    for i in range(300):  # a miss is kept for the run: asking again lists nothing
        assert find_package(f"missing{i}", start, [ws]) is None
    assert len(listings) == before
    assert find_package("real7", start, [ws]) == ws / "f7"  # a hit is still found, from the index
    assert find_package("real8", start) == ws / "f8"  # and by the upward search (the siblings)
    assert len(listings) == before  # both from what was read already


def test_the_index_gives_what_the_search_gave(tmp_path):
    """Breadth first, the shallowest match wins, a folder name counts below a root, no packages
    inside packages, ignored and hidden folders skipped (as tests/io/test_packages.py, at once)."""
    root = tmp_path / "root"
    (root / "a" / "deep" / "x").mkdir(parents=True)
    (root / "b" / "x").mkdir(parents=True)
    (root / "pkg").mkdir()
    (root / "pkg" / "package.xml").write_text("<package><name>outer</name></package>")
    (root / "pkg" / "inner").mkdir()
    (root / "pkg" / "inner" / "package.xml").write_text("<package><name>inner</name></package>")
    (root / "ign" / "y").mkdir(parents=True)
    (root / "ign" / "COLCON_IGNORE").write_text("")
    (root / ".hidden" / "z").mkdir(parents=True)
    assert find_package("x", None, [root]) == root / "b" / "x"  # depth 2 before depth 3
    assert find_package("outer", None, [root]) == find_package("pkg", None, [root]) == root / "pkg"
    assert find_package("inner", None, [root]) is None
    assert find_package("y", None, [root]) is None and find_package("z", None, [root]) is None


def test_distinct_names_past_the_cap_are_not_searched(tmp_path, monkeypatch):
    monkeypatch.setattr(packages, "MAX_PACKAGES", 5)
    for i in range(5):
        r = resolve_uri(f"package://p{i}/m.stl", tmp_path)
        assert r.problem_kind == "not-found" and "not found" in r.problem
    r = resolve_uri("package://p99/m.stl", tmp_path)
    assert r.problem_kind == "not-found" and "not searched" in r.problem and "5 distinct" in r.problem
    assert "not found" in resolve_uri("package://p3/other.stl", tmp_path).problem  # a known name still is
    packages.clear_cache()  # a new run
    assert "not found" in resolve_uri("package://p99/m.stl", tmp_path).problem


def _fan_urdf(path, names):
    links = "".join(f'<link name="l{i}"><visual><geometry><mesh filename="package://{n}/m.stl"/></geometry>'
                    "</visual></link>\n" for i, n in enumerate(names))
    joints = "".join(f'<joint name="j{i}" type="fixed"><parent link="l0"/><child link="l{i}"/></joint>\n'
                     for i in range(1, len(names)))
    path.write_text(f'<robot name="p">{links}{joints}</robot>')
    return path


@pytest.mark.parametrize("case", ["20000-names", "3000x3000"])
def test_package_fanout_ends_quickly(tmp_path, case):
    base = baseline_mb()
    if case == "20000-names":
        (tmp_path / "p").mkdir()
        path = _fan_urdf(tmp_path / "p" / "fan.urdf", [f"pkg{i}" for i in range(20_000)])
        assert path.stat().st_size > 2_000_000
    else:
        ws = _workspace(tmp_path, 3000)
        path = _fan_urdf(ws / "fan.urdf", [f"missing{i}" for i in range(3000)])
    m = run_measured(f"""
from robokin.checks import check_paths
report = check_paths([{str(path)!r}], select=["AS02"])
messages = [d.message for d in report.diagnostics]
outcome["result"] = [len(messages), sum("not searched" in x for x in messages)]
""", timeout_s=200)
    assert m.error is None, m.error
    assert m.seconds < 30, m  # was 70 s and 88 s (the machine)
    assert m.self_mb < base + 400, (m.self_mb, base)
    count, not_searched = m.result
    if case == "20000-names":
        assert count == 20_000 and not_searched == 20_000 - MAX_PACKAGES, m.result
    else:
        assert count == 3000 and not_searched == 3000 - MAX_PACKAGES, m.result
