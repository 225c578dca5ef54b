<?xml version="1.0"?>
<robot name="case">
  <!-- MS01 boundary: the least negative mass -->
  <link name="barely"><inertial>
    <mass value="-1e-12"/> <!-- expect MS01 -->
    <inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/>
  </inertial></link>
</robot>
