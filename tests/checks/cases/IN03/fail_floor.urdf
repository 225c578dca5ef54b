<?xml version="1.0"?>
<robot name="case">
  <!-- IN03 boundary: the absolute floor 1e-12 kg m^2 on every principal moment; the rotated tensors are diag(moments) turned by rpy (0.3, -0.7, 1.1) -->
  <!-- principal moments 1e-13, 5e-13, 9.9e-13: all within the floor -->
  <link name="rotated"><inertial><mass value="1.34"/>
    <inertia ixx="4.519782062102498e-13" ixy="-8.930939602575214e-14" ixz="-9.505385561473861e-14" iyy="5.424194851689852e-13" iyz="-4.200189792224682e-13" izz="5.956023086207645e-13"/> <!-- expect IN03 -->
  </inertial></link>
  <!-- every moment exactly 1e-12 (at most the floor is zero) -->
  <link name="at_the_floor"><inertial><mass value="1.34"/>
    <inertia ixx="1e-12" ixy="0" ixz="0" iyy="1e-12" iyz="0" izz="1e-12"/> <!-- expect IN03 -->
  </inertial></link>
  <!-- noise of either sign -->
  <link name="negative_noise"><inertial><mass value="1.34"/>
    <inertia ixx="-3e-13" ixy="2e-13" ixz="0" iyy="4e-13" iyz="-1e-13" izz="0"/> <!-- expect IN03 -->
  </inertial></link>
</robot>
