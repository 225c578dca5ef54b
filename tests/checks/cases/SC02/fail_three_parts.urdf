<?xml version="1.0"?>
<robot name="case" version="1.2.0"> <!-- expect SC02 -->
  <link name="base"/>
</robot>
