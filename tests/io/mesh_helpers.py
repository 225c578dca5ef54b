"""Mesh files for the mesh tests: real formats written by trimesh, and hostile ones written here."""

from __future__ import annotations

import json
import zipfile
from pathlib import Path

import numpy as np
import trimesh

_CONTENT_TYPES = (
    '<?xml version="1.0" encoding="UTF-8"?><Types xmlns="http://schemas.openxmlformats.org/package/'
    '2006/content-types"><Default Extension="rels" ContentType="application/vnd.openxmlformats-'
    'package.relationships+xml"/><Default Extension="model" ContentType="application/vnd.ms-'
    'package.3dmanufacturing-3dmodel+xml"/></Types>')
_RELS = (
    '<?xml version="1.0" encoding="UTF-8"?><Relationships xmlns="http://schemas.openxmlformats.org/'
    'package/2006/relationships"><Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://'
    'schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/></Relationships>')
_HEAD = ('<?xml version="1.0" encoding="UTF-8"?><model unit="millimeter" xmlns="http://schemas.'
         'microsoft.com/3dmanufacturing/core/2015/02"><resources><object id="1" type="model"><mesh>'
         '<vertices><vertex x="0" y="0" z="0"/><vertex x="1" y="0" z="0"/><vertex x="0" y="1" z="0"/>'
         '<vertex x="0" y="0" z="1"/>')
_TAIL = ('</vertices><triangles><triangle v1="0" v2="2" v3="1"/><triangle v1="0" v2="1" v3="3"/>'
         '<triangle v1="0" v2="3" v3="2"/><triangle v1="1" v2="2" v3="3"/></triangles></mesh></object>'
         '</resources><build><item objectid="1"/></build></model>')


def box_mesh(extents=(0.1, 0.2, 0.3), center=(0.01, -0.02, 0.03)) -> trimesh.Trimesh:
    box = trimesh.creation.box(extents=extents)
    box.apply_translation(center)
    return box


def write_box(path: Path, extents=(0.1, 0.2, 0.3), center=(0.01, -0.02, 0.03)) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    box_mesh(extents, center).export(path)
    return path


def write_3mf(path: Path, filler_vertices: int = 0) -> Path:
    """A valid 3MF tetrahedron (unit edges along the axes); ``filler_vertices`` unused vertices
    make its model large, and compress about 400:1."""
    filler = b'<vertex x="5" y="5" z="5"/>' * 10_000
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("[Content_Types].xml", _CONTENT_TYPES)
        z.writestr("_rels/.rels", _RELS)
        with z.open("3D/3dmodel.model", "w", force_zip64=True) as f:
            f.write(_HEAD.encode())
            for _ in range(filler_vertices // 10_000):
                f.write(filler)
            f.write(_TAIL.encode())
    return path


def write_gltf(path: Path, buffer_uri: str) -> Path:
    """A glTF triangle whose one buffer lives at ``buffer_uri`` (written next to it if it is a
    plain file name that does not exist yet)."""
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float32)
    indices = np.array([0, 1, 2], dtype=np.uint16)
    blob = positions.tobytes() + indices.tobytes() + b"\0\0"
    target = path.parent / buffer_uri
    if "/" not in buffer_uri and not target.exists() and not target.is_symlink():
        target.write_bytes(blob)
    doc = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"uri": buffer_uri, "byteLength": len(blob)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
    }
    path.write_text(json.dumps(doc))
    return path
