<?xml version="1.0"?>
<robot name="case">
  <!-- IN05 boundary, default factor 10: a 0.1 x 0.1 x 0.3 m box at 1.2 kg has ixx = iyy = 0.01 and izz = 0.002 kg m^2 -->
  <!-- ixx 9.5x the box's -->
  <link name="big"><inertial><mass value="1.2"/>
    <inertia ixx="0.095" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/>
  </inertial>
    <collision><geometry><box size="0.1 0.1 0.3"/></geometry></collision>
  </link>
  <!-- ixx 1/9.5 of the box's -->
  <link name="small"><inertial><mass value="1.2"/>
    <inertia ixx="0.0010526315789473684" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/>
  </inertial>
    <collision><geometry><box size="0.1 0.1 0.3"/></geometry></collision>
  </link>
  <!-- izz 20x off, but the expected izz is 8% of the largest moment: a thin axis, not judged -->
  <link name="thin"><inertial><mass value="1.2"/>
    <inertia ixx="0.10416666666666667" ixy="0" ixz="0" iyy="0.10416666666666667" iyz="0" izz="0.16666666666666666"/>
  </inertial>
    <collision><geometry><box size="0.2041241452319315 0.2041241452319315 1"/></geometry></collision>
  </link>
</robot>
