<?xml version="1.0"?>
<robot name="case">
  <!-- Drake's tolerance is 10 eps max(1, trace/2). Each tensor is diag(moments) rotated by rpy (0.3, -0.7, 1.1), so no entry shows the moments; margins are in units of that tolerance (checked exactly in tests/checks/test_rules_boundaries.py) -->
  <!-- smallest moment -1.6 tol (floor 10 eps): not semidefinite -->
  <link name="body0"><inertial><mass value="1"/>
    <inertia ixx="0.008797646747431165" ixy="-0.002310887337051159" ixz="-0.002292681086487595" iyy="0.007683039170303134" iyz="-0.006884781575511626" izz="0.008519314082262138"/> <!-- expect IN02 -->
  </inertial></link>
  <!-- smallest moment -1.6 tol (tol = 10 eps trace/2 = 1.4e-13) -->
  <link name="body1"><inertial><mass value="1"/>
    <inertia ixx="43.989480914968034" ixy="-11.500538453247156" ixz="-11.521105642007617" iyy="40.744470305951296" iyz="-36.91748919137915" izz="45.266048779080386"/> <!-- expect IN02 -->
  </inertial></link>
</robot>
