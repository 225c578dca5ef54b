<?xml version="1.0"?>
<robot name="case">
  <material name="steel"><color rgba="0.6 0.6 0.6 1"/></material>
  <link name="base">
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry>
      <material name="steel"/>
    </visual>
  </link>
</robot>
