<?xml version="1.0"?>
<!--
  A 4-axis SCARA arm (RRPR), written with xacro macros to exercise robokin's sandboxed expansion.
  Dimensions are illustrative of a 0.6 m reach SCARA (link lengths 0.35 m + 0.25 m, 0.2 m quill
  stroke, as in common 600 mm class SCARAs); inertias are those of solid boxes and cylinders at the
  given masses, computed by the macros below.
  Arguments: prefix (link and joint name prefix), reach_scale (scales both arm lengths).
-->
<robot name="scara" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="prefix" default=""/>
  <xacro:arg name="reach_scale" default="1.0"/>
  <xacro:property name="p" value="$(arg prefix)"/>
  <xacro:property name="s" value="$(arg reach_scale)"/>
  <xacro:property name="l1" value="${0.35 * s}"/>
  <xacro:property name="l2" value="${0.25 * s}"/>

  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>
  <material name="orange"><color rgba="1 0.5 0 1"/></material>

  <!-- a solid box link of size x y z [m] and mass m [kg], centred at (cx, 0, cz) -->
  <xacro:macro name="box_link" params="name x y z m cx:=0 cz:=0 color:=orange">
    <link name="${p}${name}">
      <visual>
        <origin xyz="${cx} 0 ${cz}"/>
        <geometry><box size="${x} ${y} ${z}"/></geometry>
        <material name="${color}"/>
      </visual>
      <collision>
        <origin xyz="${cx} 0 ${cz}"/>
        <geometry><box size="${x} ${y} ${z}"/></geometry>
      </collision>
      <inertial>
        <origin xyz="${cx} 0 ${cz}"/>
        <mass value="${m}"/>
        <inertia ixx="${m * (y*y + z*z) / 12}" ixy="0" ixz="0"
                 iyy="${m * (x*x + z*z) / 12}" iyz="0" izz="${m * (x*x + y*y) / 12}"/>
      </inertial>
    </link>
  </xacro:macro>

  <!-- a solid cylinder link along z of radius r, length h [m] and mass m [kg], centred at cz -->
  <xacro:macro name="cylinder_link" params="name r h m cz:=0 color:=grey">
    <link name="${p}${name}">
      <visual>
        <origin xyz="0 0 ${cz}"/>
        <geometry><cylinder radius="${r}" length="${h}"/></geometry>
        <material name="${color}"/>
      </visual>
      <collision>
        <origin xyz="0 0 ${cz}"/>
        <geometry><cylinder radius="${r}" length="${h}"/></geometry>
      </collision>
      <inertial>
        <origin xyz="0 0 ${cz}"/>
        <mass value="${m}"/>
        <inertia ixx="${m * (3*r*r + h*h) / 12}" ixy="0" ixz="0"
                 iyy="${m * (3*r*r + h*h) / 12}" iyz="0" izz="${m * r * r / 2}"/>
      </inertial>
    </link>
  </xacro:macro>

  <xacro:cylinder_link name="base_link" r="0.1" h="0.4" m="8.0" cz="0.2"/>
  <xacro:box_link name="arm1" x="${l1}" y="0.08" z="0.06" m="3.0" cx="${l1 / 2}"/>
  <xacro:box_link name="arm2" x="${l2}" y="0.07" z="0.05" m="2.0" cx="${l2 / 2}"/>
  <xacro:cylinder_link name="quill" r="0.01" h="0.3" m="0.4" cz="0.15"/>
  <xacro:cylinder_link name="flange" r="0.03" h="0.02" m="0.2" cz="-0.01" color="orange"/>
  <link name="${p}tool0"/>

  <joint name="${p}shoulder" type="revolute">
    <parent link="${p}base_link"/><child link="${p}arm1"/>
    <origin xyz="0 0 0.43"/>
    <axis xyz="0 0 1"/>
    <limit lower="${radians(-132)}" upper="${radians(132)}" effort="50" velocity="${radians(420)}"/>
  </joint>
  <joint name="${p}elbow" type="revolute">
    <parent link="${p}arm1"/><child link="${p}arm2"/>
    <origin xyz="${l1} 0 0.06"/>
    <axis xyz="0 0 1"/>
    <limit lower="${radians(-150)}" upper="${radians(150)}" effort="30" velocity="${radians(720)}"/>
  </joint>
  <joint name="${p}quill_slide" type="prismatic">
    <parent link="${p}arm2"/><child link="${p}quill"/>
    <origin xyz="${l2} 0 -0.1"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.2" effort="150" velocity="1.1"/>
  </joint>
  <joint name="${p}quill_roll" type="revolute">
    <parent link="${p}quill"/><child link="${p}flange"/>
    <axis xyz="0 0 1"/>
    <limit lower="${-2 * pi}" upper="${2 * pi}" effort="5" velocity="${radians(2000)}"/>
  </joint>
  <joint name="${p}tool0_joint" type="fixed">
    <parent link="${p}flange"/><child link="${p}tool0"/>
    <origin xyz="0 0 -0.02"/>
  </joint>
</robot>
