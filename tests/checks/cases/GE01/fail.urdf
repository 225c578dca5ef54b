<?xml version="1.0"?>
<robot name="case">
  <link name="base">
    <collision><geometry>
      <box size="0.1 0 0.3"/> <!-- expect GE01 -->
    </geometry></collision>
  </link>
</robot>
