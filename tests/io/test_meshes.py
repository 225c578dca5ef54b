"""Mesh loading: the numbers against trimesh's own primitives and closed forms, and every way a
hostile mesh tried to hang or exhaust robokin, each turned into a MeshFailure.

The hostile cases measure the main process's peak memory and the time in a wrapper process
(``tests/measure_helpers.py``); the thresholds are generous guards against hangs and floods.
"""

from __future__ import annotations

import os
import re
import time

import numpy as np
import pytest

from robokin.io import meshes
from robokin.io.meshes import MeshFailure, MeshInfo, mesh_info

from ..measure_helpers import baseline_mb, run_measured
from .mesh_helpers import box_mesh, write_3mf, write_box, write_gltf


@pytest.fixture(autouse=True)
def _fresh(monkeypatch, tmp_path):
    monkeypatch.setenv("ROBOKIN_CACHE_DIR", str(tmp_path / "cache"))
    meshes.clear_memo()
    yield
    meshes.clear_memo()


@pytest.mark.parametrize("ext", ["stl", "obj", "ply", "off", "glb"])
def test_bounds_volume_and_inertia_of_a_box(tmp_path, ext):
    extents, center = (0.1, 0.2, 0.3), (0.01, -0.02, 0.03)
    info = mesh_info(write_box(tmp_path / f"box.{ext}", extents, center))
    assert isinstance(info, MeshInfo), info
    np.testing.assert_allclose(info.bounds, [np.subtract(center, np.divide(extents, 2)),
                                             np.add(center, np.divide(extents, 2))], atol=1e-6)
    np.testing.assert_allclose(info.extents, extents, rtol=1e-6)
    assert info.watertight and info.faces == 12
    x, y, z = extents
    assert info.volume == pytest.approx(x * y * z, rel=1e-5)
    mass = x * y * z  # density 1
    closed_form = mass / 12 * np.diag([y * y + z * z, x * x + z * z, x * x + y * y])
    np.testing.assert_allclose(info.inertia, closed_form, rtol=1e-4, atol=1e-12)
    np.testing.assert_allclose(info.center_mass, center, atol=1e-6)


def test_an_open_surface_has_bounds_but_no_volume(tmp_path):
    box = box_mesh()
    box.update_faces(np.arange(len(box.faces)) != 0)  # one triangle missing: not closed
    box.export(tmp_path / "open.stl")
    info = mesh_info(tmp_path / "open.stl")
    assert isinstance(info, MeshInfo) and not info.watertight
    assert info.volume is None and info.inertia is None and info.faces == 11


def test_a_3mf_is_read_through_the_worker(tmp_path):
    info = mesh_info(write_3mf(tmp_path / "tet.3mf"))
    assert isinstance(info, MeshInfo), info
    np.testing.assert_allclose(info.extents, (1, 1, 1))  # millimetre units, as written


