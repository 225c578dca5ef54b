<?xml version="1.0"?>
<robot name="case">
  <!-- GE02 boundary: zero, signed zero -->
  <link name="minus_zero">
    <visual><geometry>
      <mesh filename="meshes/cube.stl" scale="1 -0 1"/> <!-- expect GE02 -->
    </geometry></visual>
  </link>
  <link name="all_zero">
    <collision><geometry>
      <mesh filename="meshes/cube.stl" scale="0 0 0"/> <!-- expect GE02 -->
    </geometry></collision>
  </link>
</robot>
