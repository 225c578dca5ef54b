<?xml version="1.0"?>
<robot name="case">
  <link name="base"><inertial><mass value="2"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/> <!-- expect IN03 -->
  </inertial></link>
</robot>
