<?xml version="1.0"?>
<robot name="case">
  <link name="base"><inertial><mass value="1"/>
    <inertia ixx="0.008" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.0017"/>
  </inertial>
    <collision><geometry><box size="0.1 0.1 0.3"/></geometry></collision>
  </link>
</robot>
