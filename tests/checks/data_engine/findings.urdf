<?xml version="1.0"?>
<robot name="findings">
  <link name="base"/>
  <joint name="warn_j" type="fixed">
    <parent link="base"/>
    <child link="bad1"/>
  </joint>
  <link name="bad1">
    <visual><geometry><box size="1 1 1"/></geometry></visual>
  </link>
  <joint name="j2" type="fixed">
    <parent link="bad1"/>
    <child link="massless"/>
  </joint>
  <link name="massless"/>
</robot>
