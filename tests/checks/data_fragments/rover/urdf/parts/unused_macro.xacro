<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- A macro no file calls yet: nothing to check until one does. -->
  <xacro:macro name="bumper" params="parent">
    <link name="bumper"/>
    <joint name="bumper_joint" type="fixed"><parent link="${parent}"/><child link="bumper"/></joint>
  </xacro:macro>
</robot>
