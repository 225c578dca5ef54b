<?xml version="0.0" ?>
<robot name="r">
  <link name="base"/>
</robot>
