<?xml version="1.0" encoding="utf-8"?>
<!--
  gripper_arm: a small made-up robot written for robokin's tests; it exercises every joint kind
  a fixed-base arm can have:
  - continuous: "turntable" (no position limits);
  - revolute about a non axis-aligned axis (0, 0.6, 0.8) with an origin of non-trivial rpy: "shoulder";
  - prismatic: "telescope" (the forearm slides out of the upper arm), and the fingers;
  - a negative axis: "wrist" turns about -x;
  - mimic: "finger_right_joint" follows "finger_left_joint" with multiplier -1 (the fingers close
    symmetrically), and "camera_tilt" follows "shoulder" with multiplier -0.5 and offset 0.2 rad
    (a levelling linkage that keeps the camera roughly on the work);
  - fixed: the palm on a canted mount (rpy (0.3, 1.2, 0.2)), the tool centre point "tcp", and the camera's
    optical frame "camera_optical_frame" (x right, y down, z forward: rpy (-pi/2, 0, -pi/2)).
  Every number here is a design choice, not a product's data. Masses are light aluminium and
  plastic parts; every inertia is that of the solid collision shape at the link's mass.
  The mimic joints' limits contain the images of their source joints' ranges.
-->
<robot name="gripper_arm">
  <material name="steel">
    <color rgba="0.55 0.57 0.6 1.0"/>
  </material>
  <material name="blue">
    <color rgba="0.15 0.35 0.8 1.0"/>
  </material>
  <material name="rubber">
    <color rgba="0.1 0.1 0.1 1.0"/>
  </material>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry>
        <box size="0.3 0.3 0.05"/>
      </geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry>
        <box size="0.3 0.3 0.05"/>
      </geometry>
    </collision>
  </link>

  <joint name="turntable" type="continuous">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="20.0" velocity="3.0"/>
    <dynamics damping="0.1" friction="0.05"/>
  </joint>

  <link name="turret">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0030875" ixy="0" ixz="0" iyy="0.0030875" iyz="0" izz="0.003675"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.07" length="0.1"/>
      </geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.07" length="0.1"/>
      </geometry>
    </collision>
  </link>

  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="upper_arm"/>
    <origin xyz="0.02 0 0.12" rpy="0.1 -0.25 0.4"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-1.2" upper="1.2" effort="30.0" velocity="1.5"/>
  </joint>

  <link name="upper_arm">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.000416667" ixy="0" ixz="0" iyy="0.00770833" iyz="0" izz="0.00770833"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.3 0.05 0.05"/>
      </geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.3 0.05 0.05"/>
      </geometry>
    </collision>
  </link>

  <joint name="telescope" type="prismatic">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0" upper="0.15" effort="50.0" velocity="0.2"/>
  </joint>

  <link name="forearm">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00016" ixy="0" ixz="0" iyy="0.00208" iyz="0" izz="0.00208"/>
    </inertial>
    <visual>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.04 0.04"/>
      </geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.04 0.04"/>
      </geometry>
    </collision>
  </link>

  <joint name="wrist" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_link"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-3.0" upper="3.0" effort="5.0" velocity="3.0"/>
  </joint>

  <link name="wrist_link">
    <inertial>
      <origin xyz="0.03 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001575" ixy="0" ixz="0" iyy="0.0001575" iyz="0" izz="0.000135"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.03" length="0.06"/>
      </geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.03" length="0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="palm_mount" type="fixed">
    <parent link="wrist_link"/>
    <child link="palm"/>
    <origin xyz="0.06 0 0" rpy="0.3 1.2 0.2"/>
  </joint>

  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.000227083" ixy="0" ixz="0" iyy="0.000152083" iyz="0" izz="0.000341667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry>
        <box size="0.08 0.1 0.03"/>
      </geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry>
        <box size="0.08 0.1 0.03"/>
      </geometry>
    </collision>
  </link>

  <joint name="finger_left_joint" type="prismatic">
    <parent link="palm"/>
    <child link="finger_left"/>
    <origin xyz="0 0.01 0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.04" effort="20.0" velocity="0.1"/>
  </joint>

  <link name="finger_left">
    <inertial>
      <origin xyz="0 0.005 0.025" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.08333e-05" ixy="0" ixz="0" iyy="1.20833e-05" iyz="0" izz="2.08333e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0.005 0.025" rpy="0 0 0"/>
      <geometry>
        <box size="0.02 0.01 0.05"/>
      </geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin xyz="0 0.005 0.025" rpy="0 0 0"/>
      <geometry>
        <box size="0.02 0.01 0.05"/>
      </geometry>
    </collision>
  </link>

  <joint name="finger_right_joint" type="prismatic">
    <parent link="palm"/>
    <child link="finger_right"/>
    <origin xyz="0 -0.01 0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.04" upper="0.0" effort="20.0" velocity="0.1"/>
    <mimic joint="finger_left_joint" multiplier="-1.0" offset="0.0"/>
  </joint>

  <link name="finger_right">
    <inertial>
      <origin xyz="0 -0.005 0.025" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.08333e-05" ixy="0" ixz="0" iyy="1.20833e-05" iyz="0" izz="2.08333e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.005 0.025" rpy="0 0 0"/>
      <geometry>
        <box size="0.02 0.01 0.05"/>
      </geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin xyz="0 -0.005 0.025" rpy="0 0 0"/>
      <geometry>
        <box size="0.02 0.01 0.05"/>
      </geometry>
    </collision>
  </link>

  <!-- the tool centre point, between the fingertips -->
  <joint name="tcp_joint" type="fixed">
    <parent link="palm"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.075" rpy="0 0 0"/>
  </joint>

  <link name="tcp"/>

  <!-- a camera on the turret, levelled against the shoulder by a linkage -->
  <joint name="camera_tilt" type="revolute">
    <parent link="turret"/>
    <child link="camera_link"/>
    <origin xyz="-0.05 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.9" effort="2.0" velocity="2.0"/>
    <mimic joint="shoulder" multiplier="-0.5" offset="0.2"/>
  </joint>

  <link name="camera_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="6.66667e-05" ixy="0" ixz="0" iyy="2.66667e-05" iyz="0" izz="6.66667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.04 0.08 0.04"/>
      </geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.04 0.08 0.04"/>
      </geometry>
    </collision>
  </link>

  <joint name="camera_optical_joint" type="fixed">
    <parent link="camera_link"/>
    <child link="camera_optical_frame"/>
    <origin xyz="0.02 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>

  <link name="camera_optical_frame"/>
</robot>
