<?xml version="1.0"?>
<robot name="leak" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="$(env ROBOKIN_TEST_SECRET)"/>
</robot>
