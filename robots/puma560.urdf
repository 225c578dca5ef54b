<?xml version="1.0" encoding="utf-8"?>
<!--
  puma560: the Unimation PUMA 560 of the classic DH literature, written as URDF.

  Kinematics: standard (distal) DH, in the form of the table in the lecture "Introduction to
  Robotics", lecture 3 (S. Li, J. Zhang, University of Hamburg, 2021), slide "DH parameters of
  PUMA 560", which uses C.S.G. Lee's twists alpha = -90, 0, 90, -90, 90, 0 deg:

      i   a_i [m]   alpha_i [deg]   d_i [m]            theta_i
      1   0         -90             d1 = 0.672         theta_1
      2   0.4318      0             0                  theta_2
      3   0.0203     90             d3 = 0.15005       theta_3
      4   0         -90             d4 = 0.4318        theta_4
      5   0          90             0                  theta_5
      6   0           0             d6 = 0.05625       theta_6

  a2, a3, d3, d4 are the consensus values of P. Corke and B. Armstrong-Helouvry, "A search for
  consensus among model parameters reported for the PUMA 560 robot", ICRA 1994 (d3 = 150.05 mm,
  as in J.J. Craig, "Introduction to Robotics"); d1 = 0.672 m (mounting surface to shoulder axis)
  is the value of the Robotics Toolbox's Puma560 model; d6 = 56.25 mm (wrist centre to flange) is
  from K.S. Fu, R.C. Gonzalez, C.S.G. Lee, "Robotics: Control, Sensing, Vision and Intelligence",
  1987. Lee's twists are the negatives of Paul's (used by Corke), which makes this arm the mirror
  image of Corke's model with every joint angle negated, so the joint ranges of Corke's model
  (from Wang and Chen, IEEE Trans. RA 7(4), 1991: [-160 160], [-45 225], [-225 45], [-110 170],
  [-100 100], [-266 266] deg) appear here mirrored as [-u, -l].

  Link i is the body moved by joint i; its frame is DH frame i-1 turned by theta_i, so each
  joint's origin is Trans(a_{i-1}, 0, d_{i-1}) Rx(alpha_{i-1}) and the fixed joint to "flange"
  adds row 6. Masses of links 2..6 are Armstrong's (17.4, 4.8, 0.82, 0.34, 0.09 kg); link 1,
  for which no value was published, is given 10 kg. Inertias are those of the solid collision
  shapes at these masses (not the identified ones). Efforts and velocities are representative
  values, not datasheet figures.
-->
<robot name="puma560">
  <material name="puma_grey">
    <color rgba="0.7 0.7 0.72 1.0"/>
  </material>
  <material name="puma_beige">
    <color rgba="0.87 0.82 0.7 1.0"/>
  </material>
  <material name="puma_dark">
    <color rgba="0.2 0.2 0.22 1.0"/>
  </material>

  <!-- the fixed pedestal -->
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.12" length="0.45"/>
      </geometry>
      <material name="puma_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.12" length="0.45"/>
      </geometry>
    </collision>
  </link>

  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" effort="100.0" velocity="1.5"/>
  </joint>

  <!-- the trunk, turning on top of the pedestal up to the shoulder -->
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.561" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.06607" ixy="0" ixz="0" iyy="0.06607" iyz="0" izz="0.05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.561" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.222"/>
      </geometry>
      <material name="puma_beige"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.561" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.222"/>
      </geometry>
    </collision>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.672" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.9269908169872414" upper="0.7853981633974483" effort="190.0" velocity="1.5"/>
  </joint>

  <!-- the upper arm, shoulder to elbow along x -->
  <link name="link2">
    <inertial>
      <origin xyz="0.2159 0 0" rpy="0 0 0"/>
      <mass value="17.4"/>
      <inertia ixx="0.03538" ixy="0" ixz="0" iyy="0.46922" iyz="0" izz="0.4756"/>
    </inertial>
    <visual>
      <origin xyz="0.2159 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.56 0.12 0.1"/>
      </geometry>
      <material name="puma_beige"/>
    </visual>
    <collision>
      <origin xyz="0.2159 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.56 0.12 0.1"/>
      </geometry>
    </collision>
  </link>

  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.4318 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="3.9269908169872414" effort="90.0" velocity="1.5"/>
  </joint>

  <!-- the forearm: offset d3 along the elbow axis, then d4 along the wrist roll axis (-y here) -->
  <link name="link3">
    <inertial>
      <origin xyz="0.0203 -0.17 0.15005" rpy="1.5707963267948966 0 0"/>
      <mass value="4.8"/>
      <inertia ixx="0.04924" ixy="0" ixz="0" iyy="0.04924" iyz="0" izz="0.006"/>
    </inertial>
    <visual>
      <origin xyz="0.0203 -0.17 0.15005" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.34"/>
      </geometry>
      <material name="puma_beige"/>
    </visual>
    <collision>
      <origin xyz="0.0203 -0.17 0.15005" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.34"/>
      </geometry>
    </collision>
  </link>

  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.0203 0 0.15005" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="1.9198621771937625" effort="25.0" velocity="2.5"/>
  </joint>

  <!-- the wrist roll housing at the far end of the forearm -->
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.375" rpy="0 0 0"/>
      <mass value="0.82"/>
      <inertia ixx="0.000749958" ixy="0" ixz="0" iyy="0.000749958" iyz="0" izz="0.00083025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.375" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.07"/>
      </geometry>
      <material name="puma_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.375" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.07"/>
      </geometry>
    </collision>
  </link>

  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.4318" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" effort="20.0" velocity="2.5"/>
  </joint>

  <!-- the wrist pitch body, centred on the wrist centre -->
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.34"/>
      <inertia ixx="0.000317333" ixy="0" ixz="0" iyy="0.000317333" iyz="0" izz="0.000272"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.08"/>
      </geometry>
      <material name="puma_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.08"/>
      </geometry>
    </collision>
  </link>

  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.642575810304916" upper="4.642575810304916" effort="20.0" velocity="2.5"/>
  </joint>

  <!-- the flange disc -->
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="3.9e-05" ixy="0" ixz="0" iyy="3.9e-05" iyz="0" izz="4.05e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.05"/>
      </geometry>
      <material name="puma_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.05"/>
      </geometry>
    </collision>
  </link>

  <!-- DH frame 6: the tool flange, d6 along z -->
  <joint name="flange_joint" type="fixed">
    <parent link="link6"/>
    <child link="flange"/>
    <origin xyz="0 0 0.05625" rpy="0 0 0"/>
  </joint>

  <link name="flange"/>
</robot>
