<?xml version="1.0"?>
<robot name="case">
  <link name="head"><inertial><mass value="1.34"/>
    <inertia ixx="0" ixy="2.4e-35" ixz="0" iyy="0" iyz="0" izz="0"/>
  </inertial></link>
</robot>
