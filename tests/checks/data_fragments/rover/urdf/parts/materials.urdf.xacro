<?xml version="1.0"?>
<!-- Materials shared by the parts (no robot name: it is only ever included). -->
<robot>
  <material name="aluminum">
    <color rgba="0.5 0.5 0.5 1"/>
  </material>
</robot>
