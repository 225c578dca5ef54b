<?xml version="1.0"?>
<!-- Uses $(find) for its own package (package.xml name) and a sibling package found by the upward search. -->
<robot name="pkgbot" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="$(find otherpkg)/urdf/wheel.xacro"/>
  <xacro:property name="limits" value="${xacro.load_yaml('$(find mypkg)/config/limits.yaml')}"/>
  <link name="base_link">
    <visual><geometry><mesh filename="package://mypkg/meshes/base.stl"/></geometry></visual>
  </link>
  <xacro:wheel name="wheel"/>
  <joint name="lift" type="prismatic">
    <parent link="base_link"/>
    <child link="wheel"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="${limits.upper}" effort="1" velocity="1"/>
  </joint>
  <link name="marker"><visual><geometry><mesh filename="$(find mypkg)/meshes/marker.stl"/></geometry></visual></link>
</robot>
