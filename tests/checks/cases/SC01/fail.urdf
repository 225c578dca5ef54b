<?xml version="1.0"?>
<robot> <!-- expect SC01 -->
  <link name="base"/>
</robot>
