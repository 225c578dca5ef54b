<?xml version="1.0"?>
<robot name="case">
  <!-- MS01 boundary: a mass of 0 is not negative (MS02 judges massless moving links) -->
  <link name="zero"><inertial>
    <mass value="0"/>
    <inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/>
  </inertial></link>
  <link name="minus_zero"><inertial>
    <mass value="-0"/>
    <inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/>
  </inertial></link>
  <link name="tiny"><inertial>
    <mass value="1e-12"/>
    <inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/>
  </inertial></link>
</robot>
