<?xml version="1.0"?>
<!--
  A five-fingered hand written for robokin's multi-goal IK tests and benchmarks (the bio backend):
  a palm (z up the fingers, x out of the palm), four fingers with an abduction joint, two flexion
  joints and a distal joint that follows the middle one (mimic, 2/3), and a thumb with rotation,
  abduction and two flexion joints. 16 joint variables; fingertip frames thumb_tip ... little_tip.
  Proportions of an adult hand (phalanges 45/25/20 mm for the index); not a product's model.
-->
<robot name="hand5">
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000603333" ixy="0" ixz="0" iyy="0.000363333" iyz="0" izz="0.0003"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.03 0.09 0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.03 0.09 0.1"/></geometry>
    </collision>
  </link>
  <joint name="index_abduction" type="revolute">
    <parent link="palm"/>
    <child link="index_knuckle"/>
    <origin xyz="0 0.033 0.1" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.35" upper="0.35" effort="2" velocity="3"/>
  </joint>
  <link name="index_knuckle">
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="2.70833e-07" ixy="0" ixz="0" iyy="2.70833e-07" iyz="0" izz="3.75e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.015 0.015 0.01"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.015 0.015 0.01"/></geometry>
    </collision>
  </link>
  <joint name="index_mcp" type="revolute">
    <parent link="index_knuckle"/>
    <child link="index_proximal"/>
    <origin xyz="0 0 0.01" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="2" velocity="3"/>
  </joint>
  <link name="index_proximal">
    <inertial>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="3.80167e-06" ixy="0" ixz="0" iyy="3.80167e-06" iyz="0" izz="8.53333e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.045"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.045"/></geometry>
    </collision>
  </link>
  <joint name="index_pip" type="revolute">
    <parent link="index_proximal"/>
    <child link="index_middle_phalanx"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.75" effort="2" velocity="3"/>
  </joint>
  <link name="index_middle_phalanx">
    <inertial>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="8.21e-07" ixy="0" ixz="0" iyy="8.21e-07" iyz="0" izz="3.92e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.014 0.014 0.025"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.014 0.014 0.025"/></geometry>
    </collision>
  </link>
  <joint name="index_dip" type="revolute">
    <parent link="index_middle_phalanx"/>
    <child link="index_distal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.17" effort="2" velocity="3"/>
    <mimic joint="index_pip" multiplier="0.666667" offset="0"/>
  </joint>
  <link name="index_distal">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="3.62667e-07" ixy="0" ixz="0" iyy="3.62667e-07" iyz="0" izz="1.92e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.012 0.012 0.02"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.012 0.012 0.02"/></geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_distal"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
  </joint>
  <link name="index_tip"/>
  <joint name="middle_abduction" type="revolute">
    <parent link="palm"/>
    <child link="middle_knuckle"/>
    <origin xyz="0 0.011 0.1" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.35" upper="0.35" effort="2" velocity="3"/>
  </joint>
  <link name="middle_knuckle">
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="2.70833e-07" ixy="0" ixz="0" iyy="2.70833e-07" iyz="0" izz="3.75e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.015 0.015 0.01"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.015 0.015 0.01"/></geometry>
    </collision>
  </link>
  <joint name="middle_mcp" type="revolute">
    <parent link="middle_knuckle"/>
    <child link="middle_proximal"/>
    <origin xyz="0 0 0.01" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="2" velocity="3"/>
  </joint>
  <link name="middle_proximal">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="4.59333e-06" ixy="0" ixz="0" iyy="4.59333e-06" iyz="0" izz="8.53333e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.05"/></geometry>
    </collision>
  </link>
  <joint name="middle_pip" type="revolute">
    <parent link="middle_proximal"/>
    <child link="middle_middle_phalanx"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.75" effort="2" velocity="3"/>
  </joint>
  <link name="middle_middle_phalanx">
    <inertial>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.096e-06" ixy="0" ixz="0" iyy="1.096e-06" iyz="0" izz="3.92e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.014 0.014 0.03"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.014 0.014 0.03"/></geometry>
    </collision>
  </link>
  <joint name="middle_dip" type="revolute">
    <parent link="middle_middle_phalanx"/>
    <child link="middle_distal"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.17" effort="2" velocity="3"/>
    <mimic joint="middle_pip" multiplier="0.666667" offset="0"/>
  </joint>
  <link name="middle_distal">
    <inertial>
      <origin xyz="0 0 0.011" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="4.18667e-07" ixy="0" ixz="0" iyy="4.18667e-07" iyz="0" izz="1.92e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.011" rpy="0 0 0"/>
      <geometry><box size="0.012 0.012 0.022"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.011" rpy="0 0 0"/>
      <geometry><box size="0.012 0.012 0.022"/></geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_distal"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.022" rpy="0 0 0"/>
  </joint>
  <link name="middle_tip"/>
  <joint name="ring_abduction" type="revolute">
    <parent link="palm"/>
    <child link="ring_knuckle"/>
    <origin xyz="0 -0.011 0.1" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.35" upper="0.35" effort="2" velocity="3"/>
  </joint>
  <link name="ring_knuckle">
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="2.70833e-07" ixy="0" ixz="0" iyy="2.70833e-07" iyz="0" izz="3.75e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.015 0.015 0.01"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.015 0.015 0.01"/></geometry>
    </collision>
  </link>
  <joint name="ring_mcp" type="revolute">
    <parent link="ring_knuckle"/>
    <child link="ring_proximal"/>
    <origin xyz="0 0 0.01" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="2" velocity="3"/>
  </joint>
  <link name="ring_proximal">
    <inertial>
      <origin xyz="0 0 0.023" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="3.95333e-06" ixy="0" ixz="0" iyy="3.95333e-06" iyz="0" izz="8.53333e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.023" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.046"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.023" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.046"/></geometry>
    </collision>
  </link>
  <joint name="ring_pip" type="revolute">
    <parent link="ring_proximal"/>
    <child link="ring_middle_phalanx"/>
    <origin xyz="0 0 0.046" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.75" effort="2" velocity="3"/>
  </joint>
  <link name="ring_middle_phalanx">
    <inertial>
      <origin xyz="0 0 0.0135" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="9.25e-07" ixy="0" ixz="0" iyy="9.25e-07" iyz="0" izz="3.92e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0135" rpy="0 0 0"/>
      <geometry><box size="0.014 0.014 0.027"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0135" rpy="0 0 0"/>
      <geometry><box size="0.014 0.014 0.027"/></geometry>
    </collision>
  </link>
  <joint name="ring_dip" type="revolute">
    <parent link="ring_middle_phalanx"/>
    <child link="ring_distal"/>
    <origin xyz="0 0 0.027" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.17" effort="2" velocity="3"/>
    <mimic joint="ring_pip" multiplier="0.666667" offset="0"/>
  </joint>
  <link name="ring_distal">
    <inertial>
      <origin xyz="0 0 0.0105" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="3.9e-07" ixy="0" ixz="0" iyy="3.9e-07" iyz="0" izz="1.92e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0105" rpy="0 0 0"/>
      <geometry><box size="0.012 0.012 0.021"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0105" rpy="0 0 0"/>
      <geometry><box size="0.012 0.012 0.021"/></geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_distal"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.021" rpy="0 0 0"/>
  </joint>
  <link name="ring_tip"/>
  <joint name="little_abduction" type="revolute">
    <parent link="palm"/>
    <child link="little_knuckle"/>
    <origin xyz="0 -0.033 0.1" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.35" upper="0.35" effort="2" velocity="3"/>
  </joint>
  <link name="little_knuckle">
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="2.70833e-07" ixy="0" ixz="0" iyy="2.70833e-07" iyz="0" izz="3.75e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.015 0.015 0.01"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.015 0.015 0.01"/></geometry>
    </collision>
  </link>
  <joint name="little_mcp" type="revolute">
    <parent link="little_knuckle"/>
    <child link="little_proximal"/>
    <origin xyz="0 0 0.01" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="2" velocity="3"/>
  </joint>
  <link name="little_proximal">
    <inertial>
      <origin xyz="0 0 0.018" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.58667e-06" ixy="0" ixz="0" iyy="2.58667e-06" iyz="0" izz="8.53333e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.018" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.036"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.018" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.036"/></geometry>
    </collision>
  </link>
  <joint name="little_pip" type="revolute">
    <parent link="little_proximal"/>
    <child link="little_middle_phalanx"/>
    <origin xyz="0 0 0.036" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.75" effort="2" velocity="3"/>
  </joint>
  <link name="little_middle_phalanx">
    <inertial>
      <origin xyz="0 0 0.0105" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="6.37e-07" ixy="0" ixz="0" iyy="6.37e-07" iyz="0" izz="3.92e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0105" rpy="0 0 0"/>
      <geometry><box size="0.014 0.014 0.021"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0105" rpy="0 0 0"/>
      <geometry><box size="0.014 0.014 0.021"/></geometry>
    </collision>
  </link>
  <joint name="little_dip" type="revolute">
    <parent link="little_middle_phalanx"/>
    <child link="little_distal"/>
    <origin xyz="0 0 0.021" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.17" effort="2" velocity="3"/>
    <mimic joint="little_pip" multiplier="0.666667" offset="0"/>
  </joint>
  <link name="little_distal">
    <inertial>
      <origin xyz="0 0 0.009" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="3.12e-07" ixy="0" ixz="0" iyy="3.12e-07" iyz="0" izz="1.92e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.009" rpy="0 0 0"/>
      <geometry><box size="0.012 0.012 0.018"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.009" rpy="0 0 0"/>
      <geometry><box size="0.012 0.012 0.018"/></geometry>
    </collision>
  </link>
  <joint name="little_tip_joint" type="fixed">
    <parent link="little_distal"/>
    <child link="little_tip"/>
    <origin xyz="0 0 0.018" rpy="0 0 0"/>
  </joint>
  <link name="little_tip"/>
  <joint name="thumb_rotation" type="revolute">
    <parent link="palm"/>
    <child link="thumb_base"/>
    <origin xyz="0.01 0.04 0.02" rpy="0 -0.5 0.6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2" upper="1.4" effort="2" velocity="3"/>
  </joint>
  <link name="thumb_base">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.02"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.02"/></geometry>
    </collision>
  </link>
  <joint name="thumb_abduction" type="revolute">
    <parent link="thumb_base"/>
    <child link="thumb_metacarpal"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="1" effort="2" velocity="3"/>
  </joint>
  <!-- the thumb's base sits in the palm's box at rest: the palm and the thumb touch by design -->
  <!-- robokin: disable=CO01 -->
  <link name="thumb_metacarpal">
    <inertial>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="3.915e-06" ixy="0" ixz="0" iyy="3.915e-06" iyz="0" izz="1.08e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><box size="0.018 0.018 0.045"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><box size="0.018 0.018 0.045"/></geometry>
    </collision>
  </link>
  <joint name="thumb_mcp" type="revolute">
    <parent link="thumb_metacarpal"/>
    <child link="thumb_proximal"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="1" effort="2" velocity="3"/>
  </joint>
  <!-- the thumb's base sits in the palm's box at rest: the palm and the thumb touch by design -->
  <!-- robokin: disable=CO01 -->
  <link name="thumb_proximal">
    <inertial>
      <origin xyz="0 0 0.016" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.28e-06" ixy="0" ixz="0" iyy="1.28e-06" iyz="0" izz="5.12e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
    </collision>
  </link>
  <joint name="thumb_ip" type="revolute">
    <parent link="thumb_proximal"/>
    <child link="thumb_distal"/>
    <origin xyz="0 0 0.032" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="1.3" effort="2" velocity="3"/>
  </joint>
  <link name="thumb_distal">
    <inertial>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="5.47333e-07" ixy="0" ixz="0" iyy="5.47333e-07" iyz="0" izz="2.61333e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.014 0.014 0.025"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.014 0.014 0.025"/></geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_distal"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
  </joint>
  <link name="thumb_tip"/>
</robot>
