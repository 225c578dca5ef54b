<?xml encoding="utf-8"?>
<robot name="r">
  <link name="base"/>
</robot>
