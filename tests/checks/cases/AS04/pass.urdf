<?xml version="1.0"?>
<robot name="case">
  <link name="base">
    <collision><geometry><mesh filename="meshes/cube.stl"/></geometry></collision>
    <visual><geometry><mesh filename="meshes/not_a_mesh.stl"/></geometry></visual>
  </link>
</robot>
