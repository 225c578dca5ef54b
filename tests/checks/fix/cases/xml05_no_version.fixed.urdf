<?xml version="1.0" encoding="utf-8"?>
<robot name="r">
  <link name="base"/>
</robot>
