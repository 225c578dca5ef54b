"""Namespace prefixes the writer must invent (for namespaces declared below the root) never clash
with the document's own: the written URDF stays well-formed and reads back equal."""

from __future__ import annotations

import dataclasses

import pytest
from lxml import etree

from robokin.io import robot_from_urdf_string, urdf_from_robot


@pytest.mark.parametrize("root_prefixes", [("ns1",), ("ns0",), ("ns0", "ns1", "ns2"), ("ns1", "ns3"), ("xml2",)])
def test_an_invented_prefix_does_not_clash_with_a_declared_one(root_prefixes):
    decls = "".join(f' xmlns:{p}="http://root.example/{p}"' for p in root_prefixes)
    uses = "".join(f' {p}:x="{i}"' for i, p in enumerate(root_prefixes))
    text = (f'<robot name="r"{decls}><link name="a"{uses}>'
            '<visual xmlns:q="http://inner.example/q" q:y="2" xmlns:z="http://inner.example/z" z:w="3">'
            '<geometry><box size="1 1 1"/></geometry></visual></link></robot>')
    robot = robot_from_urdf_string(text)
    written = urdf_from_robot(robot)
    root = etree.fromstring(written.encode())  # well-formed: no prefix declared twice
    declared = {p: uri for p, uri in root.nsmap.items() if p is not None}
    assert len(set(declared.values())) == len(declared)
    assert {f"http://root.example/{p}" for p in root_prefixes} | {"http://inner.example/q", "http://inner.example/z"} \
        == set(declared.values())
    for p in root_prefixes:  # the document's own prefixes keep their namespaces
        assert declared[p] == f"http://root.example/{p}"
    again = robot_from_urdf_string(written)
    # the invented declarations move to the root; everything else reads back equal, and stays put
    assert dataclasses.replace(again, namespaces=robot.namespaces) == robot
    assert urdf_from_robot(again) == written
    visual = root.find("link/visual")
    assert visual.get("{http://inner.example/q}y") == "2" and visual.get("{http://inner.example/z}w") == "3"
