<?xml version="1.0"?>
<robot name="case">
  <link name="base">
    <visual><geometry><box size="0.1 0.1 0.5"/></geometry></visual>
    <collision><geometry><box size="0.1 0.1 0.5"/></geometry></collision>
  </link>
</robot>
