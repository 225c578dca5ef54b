<?xml version="1.0"?>
<robot name="case">
  <!-- IN03 boundary: zero however written (signed zeros, 0.0, 0e5), absent entries counting as 0 -->
  <link name="signed"><inertial><mass value="1.34"/>
    <inertia ixx="-0" ixy="0.0" ixz="-0.0" iyy="0e5" iyz="0" izz="0"/> <!-- expect IN03 -->
  </inertial></link>
  <link name="absent"><inertial><mass value="0.2"/>
    <inertia ixx="0" iyy="0" izz="0"/> <!-- expect IN03 -->
  </inertial></link>
</robot>
