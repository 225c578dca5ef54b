<?xml version="1.0"?>
<robot name="case">
  <link name="base">
    <visual><geometry>
      <mesh filename="meshes/does_not_exist.stl"/> <!-- expect AS01 -->
    </geometry></visual>
  </link>
</robot>
