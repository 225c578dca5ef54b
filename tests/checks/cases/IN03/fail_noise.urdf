<?xml version="1.0"?>
<robot name="case">
  <!-- a CAD exporter's point mass: every entry 0 but one at 2.4e-35 -->
  <link name="head"><inertial><mass value="1.34"/>
    <inertia ixx="0" ixy="2.4e-35" ixz="0" iyy="0" iyz="0" izz="0"/> <!-- expect IN03 -->
  </inertial></link>
</robot>
