<?xml version="1.0"?>
<robot name="case">
  <!-- JL02 boundary: lower <= upper passes, the absent bound counting as 0 -->
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <!-- lower = upper is a range of one point (JL03's finding), not an inverted one -->
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="equal" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.3" upper="0.3" effort="10" velocity="1"/>
  </joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="equal_prismatic" type="prismatic">
    <parent link="base"/><child link="l2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.25" upper="-0.25" effort="10" velocity="1"/>
  </joint>
  <!-- an absent lower is 0: [0, 0] and [0, 1e-9] are not inverted -->
  <link name="l3"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="upper_zero" type="revolute">
    <parent link="base"/><child link="l3"/>
    <axis xyz="0 0 1"/>
    <limit upper="0" effort="10" velocity="1"/>
  </joint>
  <link name="l4"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="upper_tiny" type="revolute">
    <parent link="base"/><child link="l4"/>
    <axis xyz="0 0 1"/>
    <limit upper="1e-9" effort="10" velocity="1"/>
  </joint>
  <!-- an absent upper is 0: lower -1e-9 is below it -->
  <link name="l5"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="lower_tiny" type="revolute">
    <parent link="base"/><child link="l5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1e-9" effort="10" velocity="1"/>
  </joint>
</robot>
