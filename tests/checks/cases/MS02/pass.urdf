<?xml version="1.0"?>
<robot name="case">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <link name="arm"/>
  <joint name="elbow" type="revolute">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="tool"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="flange" type="fixed">
    <parent link="arm"/><child link="tool"/>
  </joint>
  <link name="camera_frame"/>
  <joint name="cam" type="fixed">
    <parent link="tool"/><child link="camera_frame"/>
  </joint>
  <!-- a negative mass is MS01's finding, not a massless link -->
  <link name="wrong"><inertial><mass value="-1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="wrist" type="revolute">
    <parent link="tool"/><child link="wrong"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>
