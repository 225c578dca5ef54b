<?xml version="1.0"?>
<robot name="case">
  <!-- GE02 boundary: a negative scale mirrors (legal); a tiny one is still a scale -->
  <link name="mirrored">
    <visual><geometry>
      <mesh filename="meshes/cube.stl" scale="-1 1 1"/>
    </geometry></visual>
  </link>
  <link name="tiny">
    <collision><geometry>
      <mesh filename="meshes/cube.stl" scale="1e-9 1e-9 1e-9"/>
    </geometry></collision>
  </link>
</robot>
