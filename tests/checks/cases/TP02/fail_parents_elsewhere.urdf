<?xml version="1.0"?>
<!-- TP02: every link is a joint's child because the parents are defined in another file
     (modelled on stretch_urdf's stretch_aruco.xacro); no cycle -->
<robot name="case"> <!-- expect TP02 -->
  <link name="link_aruco_right_base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="joint_aruco_right_base" type="fixed">
    <parent link="base_link"/><child link="link_aruco_right_base"/>
  </joint>
  <link name="link_aruco_shoulder"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="joint_aruco_shoulder" type="fixed">
    <parent link="link_lift"/><child link="link_aruco_shoulder"/>
  </joint>
</robot>
