<?xml version="1.0"?>
<robot name="case">
  <!-- IN03 boundary: a small body's tensor is small, not zero: a 1 g bead of radius 1.6 mm has
       2/5 m r^2 = 1e-9 kg m^2 about every axis -->
  <link name="bead"><inertial><mass value="0.001"/>
    <inertia ixx="1e-9" ixy="0" ixz="0" iyy="1e-9" iyz="0" izz="1e-9"/>
  </inertial></link>
  <!-- massless: nothing to rotate (MS02 judges moving links without mass) -->
  <link name="frame"><inertial><mass value="0"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
  </inertial></link>
</robot>
