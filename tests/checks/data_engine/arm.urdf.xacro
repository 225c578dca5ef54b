<?xml version="1.0"?>
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="prefix" value="bad"/>
  <xacro:macro name="seg" params="n">
    <link name="${prefix}_${n}"/>
  </xacro:macro>
  <link name="base"/>
  <xacro:seg n="1"/>
  <joint name="j1" type="fixed">
    <parent link="base"/>
    <child link="bad_1"/>
  </joint>
</robot>
