<?xml version="1.0"?>
<robot name="case">
  <!-- KN03 boundary: pitch just inside the tolerance around +-pi/2, any number of turns away -->
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <!-- pitch 0.9e-3 rad from +-pi/2, and +-pi/2 beyond a full turn -->
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="under" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <origin xyz="0 0 0.1" rpy="0.3 1.5698963267948967 0.2"/> <!-- expect KN03 -->
  </joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="over" type="revolute">
    <parent link="base"/><child link="l2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <origin xyz="0 0 0.1" rpy="0.3 1.5716963267948965 0.2"/> <!-- expect KN03 -->
  </joint>
  <link name="l3"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="negative" type="revolute">
    <parent link="base"/><child link="l3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <origin xyz="0 0 0.1" rpy="0.3 -1.5698963267948967 0.2"/> <!-- expect KN03 -->
  </joint>
  <link name="l4"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="turned" type="revolute">
    <parent link="base"/><child link="l4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <origin xyz="0 0 0.1" rpy="0.3 7.853481633974483 0.2"/> <!-- expect KN03 -->
  </joint>
  <link name="l5"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="three_quarters" type="revolute">
    <parent link="base"/><child link="l5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <origin xyz="0 0 0.1" rpy="0.3 4.71238898038469 0.2"/> <!-- expect KN03 -->
  </joint>
</robot>
