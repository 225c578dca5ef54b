<?xml version="1.0"?>
<robot name="case">
  <!-- KN03: pitch pi/2 with only one of roll and yaw 0 is still ambiguous -->
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="roll_only" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <origin xyz="0 0 0.1" rpy="0.5 1.5708 0"/> <!-- expect KN03 -->
  </joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="yaw_only" type="revolute">
    <parent link="base"/><child link="l2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <origin xyz="0 0 0.1" rpy="0 1.5708 1e-6"/> <!-- expect KN03 -->
  </joint>
</robot>
