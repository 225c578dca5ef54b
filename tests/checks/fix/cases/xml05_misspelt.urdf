<?xml vertsion="1.0" encoding="UTF-8"?>
<robot name="r">
  <link name="base"/>
</robot>
