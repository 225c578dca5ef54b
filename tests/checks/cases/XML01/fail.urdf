<?xml version="1.0"?>
<robot name="case">
  <link name="base">
  <link name="arm"/>
</robot>
