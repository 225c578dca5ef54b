<?xml version="1.0"?>
<robot name="case">
  <!-- JL08 boundary: soft limits 1e-9 outside the hard ones, or crossed by 1e-9 -->
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="below" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <safety_controller soft_lower_limit="-1.000000001" soft_upper_limit="1" k_position="10" k_velocity="1"/> <!-- expect JL08 -->
  </joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="above" type="revolute">
    <parent link="base"/><child link="l2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <safety_controller soft_lower_limit="-1" soft_upper_limit="1.000000001" k_position="10" k_velocity="1"/> <!-- expect JL08 -->
  </joint>
  <link name="l3"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="crossed" type="revolute">
    <parent link="base"/><child link="l3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <safety_controller soft_lower_limit="0.250000001" soft_upper_limit="0.25" k_position="10" k_velocity="1"/> <!-- expect JL08 -->
  </joint>
</robot>
