<?xml version="1.0"?>
<robot name="case">
  <link name="base">
    <visual><geometry>
      <mesh scale="1 1 1"/> <!-- expect SC13 -->
    </geometry></visual>
  </link>
</robot>
