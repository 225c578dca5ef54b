<?xml version="1.0"?>
<robot name="case">
  <!-- MS02 boundary: a moving link passes with any positive mass, its own or welded to it -->
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <!-- the least positive mass is a mass -->
  <link name="tiny"><inertial>
    <mass value="1e-12"/>
    <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
  </inertial></link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="tiny"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <!-- massless itself, but carrying a welded link of 1e-12 kg two welds down -->
  <link name="carrier"><inertial>
    <mass value="0"/>
    <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
  </inertial></link>
  <joint name="j2" type="revolute">
    <parent link="base"/><child link="carrier"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="bracket"/>
  <joint name="w1" type="fixed">
    <parent link="carrier"/><child link="bracket"/>
  </joint>
  <link name="payload"><inertial>
    <mass value="1e-12"/>
    <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
  </inertial></link>
  <joint name="w2" type="fixed">
    <parent link="bracket"/><child link="payload"/>
  </joint>
</robot>
