<?xml version="1.0"?>
<robot name="case">
  <!-- KN02 boundary: |length - 1| just over the tolerance -->
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <!-- lengths 1.0011 and 0.9989: outside the default tolerance 1e-3 -->
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="long" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1.0011"/> <!-- expect KN02 -->
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="short" type="revolute">
    <parent link="base"/><child link="l2"/>
    <axis xyz="0 0.59934 0.79912"/> <!-- expect KN02 -->
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="l3"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="floor" type="planar">
    <parent link="base"/><child link="l3"/>
    <axis xyz="0 0 0.9989"/> <!-- expect KN02 -->
  </joint>
</robot>
