<?xml version="1.0"?>
<robot name="case">
  <!-- KN03 boundary: pitch just outside the tolerance around +-pi/2 -->
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <!-- pitch 1.1e-3 rad from +-pi/2 (default tolerance 1e-3) -->
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="under" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <origin xyz="0 0 0.1" rpy="0.3 1.5696963267948965 0.2"/>
  </joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="over" type="revolute">
    <parent link="base"/><child link="l2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <origin xyz="0 0 0.1" rpy="0.3 1.5718963267948967 0.2"/>
  </joint>
  <link name="l3"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="negative" type="revolute">
    <parent link="base"/><child link="l3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <origin xyz="0 0 0.1" rpy="0.3 -1.5696963267948965 0.2"/>
  </joint>
  <!-- pitch pi: no lock -->
  <link name="l4"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="flipped" type="revolute">
    <parent link="base"/><child link="l4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <origin xyz="0 0 0.1" rpy="0.3 3.141592653589793 0.2"/>
  </joint>
</robot>