@pytest.mark.parametrize("make, kind, reason", [
    (lambda d: os.mkfifo(d / "pipe.stl"), "not-regular", "not a regular file (a FIFO)"),
    (lambda d: (d / "pipe.stl").symlink_to("/dev/zero"), "not-regular", "(a device)"),
    (lambda d: (d / "pipe.stl").mkdir(), "not-regular", "(a folder)"),
    (lambda d: (d / "pipe.stl").symlink_to(d / "nowhere.stl"), "missing", "no such file"),
    (lambda d: (d / "pipe.stl").symlink_to("pipe.stl"), "missing", "cannot be read"),
    (lambda d: (d / "pipe.stl").write_text("solid x\nendsolid x\n"), "empty", "no triangles"),
    (lambda d: (d / "pipe.off").write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n"), "unreadable", "ValueError"),
    (lambda d: (d / "pipe.mesh").write_text("ogre"), "unsupported", ".mesh"),
])
def test_what_is_not_a_mesh_is_a_failure_not_a_hang(tmp_path, make, kind, reason):
    make(tmp_path)
    path = next(tmp_path.glob("pipe.*"))
    start = time.perf_counter()
    info = mesh_info(path)
    assert isinstance(info, MeshFailure), info
    assert info.kind == kind and reason in info.reason, info
    assert time.perf_counter() - start < 60


def test_the_size_cap_is_checked_before_loading(tmp_path, monkeypatch):
    path = write_box(tmp_path / "box.stl")
    monkeypatch.setattr(meshes, "MAX_MESH_BYTES", path.stat().st_size - 1)
    info = mesh_info(path)
    assert isinstance(info, MeshFailure) and info.kind == "too-large"


@pytest.mark.parametrize("uri, why", [
    ("pipe.bin", "not a regular file"),         # the glTF: its buffer is a FIFO
    # trimesh's resolver refuses these itself; the worker's hook would refuse them next
    ("/etc/hostname", "escapes resolver root|outside the mesh's folder"),
    ("../outside.bin", "escapes resolver root|outside the mesh's folder"),
    ("zero.bin", "escapes resolver root|not a regular file"),  # a symlink to a device
])
def test_a_gltf_reads_only_regular_files_next_to_it(tmp_path, uri, why):
    folder = tmp_path / "meshes"
    folder.mkdir()
    (tmp_path / "outside.bin").write_bytes(b"\0" * 64)
    os.mkfifo(folder / "pipe.bin")
    (folder / "zero.bin").symlink_to("/dev/zero")
    start = time.perf_counter()
    info = mesh_info(write_gltf(folder / "tri.gltf", uri))
    assert isinstance(info, MeshFailure) and info.kind == "unreadable", info
    assert re.search(why, info.reason), info.reason
    assert time.perf_counter() - start < 60
    assert isinstance(mesh_info(write_gltf(folder / "ok.gltf", "ok.bin")), MeshInfo)  # the same, sane


def test_a_zip_bomb_is_refused_from_its_directory(tmp_path, monkeypatch):
    meshes.shutdown()  # a worker with the cap below
    monkeypatch.setattr(meshes, "MAX_UNZIPPED_BYTES", 8 << 20)
    try:
        bomb = write_3mf(tmp_path / "bomb.3mf", filler_vertices=600_000)  # ~16 MB inside
        assert bomb.stat().st_size < 1 << 20
        info = mesh_info(bomb)
        assert isinstance(info, MeshFailure) and info.kind == "too-large", info
        assert "decompresses to 15 MiB, more than 8 MiB" in info.reason
    finally:
        meshes.shutdown()


def test_a_slow_mesh_times_out_and_the_next_one_loads(tmp_path, monkeypatch):
    small = write_box(tmp_path / "small.stl")
    assert isinstance(mesh_info(small), MeshInfo)  # the worker is up
    big = tmp_path / "big.obj"
    rng = np.random.default_rng(0)
    v = rng.random((400_000, 3))
    with big.open("w") as fh:
        fh.writelines(f"v {a:.6f} {b:.6f} {c:.6f}\n" for a, b, c in v)
        fh.writelines(f"f {i} {i + 1} {i + 2}\n" for i in range(1, 399_998))
    monkeypatch.setattr(meshes, "LOAD_TIMEOUT_S", 0.05)
    info = mesh_info(big)
    assert isinstance(info, MeshFailure) and info.kind == "timeout", info
    monkeypatch.setattr(meshes, "LOAD_TIMEOUT_S", 30.0)
    meshes.clear_memo()
    assert isinstance(mesh_info(write_box(tmp_path / "again.stl")), MeshInfo)


@pytest.fixture(scope="module")
def base_mb() -> float:
    return baseline_mb()


def test_a_3mf_that_expands_past_the_memory_limit_stays_in_the_worker(tmp_path, base_mb):
    # ~270 MB of XML in a 0.7 MB file: under the decompression cap, over a 700 MiB worker
    bomb = write_3mf(tmp_path / "bomb.3mf", filler_vertices=10_000_000)
    body = f"""
from robokin.io import meshes
meshes.WORKER_MEMORY_MB = 700
info = meshes.mesh_info({str(bomb)!r})
outcome["result"] = [type(info).__name__, getattr(info, "kind", None), getattr(info, "reason", None)]
meshes.shutdown()
"""
    m = run_measured(body, env={"ROBOKIN_NO_CACHE": "1"})
    assert m.error is None, m.error
    assert m.result[:2] == ["MeshFailure", "memory"], m.result
    assert m.self_mb < base_mb + 64, (m.self_mb, base_mb)
    assert m.children_mb < 760
    assert m.seconds < 120


_HOOK_PROBE = r"""
import json, os, socket, subprocess, sys
import importlib.util
spec = importlib.util.spec_from_file_location("w", {worker!r})
w = importlib.util.module_from_spec(spec); spec.loader.exec_module(w)
state = {{"folder": {folder!r}, "mesh": {mesh!r}, "max_bytes": 1000}}
w._install_audit_hook(state)
results = {{}}
def attempt(name, fn):
    try:
        fn(); results[name] = "allowed"
    except RuntimeError as e:
        results[name] = str(e)
    except OSError:
        results[name] = "allowed"
attempt("mesh", lambda: open({mesh!r}, "rb").close())
attempt("beside", lambda: open({beside!r}, "rb").close())
attempt("outside", lambda: open({outside!r}, "rb"))
attempt("fifo", lambda: open({fifo!r}, "rb"))
attempt("big", lambda: open({big!r}, "rb"))
attempt("write", lambda: open({folder!r} + "/new.bin", "wb"))
attempt("socket", lambda: socket.socket())
attempt("process", lambda: subprocess.run(["true"]))
attempt("system", lambda: os.system("true"))
print(json.dumps(results))
"""


def test_the_mesh_workers_hook_refuses_what_a_loader_should_not_do(tmp_path):
    import json
    import subprocess
    import sys

    folder = tmp_path / "meshes"
    folder.mkdir()
    mesh = write_box(folder / "box.stl")
    (folder / "beside.bin").write_bytes(b"\0" * 10)
    (folder / "big.bin").write_bytes(b"\0" * 2000)
    (tmp_path / "outside.bin").write_bytes(b"\0")
    os.mkfifo(folder / "pipe.bin")
    code = _HOOK_PROBE.format(worker=str(meshes._WORKER), folder=str(folder), mesh=str(mesh),
                              beside=str(folder / "beside.bin"), outside=str(tmp_path / "outside.bin"),
                              fifo=str(folder / "pipe.bin"), big=str(folder / "big.bin"))
    out = subprocess.run([sys.executable, "-I", "-c", code], capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0, out.stderr
    results = json.loads(out.stdout)
    assert results.pop("mesh") == "allowed" and results.pop("beside") == "allowed"
    for name, verdict in results.items():
        assert verdict.startswith("mesh worker:"), (name, verdict)
    assert "outside the mesh's folder" in results["outside"]
    assert "not a regular file" in results["fifo"] and "size cap" in results["big"]
