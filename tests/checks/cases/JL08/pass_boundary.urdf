<?xml version="1.0"?>
<robot name="case">
  <!-- JL08 boundary: soft limits on the hard limits are inside them -->
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <!-- soft limits equal to the hard ones, and a soft range of one point -->
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="at_the_stops" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="10" k_velocity="1"/>
  </joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="one_point" type="revolute">
    <parent link="base"/><child link="l2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <safety_controller soft_lower_limit="0.25" soft_upper_limit="0.25" k_position="10" k_velocity="1"/>
  </joint>
  <link name="l3"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="l3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.1" upper="0.2" effort="10" velocity="1"/>
    <safety_controller soft_lower_limit="-0.1" soft_upper_limit="0.2" k_position="10" k_velocity="1"/>
  </joint>
</robot>
