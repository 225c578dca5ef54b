<?xml version="1.0"?>
<!-- A robot that uses every URDF element robokin models, plus some it keeps verbatim.
     Written for robokin's io tests; the numbers are arbitrary but plausible. -->
<robot name="everything" version="1.0" xmlns:ext="http://example.com/ext">
  <material name="red">
    <color rgba="1 0 0 1"/>
  </material>
  <material name="wood">
    <texture filename="package://everything/textures/wood.png"/>
  </material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/>
    </inertial>
    <visual name="base_visual">
      <origin xyz="0 0 0.05" rpy="0 0 1.5707963267948966"/>
      <geometry>
        <box size="0.2 0.2 0.1"/>
      </geometry>
      <material name="red"/>
    </visual>
    <collision name="base_collision">
      <origin xyz="0 0 0.05"/>
      <geometry>
        <box size="0.2 0.2 0.1"/>
      </geometry>
    </collision>
  </link>
  <link name="arm">
    <inertial>
      <mass value="1"/>
      <inertia ixx="1e-3" ixy="-1e-5" ixz="2e-6" iyy="1.5e-3" iyz="0" izz="5e-4"/>
    </inertial>
    <visual>
      <geometry>
        <cylinder radius="0.03" length="0.4"/>
      </geometry>
      <material name="blue">
        <color rgba="0 0 0.8 1"/>
      </material>
    </visual>
    <visual>
      <origin xyz="0 0 0.2"/>
      <geometry>
        <sphere radius="0.04"/>
      </geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://everything/meshes/arm.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
  </link>
  <link name="slider"/>
  <link name="finger_left"/>
  <link name="finger_right"/>
  <link name="tool"/>
  <link name="float_body"/>
  <link name="plane_body"/>
  <link name="mobile"/>
  <joint name="shoulder" type="revolute">
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.79" upper="2.79" effort="10" velocity="1.5"/>
    <dynamics damping="0.1" friction="0.05"/>
    <calibration rising="0.01" falling="-0.01" reference_position="0.5"/>
    <safety_controller soft_lower_limit="-2.7" soft_upper_limit="2.7" k_position="100" k_velocity="10"/>
  </joint>
  <joint name="slide" type="prismatic">
    <origin xyz="0 0 0.4" quat_xyzw="0 0 0.7071067811865476 0.7071067811865476"/>
    <parent link="arm"/>
    <child link="slider"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.3" effort="50" velocity="0.2"/>
  </joint>
  <joint name="finger_left_joint" type="prismatic">
    <parent link="slider"/>
    <child link="finger_left"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="5" velocity="0.1"/>
  </joint>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="slider"/>
    <child link="finger_right"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="5" velocity="0.1"/>
    <mimic joint="finger_left_joint" multiplier="1" offset="0"/>
  </joint>
  <joint name="wrist" type="continuous">
    <origin xyz="0 0 0.05" rpy="0.1 -0.2 0.3"/>
    <parent link="slider"/>
    <child link="tool"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="tool_fixed" type="fixed">
    <parent link="tool"/>
    <child link="float_body"/>
  </joint>
  <joint name="free" type="floating">
    <parent link="float_body"/>
    <child link="plane_body"/>
  </joint>
  <joint name="plane" type="planar">
    <parent link="base_link"/>
    <child link="mobile"/>
    <axis xyz="0 0 1"/>
  </joint>
  <transmission name="shoulder_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="shoulder_motor">
      <mechanicalReduction>50</mechanicalReduction>
    </actuator>
  </transmission>
  <gazebo reference="arm">
    <material>Gazebo/Orange</material>
    <ext:note>kept verbatim</ext:note>
  </gazebo>
  <sensor name="camera" update_rate="30">
    <parent link="tool"/>
    <origin xyz="0 0 0.01" rpy="0 0 0"/>
    <camera><image width="640" height="480" hfov="1.5708" format="RGB8" near="0.01" far="50.0"/></camera>
  </sensor>
  <something_unknown flavour="vanilla"><nested a="1"/></something_unknown>
</robot>
