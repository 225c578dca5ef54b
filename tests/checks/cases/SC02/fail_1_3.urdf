<?xml version="1.0"?>
<robot name="case" version="1.3"> <!-- expect SC02 -->
  <link name="base"/>
</robot>
