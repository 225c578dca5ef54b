<?xml version="1.0"?>
<robot name="case">
  <link name="base"><visual><geometry><box size="&#36;{w} 0.1 0.1"/></geometry></visual></link> <!-- expect XML04 -->
</robot>
