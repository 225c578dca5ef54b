"""Meshes as a run-wide attack (issue 22, items 7 and 16).

7. A mesh swapped for a broken one of the same size with its modification time set back kept the
   cached "ok". The cache is now keyed on the status-change time, the inode and the device too.
16. Three 2 KB COLLADA instancing bombs took 119 s and 1.8 GB: each mesh was limited, the run
   was not. Now the run has a budget (meshes, bytes, seconds), and a COLLADA scene that instances
   more than MAX_INSTANCES copies of geometry is refused before the loader builds it.
"""

from __future__ import annotations

import os
import shutil
import time

import numpy as np
import pytest

from robokin.io import meshes
from robokin.io.meshes import MeshFailure, MeshInfo, mesh_info

from ..measure_helpers import baseline_mb, run_measured
from .mesh_helpers import write_box


@pytest.fixture
def cache(monkeypatch, tmp_path):
    monkeypatch.setenv("ROBOKIN_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("ROBOKIN_NO_CACHE", raising=False)
    meshes.clear_memo()
    yield
    meshes.clear_memo()


def _broken_like(path):
    """Overwrite ``path`` in place with garbage of the same size, then set its times back."""
    st = path.stat()
    path.write_bytes(b"solid x\n" + b"\x00" * (st.st_size - 8))
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))
    assert path.stat().st_size == st.st_size and path.stat().st_mtime_ns == st.st_mtime_ns


def test_a_mesh_swapped_in_place_with_its_mtime_set_back_is_read_again(tmp_path, cache):
    path = write_box(tmp_path / "m" / "box.stl")
    assert isinstance(mesh_info(path), MeshInfo)
    time.sleep(0.01)  # a later ctime
    _broken_like(path)
    meshes.clear_memo()  # a new run: only the cache on disk remains
    info = mesh_info(path)
    assert isinstance(info, MeshFailure), info  # was the cached box


def test_a_mesh_replaced_by_another_file_with_the_same_stamp_is_read_again(tmp_path, cache):
    path = write_box(tmp_path / "m" / "box.stl")
    assert isinstance(mesh_info(path), MeshInfo)
    other = tmp_path / "other.stl"
    shutil.copyfile(path, other)
    _broken_like(other)
    st = path.stat()
    os.utime(other, ns=(st.st_atime_ns, st.st_mtime_ns))
    os.replace(other, path)  # what `mv` or an archive does: another inode
    meshes.clear_memo()
    assert isinstance(mesh_info(path), MeshFailure)


def _bomb(depth: int = 7, fan: int = 10) -> str:
    """A COLLADA file of ~2.5 KB whose nodes each instance the one before ``fan`` times."""
    nodes = ['<node id="n0"><instance_geometry url="#g"/></node>']
    for d in range(1, depth):
        nodes.append(f'<node id="n{d}">' + f'<instance_node url="#n{d - 1}"/>' * fan + "</node>")
    return ('<?xml version="1.0"?>\n<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" '
            'version="1.4.1"><library_geometries><geometry id="g"><mesh><source id="p">'
            '<float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array><technique_common>'
            '<accessor source="#pa" count="3" stride="3"><param name="X" type="float"/>'
            '<param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common>'
            '</source><vertices id="v"><input semantic="POSITION" source="#p"/></vertices>'
            '<triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p>'
            f'</triangles></mesh></geometry></library_geometries><library_nodes>{"".join(nodes)}'
            '</library_nodes><library_visual_scenes><visual_scene id="s"><node id="top">'
            f'<instance_node url="#n{depth - 1}"/></node></visual_scene></library_visual_scenes>'
            '<scene><instance_visual_scene url="#s"/></scene></COLLADA>')


def _bomb_robot(folder, files: list[str]):
    links = "".join(f'<link name="l{i}"><collision><geometry><mesh filename="{f}"/></geometry></collision>'
                    '<inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/>'
                    '</inertial></link>' for i, f in enumerate(files))
    joints = "".join(f'<joint name="j{i}" type="fixed"><parent link="l{i}"/><child link="l{i + 1}"/></joint>'
                     for i in range(len(files) - 1))
    path = folder / "bombs.urdf"
    path.write_text(f'<robot name="b">{links}{joints}</robot>')
    return path


