<?xml version="1.0" encoding="utf-8"?>
<!--
  planar3r: the planar 3-DOF (RRR) arm of the lecture "Introduction to Robotics", lecture 3
  (S. Li, J. Zhang, University of Hamburg, 2021), slide "Example: a planar 3 DOF manipulator".
  Its modified (Craig) DH table is

      i   alpha_{i-1}   a_{i-1}   d_i   theta_i
      1   0             0         0     theta_1
      2   0             l1        0     theta_2
      3   0             l2        0     theta_3

  with the lengths chosen here as l1 = 0.5 m, l2 = 0.4 m and a tool of 0.1 m along x_3, so that
  T_base_tool = [C123 -S123 0 l1*C1 + l2*C12 + 0.1*C123; S123 C123 0 l1*S1 + l2*S12 + 0.1*S123; 0 0 1 0].
  Joint limits (+-170 deg, +-150 deg, +-170 deg), efforts and velocities are illustrative.
  Masses are those of light aluminium links; every inertia is that of the solid collision shape.
-->
<robot name="planar3r">
  <material name="grey">
    <color rgba="0.6 0.6 0.6 1.0"/>
  </material>
  <material name="orange">
    <color rgba="1.0 0.5 0.1 1.0"/>
  </material>
  <material name="black">
    <color rgba="0.1 0.1 0.1 1.0"/>
  </material>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.08" length="0.1"/>
      </geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.08" length="0.1"/>
      </geometry>
    </collision>
  </link>

  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" effort="40.0" velocity="2.0"/>
  </joint>

  <link name="link1">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.000866667" ixy="0" ixz="0" iyy="0.0419333" iyz="0" izz="0.0422667"/>
    </inertial>
    <visual>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.5 0.06 0.04"/>
      </geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.5 0.06 0.04"/>
      </geometry>
    </collision>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.618" upper="2.618" effort="25.0" velocity="2.5"/>
  </joint>

  <link name="link2">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.000478333" ixy="0" ixz="0" iyy="0.0188533" iyz="0" izz="0.0189583"/>
    </inertial>
    <visual>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.4 0.05 0.04"/>
      </geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.4 0.05 0.04"/>
      </geometry>
    </collision>
  </link>

  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" effort="10.0" velocity="3.0"/>
  </joint>

  <link name="link3">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000106667" ixy="0" ixz="0" iyy="0.000386667" iyz="0" izz="0.000386667"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.04 0.04"/>
      </geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.04 0.04"/>
      </geometry>
    </collision>
  </link>

  <!-- the tool centre point, 0.1 m along x_3 -->
  <joint name="tool_joint" type="fixed">
    <parent link="link3"/>
    <child link="tool"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
  </joint>

  <link name="tool"/>
</robot>
