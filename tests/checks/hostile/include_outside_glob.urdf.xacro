<?xml version="1.0"?>
<!-- the error of an include must not list the files of a folder outside the roots -->
<robot name="glob" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="@OUTSIDE@/*"/>
  <link name="base"/>
</robot>
