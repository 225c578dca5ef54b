<?xml version="1.0"?>
<!-- A two-link arm exercising the xacro features robokin's sandbox must keep working. -->
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="prefix" default="arm_"/>
  <xacro:arg name="with_tool" default="false"/>
  <xacro:property name="link_length" value="0.4"/>
  <xacro:property name="dims" value="${xacro.load_yaml('dims.yaml')}"/>
  <xacro:include filename="parts.xacro"/>

  <link name="$(arg prefix)base"/>
  <link name="base_link"/>
  <xacro:arm_link name="link1" length="${link_length}"/>
  <xacro:arm_link name="link2" length="${dims.link2.length}"/>

  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="${-pi/2}" upper="${radians(90)}" effort="${dims.effort}" velocity="1.0"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 ${link_length}" rpy="0 ${math.pi/4} 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="${-dims.limit_deg * pi / 180}" upper="${dims.limit_deg * pi / 180}" effort="10" velocity="1.0"/>
  </joint>

  <xacro:if value="$(arg with_tool)">
    <link name="tool"/>
    <joint name="tool_joint" type="fixed">
      <parent link="link2"/>
      <child link="tool"/>
    </joint>
  </xacro:if>
  <xacro:unless value="$(arg with_tool)">
    <link name="no_tool"/>
    <joint name="no_tool_joint" type="fixed">
      <parent link="link2"/>
      <child link="no_tool"/>
    </joint>
  </xacro:unless>
</robot>
