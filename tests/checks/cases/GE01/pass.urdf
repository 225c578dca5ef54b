<?xml version="1.0"?>
<robot name="case">
  <link name="base">
    <collision><geometry>
      <box size="0.1 0.02 0.3"/>
    </geometry></collision>
  </link>
</robot>
