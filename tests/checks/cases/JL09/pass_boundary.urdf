<?xml version="1.0"?>
<robot name="case" version="1.2">
  <!-- JL09 boundary: zero, signed zero and the least positive value are not negative -->
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="zero" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="2" acceleration="0" deceleration="0" jerk="0"/>
  </joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="minus_zero" type="prismatic">
    <parent link="base"/><child link="l2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="2" acceleration="-0" deceleration="-0.0" jerk="-0"/>
  </joint>
  <link name="l3"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="tiny" type="continuous">
    <parent link="base"/><child link="l3"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="2" acceleration="1e-12" deceleration="1e-12" jerk="1e-12"/>
  </joint>
</robot>
