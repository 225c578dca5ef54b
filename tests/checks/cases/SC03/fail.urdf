<?xml version="1.0"?>
<robot name="case">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="elbow" type="fixed">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.1" quat_xyzw="0 0 0.7071068 0.7071068"/> <!-- expect SC03 -->
  </joint>
</robot>
