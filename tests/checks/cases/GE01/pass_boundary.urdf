<?xml version="1.0"?>
<robot name="case">
  <!-- GE01 boundary: the smallest sizes are still positive -->
  <link name="tiny_box">
    <collision><geometry>
      <box size="1e-9 1e-9 1e-9"/>
    </geometry></collision>
  </link>
  <link name="tiny_cylinder">
    <visual><geometry>
      <cylinder radius="1e-9" length="1e-9"/>
    </geometry></visual>
  </link>
  <link name="tiny_sphere">
    <collision><geometry>
      <sphere radius="1e-9"/>
    </geometry></collision>
  </link>
</robot>
