<?xml version="1.0"?>
<robot name="evil" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="${(lambda: __import__('os').system('touch @MARKER@'))()}"/>
</robot>
