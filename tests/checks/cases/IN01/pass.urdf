<?xml version="1.0"?>
<robot name="case">
  <link name="base"><inertial><mass value="1"/>
    <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.05"/>
  </inertial></link>
</robot>
