<?xml version="1.0"?>
<robot name="case">
  <link name="base">
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry>
      <material name="steel"/> <!-- expect MT01 -->
    </visual>
  </link>
</robot>
