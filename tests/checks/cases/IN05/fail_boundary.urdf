<?xml version="1.0"?>
<robot name="case">
  <!-- IN05 boundary, default factor 10: a 0.1 x 0.1 x 0.3 m box at 1.2 kg has ixx = iyy = 0.01 and izz = 0.002 kg m^2 -->
  <!-- ixx 10.5x the box's -->
  <link name="big"><inertial><mass value="1.2"/>
    <inertia ixx="0.105" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/> <!-- expect IN05 -->
  </inertial>
    <collision><geometry><box size="0.1 0.1 0.3"/></geometry></collision>
  </link>
  <!-- ixx 1/10.5 of the box's -->
  <link name="small"><inertial><mass value="1.2"/>
    <inertia ixx="0.0009523809523809524" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/> <!-- expect IN05 -->
  </inertial>
    <collision><geometry><box size="0.1 0.1 0.3"/></geometry></collision>
  </link>
  <!-- izz 20x off, and the expected izz is 12% of the largest moment: judged -->
  <link name="judged"><inertial><mass value="1.2"/>
    <inertia ixx="0.10638297872340424" ixy="0" ixz="0" iyy="0.10638297872340424" iyz="0" izz="0.25531914893617014"/> <!-- expect IN05 -->
  </inertial>
    <collision><geometry><box size="0.25264557631995566 0.25264557631995566 1"/></geometry></collision>
  </link>
</robot>
