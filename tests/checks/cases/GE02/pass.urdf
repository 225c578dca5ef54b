<?xml version="1.0"?>
<robot name="case">
  <link name="base">
    <visual><geometry>
      <mesh filename="meshes/cube.stl" scale="0.001 0.001 0.001"/>
    </geometry></visual>
  </link>
</robot>
