<?xml version="1.0"?>
<!-- a rod with no moment about its own axis: MuJoCo refuses "inertia must have positive eigenvalues" -->
<robot name="r">
  <link name="base"/>
  <link name="rod">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="j" type="revolute">
    <parent link="base"/><child link="rod"/>
    <axis xyz="1 0 0"/>
    <limit effort="1" velocity="1" lower="-1" upper="1"/>
  </joint>
</robot>
