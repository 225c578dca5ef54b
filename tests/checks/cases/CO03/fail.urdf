<?xml version="1.0"?>
<robot name="co03_fail">
  <link name="base"><collision><geometry><mesh filename="meshes/sphere320.stl"/></geometry></collision></link>
</robot>
