<?xml version="1.0"?>
<robot name="case">
  <material name="blue"><color rgba="0 0 1 1"/></material>
  <link name="base">
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry>
      <material name="blue">
        <color rgba="1 0 0 1"/> <!-- expect MT02 -->
      </material>
    </visual>
  </link>
</robot>
