<?xml version="1.0"?>
<!-- collision meshes that hang or exhaust a loader without limits (made by the test fixture):
     a FIFO, a device, a zip bomb, a glTF whose buffer is a FIFO -->
<robot name="hostile_meshes">
  <link name="fifo">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><mesh filename="meshes/pipe.stl"/></geometry></collision>
  </link>
  <link name="device">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><mesh filename="meshes/zero.stl"/></geometry></collision>
  </link>
  <link name="bomb">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><mesh filename="meshes/bomb.3mf"/></geometry></collision>
  </link>
  <link name="gltf">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><mesh filename="meshes/fifo_buffer.gltf"/></geometry></collision>
  </link>
  <joint name="j1" type="fixed"><parent link="fifo"/><child link="device"/></joint>
  <joint name="j2" type="fixed"><parent link="fifo"/><child link="bomb"/></joint>
  <joint name="j3" type="fixed"><parent link="fifo"/><child link="gltf"/></joint>
</robot>
