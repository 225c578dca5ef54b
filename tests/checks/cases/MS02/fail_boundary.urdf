<?xml version="1.0"?>
<robot name="case">
  <!-- MS02 boundary: zero mass however written, and welds that add none -->
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <link name="zero"><inertial>
    <mass value="0"/> <!-- expect MS02 -->
    <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
  </inertial></link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="zero"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="minus_zero"><inertial>
    <mass value="-0"/> <!-- expect MS02 -->
    <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
  </inertial></link>
  <joint name="j2" type="revolute">
    <parent link="base"/><child link="minus_zero"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <!-- welded links with no mass add none -->
  <link name="carrier"><inertial>
    <mass value="0"/> <!-- expect MS02 -->
    <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
  </inertial></link>
  <joint name="j3" type="revolute">
    <parent link="base"/><child link="carrier"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="bracket"><inertial>
    <mass value="0"/>
    <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
  </inertial></link>
  <joint name="w1" type="fixed">
    <parent link="carrier"/><child link="bracket"/>
  </joint>
  <!-- a massive link below on a moving joint is not welded to it: it does not count -->
  <link name="forearm"/> <!-- expect MS02 -->
  <joint name="j4" type="revolute">
    <parent link="base"/><child link="forearm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="hand"><inertial>
    <mass value="1"/>
    <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
  </inertial></link>
  <joint name="j5" type="revolute">
    <parent link="forearm"/><child link="hand"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>
