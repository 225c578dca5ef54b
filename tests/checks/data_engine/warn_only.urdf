<?xml version="1.0"?>
<robot name="warn_only">
  <link name="base"/>
  <joint name="warn_j" type="fixed">
    <parent link="base"/>
    <child link="tool"/>
  </joint>
  <link name="tool"/>
</robot>
