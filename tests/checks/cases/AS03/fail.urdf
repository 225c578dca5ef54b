<?xml version="1.0"?>
<robot name="case">
  <link name="base">
    <visual><geometry>
      <mesh filename="package:/case_robot/meshes/cube.stl"/> <!-- expect AS03 -->
    </geometry></visual>
  </link>
</robot>