@pytest.mark.parametrize("variant", ["fan10", "cycle", "wide"])
def test_collada_instancing_bombs_cost_the_run_little(tmp_path, variant):
    base = baseline_mb()
    names = []
    for i in range(3):
        text = _bomb()
        if variant == "cycle":  # a node that instances itself through another
            text = text.replace('<node id="n0"><instance_geometry url="#g"/>',
                                '<node id="n0"><instance_geometry url="#g"/><instance_node url="#n2"/>')
        elif variant == "wide":  # one level, 200,000 copies
            text = _bomb(depth=2, fan=200_000)
        (tmp_path / f"bomb{i}.dae").write_text(text)
        names.append(f"bomb{i}.dae")
    robot = _bomb_robot(tmp_path, names)
    m = run_measured(f"""
from robokin.checks import check_paths
report = check_paths([{str(robot)!r}], select=["AS04"])
outcome["result"] = [d.message for d in report.diagnostics]
""", env={"ROBOKIN_NO_CACHE": "1"}, timeout_s=200)
    assert m.error is None, m.error
    assert m.seconds < 30, m  # was 119 s
    assert m.children_mb < 1500 and m.self_mb < base + 150, m  # was 1.8 GB
    assert len(m.result) == 3 and all("more than 100,000 copies of geometry" in r for r in m.result), m.result


def test_a_modest_collada_scene_still_loads(tmp_path, cache):
    (tmp_path / "ok.dae").write_text(_bomb(depth=3, fan=10))  # 100 copies of one triangle
    info = mesh_info(tmp_path / "ok.dae")
    assert isinstance(info, MeshInfo) and info.faces >= 1, info


def _slow_obj(path, n=400_000):
    rng = np.random.default_rng(0)
    v = rng.random((n, 3))
    with path.open("w") as fh:
        fh.writelines(f"v {a:.6f} {b:.6f} {c:.6f}\n" for a, b, c in v)
        fh.writelines(f"f {i} {i + 1} {i + 2}\n" for i in range(1, n - 2))
    return path


def test_the_run_has_a_time_budget(tmp_path, cache, monkeypatch):
    small = write_box(tmp_path / "small.stl")
    assert isinstance(mesh_info(small), MeshInfo)  # the worker is up, the box is cached
    slow = [_slow_obj(tmp_path / f"slow{i}.obj") for i in range(3)]
    monkeypatch.setattr(meshes, "RUN_MAX_SECONDS", 1.0)
    meshes.new_run()
    start = time.monotonic()
    answers = [mesh_info(p) for p in slow]
    assert time.monotonic() - start < 10  # three meshes, one budget (was 3 x LOAD_TIMEOUT_S)
    assert [getattr(a, "kind", None) for a in answers] == ["budget"] * 3, answers
    assert "ran out on this one" in answers[0].reason and "already" in answers[1].reason
    assert isinstance(mesh_info(small), MeshInfo)  # what is known costs nothing
    meshes.shutdown()


def test_the_run_has_a_count_and_a_byte_budget(tmp_path, cache, monkeypatch):
    boxes = [write_box(tmp_path / f"b{i}.stl", extents=(0.1 + i, 0.2, 0.3)) for i in range(4)]
    monkeypatch.setattr(meshes, "RUN_MAX_MESHES", 2)
    meshes.new_run()
    kinds = [type(mesh_info(b)).__name__ for b in boxes[:3]]
    assert kinds == ["MeshInfo", "MeshInfo", "MeshFailure"]
    assert "loaded 2 meshes already" in mesh_info(boxes[2]).reason
    meshes.new_run()  # the next run has its budget again, and the cache answers the first two
    assert isinstance(mesh_info(boxes[2]), MeshInfo)
    monkeypatch.setattr(meshes, "RUN_MAX_BYTES", boxes[3].stat().st_size - 1)
    meshes.new_run()
    info = mesh_info(boxes[3])
    assert info.kind == "budget" and "MiB together" in info.reason
