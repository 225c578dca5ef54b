<?xml version="1.0"?>
<robot name="case">
  <!-- KN01 boundary: an axis is zero below a length of 1e-12 -->
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <!-- 2e-12 long: tiny (KN02 reports it), but a direction; the cut is 1e-12 -->
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="tiny" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="2e-12 0 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="tiny_slanted" type="prismatic">
    <parent link="base"/><child link="l2"/>
    <axis xyz="0 1.2e-12 1.6e-12"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <!-- a fixed joint needs no axis -->
  <link name="l3"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="weld" type="fixed">
    <parent link="base"/><child link="l3"/>
    <axis xyz="0 0 0"/>
  </joint>
</robot>
