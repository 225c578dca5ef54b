<?xml version="1.0"?>
<robot name="case">
  <link name="base">
    <collision><geometry> <!-- expect SC12 -->
      <box size="1 1 1"/><sphere radius="0.5"/></geometry></collision>
  </link>
</robot>
