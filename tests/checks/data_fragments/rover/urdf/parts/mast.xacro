<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="rover_mast">
  <!-- Its parent, base_link, is defined in base.xacro: linted alone this file has no root. -->
  <link name="link_mast">
    <inertial>
      <mass value="1.5"/>
      <inertia ixx="0.02" ixy="0.05" ixz="0" iyy="0.02" iyz="0" izz="0.001"/>  <!-- finding: IN02 -->
    </inertial>
  </link>
  <joint name="joint_mast" type="fixed">
    <parent link="base_link"/>
    <child link="link_mast"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
  </joint>
</robot>
