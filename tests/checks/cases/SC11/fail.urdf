<?xml version="1.0"?>
<robot name="case">
  <link name="base"><inertial><mass value="1"/>
    <inertia ixx="0.01" iyy="0.01" izz="0.01"/> <!-- expect SC11 -->
  </inertial></link>
</robot>
