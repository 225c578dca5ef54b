<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="wheel" params="name">
    <link name="${name}"/>
  </xacro:macro>
</robot>
