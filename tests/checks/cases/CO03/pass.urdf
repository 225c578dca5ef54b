<?xml version="1.0"?>
<robot name="co03_pass">
  <link name="base"><collision><geometry><mesh filename="meshes/sphere80.stl"/></geometry></collision></link>
</robot>
