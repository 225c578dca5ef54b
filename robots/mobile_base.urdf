<?xml version="1.0" encoding="utf-8"?>
<!--
  mobile_base: a made-up differential-drive base with a lifting mast and a pan-tilt camera head,
  written for robokin's tests. The base moves on the floor through a planar joint world -> base_link
  (axis 0 0 1: variables base_planar/x, base_planar/y, base_planar/theta). The two drive wheels are
  continuous joints, the mast a prismatic lift, the head two revolute joints; the caster, the
  laser scanner and the camera's optical frame (rpy (-pi/2, 0, -pi/2), as in ROS REP 103) are
  fixed. All dimensions are design choices of the size of a small indoor robot (0.6 m x 0.45 m,
  wheel radius 0.1 m); every inertia is that of the solid collision shape at the link's mass.
-->
<robot name="mobile_base">
  <material name="chassis_grey">
    <color rgba="0.4 0.4 0.42 1.0"/>
  </material>
  <material name="tyre_black">
    <color rgba="0.05 0.05 0.05 1.0"/>
  </material>
  <material name="mast_white">
    <color rgba="0.92 0.92 0.92 1.0"/>
  </material>

  <link name="world"/>

  <joint name="base_planar" type="planar">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="25"/>
      <inertia ixx="0.505208" ixy="0" ixz="0" iyy="0.833333" iyz="0" izz="1.17188"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry>
        <box size="0.6 0.45 0.2"/>
      </geometry>
      <material name="chassis_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry>
        <box size="0.6 0.45 0.2"/>
      </geometry>
    </collision>
  </link>

  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0.1 0.26 0.1" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="15.0" velocity="12.0"/>
  </joint>

  <link name="left_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00325" ixy="0" ixz="0" iyy="0.00325" iyz="0" izz="0.006"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.05"/>
      </geometry>
      <material name="tyre_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.05"/>
      </geometry>
    </collision>
  </link>

  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0.1 -0.26 0.1" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="15.0" velocity="12.0"/>
  </joint>

  <link name="right_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00325" ixy="0" ixz="0" iyy="0.00325" iyz="0" izz="0.006"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.05"/>
      </geometry>
      <material name="tyre_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.05"/>
      </geometry>
    </collision>
  </link>

  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster"/>
    <origin xyz="-0.22 0 0.05" rpy="0 0 0"/>
  </joint>

  <link name="caster">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0003"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
      <material name="tyre_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
  </link>

  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser"/>
    <origin xyz="0.27 0 0.33" rpy="0 0 0"/>
  </joint>

  <link name="laser"/>

  <joint name="mast_lift" type="prismatic">
    <parent link="base_link"/>
    <child link="mast"/>
    <origin xyz="-0.15 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.5" effort="200.0" velocity="0.1"/>
  </joint>

  <link name="mast">
    <inertial>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.0916" ixy="0" ixz="0" iyy="0.0916" iyz="0" izz="0.0032"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <geometry>
        <box size="0.08 0.08 0.6"/>
      </geometry>
      <material name="mast_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <geometry>
        <box size="0.08 0.08 0.6"/>
      </geometry>
    </collision>
  </link>

  <joint name="head_pan" type="revolute">
    <parent link="mast"/>
    <child link="head_pan_link"/>
    <origin xyz="0 0 0.6" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="5.0" velocity="2.0"/>
  </joint>

  <link name="head_pan_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00028" ixy="0" ixz="0" iyy="0.00028" iyz="0" izz="0.00032"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.06"/>
      </geometry>
      <material name="chassis_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="head_tilt" type="revolute">
    <parent link="head_pan_link"/>
    <child link="head_tilt_link"/>
    <origin xyz="0 0 0.085" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="1.2" effort="5.0" velocity="2.0"/>
  </joint>

  <link name="head_tilt_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00104167" ixy="0" ixz="0" iyy="0.000254167" iyz="0" izz="0.0010875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.06 0.15 0.05"/>
      </geometry>
      <material name="chassis_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.06 0.15 0.05"/>
      </geometry>
    </collision>
  </link>

  <joint name="camera_optical_joint" type="fixed">
    <parent link="head_tilt_link"/>
    <child link="camera_optical_frame"/>
    <origin xyz="0.03 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>

  <link name="camera_optical_frame"/>
</robot>
