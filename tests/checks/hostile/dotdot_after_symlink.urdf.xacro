<?xml version="1.0"?>
<!-- dirlink points into the outside folder; ".." after it leaves the robot's folder although
     the text "dirlink/../x" looks like it stays inside -->
<robot name="dotdot" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="${xacro.load_yaml('dirlink/../outside_secret.txt')}"/>
</robot>
