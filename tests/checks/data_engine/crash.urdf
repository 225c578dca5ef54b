<?xml version="1.0"?>
<robot name="crash">
  <link name="crash"/>
  <link name="bad_too"/>
</robot>
