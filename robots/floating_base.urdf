<?xml version="1.0" encoding="utf-8"?>
<!--
  floating_base: a made-up quadcopter with a 2-DOF arm slung below it, written for robokin's tests.
  The body is free in space through a floating joint world -> body (variables body_float/x, /y, /z,
  /roll, /pitch, /yaw). The four rotors are continuous joints, alternately spinning about +z and
  -z; the arm hangs from an origin turned upside down (rpy (pi, 0, 0)) and carries a fixed tip
  frame; an IMU frame is fixed to the body. All dimensions are design choices of a 0.5 m-class
  drone; every inertia is that of the solid collision shape at the link's mass.
-->
<robot name="floating_base">
  <material name="carbon">
    <color rgba="0.15 0.15 0.15 1.0"/>
  </material>
  <material name="prop_red">
    <color rgba="0.8 0.1 0.1 1.0"/>
  </material>
  <material name="arm_yellow">
    <color rgba="0.95 0.8 0.1 1.0"/>
  </material>

  <link name="world"/>

  <joint name="body_float" type="floating">
    <parent link="world"/>
    <child link="body"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.01205" ixy="0" ixz="0" iyy="0.01205" iyz="0" izz="0.0225"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.3 0.3 0.08"/>
      </geometry>
      <material name="carbon"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.3 0.3 0.08"/>
      </geometry>
    </collision>
  </link>

  <joint name="imu_joint" type="fixed">
    <parent link="body"/>
    <child link="imu_link"/>
    <origin xyz="0.02 -0.01 0.01" rpy="0 0 1.5707963267948966"/>
  </joint>

  <link name="imu_link"/>

  <joint name="rotor_front_left_joint" type="continuous">
    <parent link="body"/>
    <child link="rotor_front_left"/>
    <origin xyz="0.18 0.18 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0.5" velocity="1000.0"/>
  </joint>

  <link name="rotor_front_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="5.01667e-05" ixy="0" ixz="0" iyy="5.01667e-05" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.01"/>
      </geometry>
      <material name="prop_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.01"/>
      </geometry>
    </collision>
  </link>

  <joint name="rotor_front_right_joint" type="continuous">
    <parent link="body"/>
    <child link="rotor_front_right"/>
    <origin xyz="0.18 -0.18 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.5" velocity="1000.0"/>
  </joint>

  <link name="rotor_front_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="5.01667e-05" ixy="0" ixz="0" iyy="5.01667e-05" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.01"/>
      </geometry>
      <material name="prop_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.01"/>
      </geometry>
    </collision>
  </link>

  <joint name="rotor_rear_left_joint" type="continuous">
    <parent link="body"/>
    <child link="rotor_rear_left"/>
    <origin xyz="-0.18 0.18 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.5" velocity="1000.0"/>
  </joint>

  <link name="rotor_rear_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="5.01667e-05" ixy="0" ixz="0" iyy="5.01667e-05" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.01"/>
      </geometry>
      <material name="prop_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.01"/>
      </geometry>
    </collision>
  </link>

  <joint name="rotor_rear_right_joint" type="continuous">
    <parent link="body"/>
    <child link="rotor_rear_right"/>
    <origin xyz="-0.18 -0.18 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0.5" velocity="1000.0"/>
  </joint>

  <link name="rotor_rear_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="5.01667e-05" ixy="0" ixz="0" iyy="5.01667e-05" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.01"/>
      </geometry>
      <material name="prop_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.01"/>
      </geometry>
    </collision>
  </link>

  <!-- the arm hangs below the body: its origin is turned upside down -->
  <joint name="arm_yaw" type="revolute">
    <parent link="body"/>
    <child link="arm_base"/>
    <origin xyz="0 0 -0.04" rpy="3.141592653589793 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="2.0" velocity="3.0"/>
  </joint>

  <link name="arm_base">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.58333e-05" ixy="0" ixz="0" iyy="3.58333e-05" iyz="0" izz="4.5e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.04"/>
      </geometry>
      <material name="arm_yellow"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.04"/>
      </geometry>
    </collision>
  </link>

  <joint name="arm_pitch" type="revolute">
    <parent link="arm_base"/>
    <child link="arm_link"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="2.0" velocity="3.0"/>
  </joint>

  <link name="arm_link">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.0007925" ixy="0" ixz="0" iyy="0.0007925" iyz="0" izz="2.25e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry>
        <box size="0.03 0.03 0.25"/>
      </geometry>
      <material name="arm_yellow"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry>
        <box size="0.03 0.03 0.25"/>
      </geometry>
    </collision>
  </link>

  <joint name="arm_tip_joint" type="fixed">
    <parent link="arm_link"/>
    <child link="arm_tip"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
  </joint>

  <link name="arm_tip"/>
</robot>
