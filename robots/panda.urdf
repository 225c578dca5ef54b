<?xml version="1.0" encoding="utf-8"?>
<!--
  panda: a 7-DOF arm with the kinematics of the Franka Emika Panda.

  Kinematics: the modified (Craig) DH parameters published by Franka Emika ("Robot and interface
  specifications", Franka Control Interface documentation):

      joint    a [m]     d [m]    alpha [rad]   theta
      1        0         0.333     0            q1
      2        0         0        -pi/2         q2
      3        0         0.316     pi/2         q3
      4        0.0825    0         pi/2         q4
      5       -0.0825    0.384    -pi/2         q5
      6        0         0         pi/2         q6
      7        0.088     0         pi/2         q7
      flange   0         0.107     0            0

  (a and alpha are a_{i-1}, alpha_{i-1}), so joint i's origin is Rx(alpha) Trans(a, 0, 0) Trans(0, 0, d),
  written as xyz = (a, -d sin(alpha), d cos(alpha)), rpy = (alpha, 0, 0).
  Joint position limits [rad], velocity limits [rad/s] and torque limits [N m] are the published
  ones from the same page: q_max = 2.8973 1.7628 2.8973 -0.0698 2.8973 3.7525 2.8973,
  q_min = -q_max except joint 4 (-3.0718) and joint 6 (-0.0175); dq_max = 2.175 (joints 1-4),
  2.61 (joints 5-7); tau_max = 87 (joints 1-4), 12 (joints 5-7).
  Link masses are the identified values of C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano,
  A. De Luca, "Dynamic identification of the Franka Emika Panda robot with retrieval of feasible
  parameters using penalty-based optimization", IEEE RA-L 4(4), 2019 (rounded). The geometry is a
  set of plain cylinders and boxes drawn here, and each inertia is that of the solid collision
  shape at the link's mass; they are not Franka's meshes or identified inertias.
-->
<robot name="panda">
  <material name="panda_white">
    <color rgba="0.95 0.95 0.95 1.0"/>
  </material>
  <material name="panda_dark">
    <color rgba="0.25 0.25 0.25 1.0"/>
  </material>

  <link name="panda_link0">
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.09" length="0.15"/>
      </geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.09" length="0.15"/>
      </geometry>
    </collision>
  </link>

  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87.0" velocity="2.175"/>
  </joint>

  <link name="panda_link1">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="4.97"/>
      <inertia ixx="0.017892" ixy="0" ixz="0" iyy="0.017892" iyz="0" izz="0.008946"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.18"/>
      </geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.18"/>
      </geometry>
    </collision>
  </link>

  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87.0" velocity="2.175"/>
  </joint>

  <!-- the shoulder: from joint 2 towards joint 3, 0.316 m along -y -->
  <link name="panda_link2">
    <inertial>
      <origin xyz="0 -0.08 0" rpy="1.5707963267948966 0 0"/>
      <mass value="0.65"/>
      <inertia ixx="0.00197167" ixy="0" ixz="0" iyy="0.00197167" iyz="0" izz="0.00117"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.08 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.16"/>
      </geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0 -0.08 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.16"/>
      </geometry>
    </collision>
  </link>

  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87.0" velocity="2.175"/>
  </joint>

  <!-- the upper arm, up to the elbow offset of 0.0825 m -->
  <link name="panda_link3">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="3.23"/>
      <inertia ixx="0.00818267" ixy="0" ixz="0" iyy="0.00818267" iyz="0" izz="0.005814"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.14"/>
      </geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.14"/>
      </geometry>
    </collision>
  </link>

  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87.0" velocity="2.175"/>
  </joint>

  <!-- the elbow housing around joint 4 -->
  <link name="panda_link4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3.59"/>
      <inertia ixx="0.00909467" ixy="0" ixz="0" iyy="0.00909467" iyz="0" izz="0.006462"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.14"/>
      </geometry>
      <material name="panda_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.14"/>
      </geometry>
    </collision>
  </link>

  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12.0" velocity="2.61"/>
  </joint>

  <!-- the forearm, reaching back 0.384 m along -z towards the elbow -->
  <link name="panda_link5">
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="1.23"/>
      <inertia ixx="0.00999375" ixy="0" ixz="0" iyy="0.00999375" iyz="0" izz="0.0015375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.3"/>
      </geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.3"/>
      </geometry>
    </collision>
  </link>

  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12.0" velocity="2.61"/>
  </joint>

  <!-- the wrist, carrying joint 7 0.088 m along x -->
  <link name="panda_link6">
    <inertial>
      <origin xyz="0.044 0 0" rpy="0 0 0"/>
      <mass value="1.67"/>
      <inertia ixx="0.0022545" ixy="0" ixz="0" iyy="0.00468992" iyz="0" izz="0.00468992"/>
    </inertial>
    <visual>
      <origin xyz="0.044 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.16 0.09 0.09"/>
      </geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0.044 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.16 0.09 0.09"/>
      </geometry>
    </collision>
  </link>

  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12.0" velocity="2.61"/>
  </joint>

  <!-- panda_link7 touches panda_link5 at the zero configuration, as Franka's own SRDF says (reason Default) -->
  <!-- robokin: disable=CO01 -->
  <link name="panda_link7">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.74"/>
      <inertia ixx="0.000991292" ixy="0" ixz="0" iyy="0.000991292" iyz="0" izz="0.00074925"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.1"/>
      </geometry>
      <material name="panda_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.1"/>
      </geometry>
    </collision>
  </link>

  <!-- the flange, 0.107 m along z_7 -->
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>

  <link name="panda_link8"/>
</robot>
