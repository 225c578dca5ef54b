<?xml version="1.0"?>
<robot name="case">
  <link name="base"> <!-- expect GE03 -->
    <visual><geometry><box size="0.1 0.1 0.5"/></geometry></visual>
  </link>
</robot>
