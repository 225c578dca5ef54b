<?xml version="1.0"?>
<robot name="case">
  <link name="base">
    <collision><geometry>
      <mesh filename="meshes/not_a_mesh.stl"/> <!-- expect AS04 -->
    </geometry></collision>
  </link>
</robot>
