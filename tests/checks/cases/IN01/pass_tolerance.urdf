<?xml version="1.0"?>
<robot name="case">
  <!-- Drake's tolerance is 10 eps max(1, trace/2). Each tensor is diag(moments) rotated by rpy (0.3, -0.7, 1.1), so no entry shows the moments; margins are in units of that tolerance (checked exactly in tests/checks/test_rules_boundaries.py) -->
  <!-- a + b - c = -0.6 tol (floor 10 eps): within the tolerance -->
  <link name="body0"><inertial><mass value="1"/>
    <inertia ixx="0.01000249435562021" ixy="0.00010779646400900065" ixz="-0.0001154004191471387" iyy="0.014658548908855576" iyz="-0.004987162627658097" izz="0.015338956735525532"/>
  </inertial></link>
  <!-- a + b - c = -0.4 tol (tol = 10 eps trace/2 = 2.2e-13) -->
  <link name="body1"><inertial><mass value="1"/>
    <inertia ixx="57.60277656172381" ixy="-4.298385282073677" ixz="-4.931563430414972" iyy="69.34172506717448" iyz="-28.731051033992472" izz="73.05549837110173"/>
  </inertial></link>
</robot>
