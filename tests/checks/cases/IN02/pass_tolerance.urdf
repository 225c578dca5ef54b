<?xml version="1.0"?>
<robot name="case">
  <!-- Drake's tolerance is 10 eps max(1, trace/2). Each tensor is diag(moments) rotated by rpy (0.3, -0.7, 1.1), so no entry shows the moments; margins are in units of that tolerance (checked exactly in tests/checks/test_rules_boundaries.py) -->
  <!-- smallest moment -0.6 tol (floor 10 eps): semidefinite within the tolerance -->
  <link name="body0"><inertial><mass value="1"/>
    <inertia ixx="0.008797646747431432" ixy="-0.002310887337050634" ixz="-0.0022926810864870987" iyy="0.007683039170304166" iyz="-0.00688478157551065" izz="0.008519314082263061"/>
  </inertial></link>
  <!-- smallest moment -0.4 tol (tol = 10 eps trace/2 = 1.4e-13) -->
  <link name="body1"><inertial><mass value="1"/>
    <inertia ixx="43.989480914968055" ixy="-11.500538453247113" ixz="-11.521105642007578" iyy="40.744470305951374" iyz="-36.91748919137907" izz="45.26604877908046"/>
  </inertial></link>
</robot>
