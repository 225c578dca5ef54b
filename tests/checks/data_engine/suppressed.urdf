<?xml version="1.0"?>
<robot name="suppressed">
  <link name="base"/>
  <!-- robokin: disable=ZZ01 -->
  <link name="bad_covered">
    <visual><geometry><box size="1 1 1"/></geometry></visual>
  </link>
  <link name="bad_reported"/>
  <!-- robokin: disable=test-warn-joint -->
  <joint name="warn_covered" type="fixed">
    <parent link="base"/>
    <child link="bad_covered"/>
  </joint>
  <!-- robokin: disable=ZZ -->
  <link name="good_stale"/>
  <!-- robokin: disable=QQ77 -->
  <link name="also_good"/>
</robot>
