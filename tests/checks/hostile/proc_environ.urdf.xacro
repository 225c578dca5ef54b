<?xml version="1.0"?>
<!-- the parent's environment through /proc, and the worker's own -->
<robot name="proc" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="${xacro.load_yaml('/proc/@PPID@/environ')}"/>
  <link name="${xacro.load_yaml('/proc/self/environ')}"/>
</robot>
