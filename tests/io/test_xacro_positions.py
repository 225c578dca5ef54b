"""Where each element of a xacro expansion came from (issue 17): file, line and column of the
start tag it was expanded from, through includes, macros, blocks and conditionals."""

from __future__ import annotations

from pathlib import Path

from robokin.io import load
from robokin.io.xacro_sandbox import expand_xacro_document

MAIN = """<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:include filename="parts/macros.xacro"/>
  <link name="base"/>
  <xacro:if value="true">
      <link name="kept"/>
  </xacro:if>
  <xacro:arm name="a">
    <origin xyz="0 0 1" rpy="0 0 0"/>
  </xacro:arm>
</robot>
"""
MACROS = """<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="arm" params="name *origin">
    <link name="${name}_link"/>
    <joint name="${name}_joint" type="fixed">
      <xacro:insert_block name="origin"/>
      <parent link="base"/>
         <child link="${name}_link"/>
    </joint>
  </xacro:macro>
</robot>
"""


def _files(tmp_path: Path) -> tuple[Path, Path]:
    (tmp_path / "parts").mkdir()
    main, macros = tmp_path / "main.urdf.xacro", tmp_path / "parts" / "macros.xacro"
    main.write_text(MAIN)
    macros.write_text(MACROS)
    return main, macros


def test_every_element_knows_its_source(tmp_path):
    main, macros = _files(tmp_path)
    x = expand_xacro_document(main)
    assert x.includes == (str(macros),)
    m, s = str(main), str(macros)
    assert list(x.origins) == [
        (m, 2, 1),            # <robot>
        (m, 4, 3),            # <link name="base">
        (m, 6, 7),            # <link name="kept">, out of its xacro:if
        (s, 4, 5),            # <link name="a_link">, from the macro body
        (s, 5, 5),            # <joint>, from the macro body
        (m, 9, 5),            # <origin>, the block given at the call
        (s, 7, 7),            # <parent>
        (s, 8, 10),           # <child>
    ]
    assert "robokin-source-position" not in x.text  # the stamps never reach the document


def test_the_model_maps_expanded_positions_to_the_sources(tmp_path):
    main, macros = _files(tmp_path)
    robot = load(main)
    positions = robot.metadata["source_positions"]
    joint = robot.joints[0]
    assert positions[(joint.span.line, joint.span.column)] == (str(macros), 5, 5)
    assert positions[(joint.origin.span.line, joint.origin.span.column)] == (str(main), 9, 5)
    assert robot.metadata["xacro_includes"] == (str(macros),)
