<?xml version="1.0"?>
<robot name="case">
  <link name="base">
    <visual><geometry>
      <mesh filename="package://no_such_package_anywhere/meshes/cube.stl"/> <!-- expect AS02 -->
    </geometry></visual>
  </link>
</robot>
