<?xml version="1.0"?>
<!-- the axis is twice too long; comments, CRLF and the odd spacing stay -->
<robot name="r">
  <link name="base"/>
  <link name="slider"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="slide" type="prismatic">
    <parent link="base"/>   <child link="slider"/>
    <axis   xyz='0 0 1'/>
    <limit effort="10" velocity="1" lower="0" upper="0.5"/>
  </joint>
</robot>
