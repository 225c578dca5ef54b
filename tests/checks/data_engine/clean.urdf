<?xml version="1.0"?>
<robot name="clean">
  <link name="base"/>
  <joint name="j1" type="fixed">
    <parent link="base"/>
    <child link="tool"/>
  </joint>
  <link name="tool"/>
</robot>
