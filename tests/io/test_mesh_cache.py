"""The mesh cache across runs: what hits, what misses, what is never trusted.

A spy on the worker counts the loads: a hit must not load, a changed file must load again, a
corrupt or foreign entry must be ignored (and replaced), never believed or executed.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from robokin.io import mesh_cache, meshes
from robokin.io.meshes import MeshInfo, mesh_info

from .mesh_helpers import write_box


@pytest.fixture
def loads(monkeypatch, tmp_path):
    """The cache in a fresh folder, an empty memo, and the list of paths the worker loaded."""
    monkeypatch.setenv("ROBOKIN_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("ROBOKIN_NO_CACHE", raising=False)
    seen: list[str] = []
    real_ask = meshes._worker_pool.ask

    def spy(real: str, *args):
        seen.append(real)
        return real_ask(real, *args)

    monkeypatch.setattr(meshes._worker_pool, "ask", spy)
    meshes.clear_memo()
    yield seen
    meshes.clear_memo()


def _entries(tmp_path):
    return sorted((tmp_path / "cache").rglob("*.json"))


def test_a_second_run_reads_the_cache_not_the_mesh(tmp_path, loads):
    path = write_box(tmp_path / "m" / "box.stl")
    first = mesh_info(path)
    assert isinstance(first, MeshInfo) and loads == [os.path.realpath(path)]
    meshes.clear_memo()  # a new run: only the disk remains
    assert mesh_info(path) == first and len(loads) == 1
    [entry] = _entries(tmp_path)
    data = json.loads(entry.read_text())  # plain JSON, never pickle
    assert data["path"] == os.path.realpath(path) and data["size"] == path.stat().st_size
    assert data["mtime_ns"] == path.stat().st_mtime_ns and data["format"] == mesh_cache.FORMAT


def test_the_key_is_the_resolved_path(tmp_path, loads):
    path = write_box(tmp_path / "m" / "box.stl")
    (tmp_path / "alias.stl").symlink_to(path)
    mesh_info(path)
    meshes.clear_memo()
    assert isinstance(mesh_info(tmp_path / "alias.stl"), MeshInfo) and len(loads) == 1


def test_a_changed_mesh_is_read_again(tmp_path, loads):
    path = write_box(tmp_path / "box.stl", extents=(0.1, 0.1, 0.1))
    st = path.stat()
    assert mesh_info(path).extents == pytest.approx((0.1, 0.1, 0.1))
    # same size, new content, a later mtime: reloaded
    write_box(path, extents=(0.2, 0.1, 0.1))
    assert path.stat().st_size == st.st_size
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns + 1))
    meshes.clear_memo()
    assert mesh_info(path).extents == pytest.approx((0.2, 0.1, 0.1)) and len(loads) == 2
    # the same mtime as the cached entry, another size: reloaded too
    import trimesh

    trimesh.creation.icosphere(subdivisions=1).export(path)
    assert path.stat().st_size != st.st_size
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns + 1))
    meshes.clear_memo()
    mesh_info(path)
    assert len(loads) == 3


@pytest.mark.parametrize("corrupt", [
    lambda d: "",                                                   # truncated to nothing
    lambda d: "{not json",
    lambda d: json.dumps({**d, "info": {**d["info"], "bounds": [[0, 0, 0]]}}),  # wrong shape
    lambda d: json.dumps({**d, "info": {**d["info"], "faces": "12"}}),
    lambda d: json.dumps({**d, "info": {**d["info"], "volume": None}}),  # inconsistent
    lambda d: json.dumps(d).replace("0.1", "NaN", 1),               # not finite
    lambda d: json.dumps({**d, "path": "/elsewhere/box.stl"}),      # another file's entry
    lambda d: json.dumps({**d, "format": 99}),
    lambda d: json.dumps({**d, "loader": "trimesh 0.0.1"}),
    lambda d: json.dumps({k: v for k, v in d.items() if k != "info"} | {"failure": {"kind": "os.system", "message": "x"}}),
    lambda d: json.dumps([d]),
    lambda d: "\x80\x04\x95pickle",                                  # a pickle is just bytes here
])
def test_a_corrupt_entry_is_ignored_and_replaced(tmp_path, loads, corrupt):
    path = write_box(tmp_path / "box.stl")
    good = mesh_info(path)
    [entry] = _entries(tmp_path)
    entry.write_text(corrupt(json.loads(entry.read_text())))
    meshes.clear_memo()
    assert mesh_info(path) == good and len(loads) == 2  # loaded again, same answer
    assert json.loads(entry.read_text())["info"]  # and the entry is sound again


def test_failures_that_repeat_are_cached_too(tmp_path, loads):
    path = tmp_path / "empty.stl"
    path.write_text("solid x\nendsolid x\n")
    first = mesh_info(path)
    meshes.clear_memo()
    assert mesh_info(path) == first and first.kind == "empty" and len(loads) == 1


@pytest.mark.parametrize("env", [{"ROBOKIN_NO_CACHE": "1"}, {"ROBOKIN_CACHE_DIR": ""}])
def test_the_cache_can_be_turned_off(tmp_path, loads, monkeypatch, env):
    for key, value in env.items():
        monkeypatch.setenv(key, value)
    path = write_box(tmp_path / "box.stl")
    mesh_info(path)
    meshes.clear_memo()
    mesh_info(path)
    assert len(loads) == 2 and _entries(tmp_path) == []


def test_the_default_folder_is_the_users_cache_folder(tmp_path, monkeypatch):
    monkeypatch.delenv("ROBOKIN_CACHE_DIR", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    if sys.platform.startswith("linux"):
        assert mesh_cache.cache_dir() == tmp_path / "xdg" / "robokin" / "meshes" / f"v{mesh_cache.FORMAT}"
    monkeypatch.setenv("ROBOKIN_CACHE_DIR", str(tmp_path / "mine"))
    assert mesh_cache.cache_dir() == tmp_path / "mine" / "meshes" / f"v{mesh_cache.FORMAT}"


def test_an_unwritable_cache_is_no_error(tmp_path, loads, monkeypatch):
    blocker = tmp_path / "cache"
    blocker.write_text("a file where the folder should be")
    path = write_box(tmp_path / "box.stl")
    assert isinstance(mesh_info(path), MeshInfo)
    assert not list(tmp_path.glob("cache/**/*.tmp"))


def test_writes_leave_no_temporary_files(tmp_path, loads):
    for i in range(5):
        mesh_info(write_box(tmp_path / f"b{i}.stl", extents=(0.1 + i / 10, 0.1, 0.1)))
    assert len(_entries(tmp_path)) == 5
    assert not [p for p in (tmp_path / "cache").rglob("*") if p.name.startswith(".entry.")]


def test_two_processes_share_the_cache(tmp_path):
    path = write_box(tmp_path / "box.stl")
    env = {**os.environ, "ROBOKIN_CACHE_DIR": str(tmp_path / "shared")}
    code = ("from robokin.io import meshes; import json;"
            "calls = []; ask = meshes._worker_pool.ask;"
            "meshes._worker_pool.ask = lambda p, *a: calls.append(p) or ask(p, *a);"
            f"info = meshes.mesh_info({str(path)!r}); print(json.dumps([len(calls), info.extents]))")
    runs = [json.loads(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                      env=env, timeout=120, check=True).stdout) for _ in range(2)]
    assert runs[0][0] == 1 and runs[1][0] == 0  # the second run loaded nothing
    assert runs[0][1] == pytest.approx(runs[1][1])
