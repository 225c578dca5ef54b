<?xml version="1.0"?>
<robot name="case">
  <!-- KN01 boundary: lengths just under 1e-12, and signed zeros, on every joint type with an axis -->
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="below_cut" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="5e-13 0 0"/> <!-- expect KN01 -->
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="slanted" type="prismatic">
    <parent link="base"/><child link="l2"/>
    <axis xyz="0 3e-13 4e-13"/> <!-- expect KN01 -->
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="l3"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="wheel" type="continuous">
    <parent link="base"/><child link="l3"/>
    <axis xyz="0 -0 0"/> <!-- expect KN01 -->
    <limit effort="1" velocity="1"/>
  </joint>
  <link name="l4"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="floor" type="planar">
    <parent link="base"/><child link="l4"/>
    <axis xyz="0 0 0"/> <!-- expect KN01 -->
  </joint>
</robot>
