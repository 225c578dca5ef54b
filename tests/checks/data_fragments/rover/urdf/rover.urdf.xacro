<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="rover">
  <xacro:include filename="parts/materials.urdf.xacro"/>
  <xacro:include filename="parts/base.xacro"/>
  <xacro:include filename="parts/mast.xacro"/>
  <xacro:include filename="parts/wheel_macro.urdf.xacro"/>
  <xacro:wheel prefix="left" y="0.2"/>
  <xacro:wheel prefix="right" y="-0.2"/>
</robot>
