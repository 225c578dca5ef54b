<?xml version="1.0"?>
<robot name="case">
  <!-- Drake's tolerance is 10 eps max(1, trace/2). Each tensor is diag(moments) rotated by rpy (0.3, -0.7, 1.1), so no entry shows the moments; margins are in units of that tolerance (checked exactly in tests/checks/test_rules_boundaries.py) -->
  <!-- a + b - c = -1.6 tol (floor 10 eps): outside the tolerance -->
  <link name="body0"><inertial><mass value="1"/>
    <inertia ixx="0.01000249435562021" ixy="0.0001077964640090246" ixz="-0.00011540041914716434" iyy="0.014658548908856612" iyz="-0.004987162627659206" izz="0.015338956735526718"/> <!-- expect IN01 -->
  </inertial></link>
  <!-- a + b - c = -1.6 tol (tol = 10 eps trace/2 = 2.2e-13) -->
  <link name="body1"><inertial><mass value="1"/>
    <inertia ixx="57.60277656172381" ixy="-4.298385282073674" ixz="-4.931563430414975" iyy="69.34172506717461" iyz="-28.731051033992607" izz="73.05549837110188"/> <!-- expect IN01 -->
  </inertial></link>
</robot>
