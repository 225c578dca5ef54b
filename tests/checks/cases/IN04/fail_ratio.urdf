<?xml version="1.0"?>
<robot name="case">
  <!-- IN04 compares the principal moments, not the diagonal: the tensor is rotated -->
  <!-- principal moments 1e-6, 0.5, 1.01: ratio 1.01e6, over max_ratio 1e6 (the diagonal alone shows ~1.3) -->
  <link name="body0"><inertial><mass value="1"/>
    <inertia ixx="0.43994731097774825" ixy="-0.11274142230972539" ixz="-0.11763424172407755" iyy="0.5052746947689966" iyz="-0.47390486797457043" izz="0.5647789942532547"/> <!-- expect IN04 -->
  </inertial></link>
  <!-- a zero smallest moment: the ratio is infinite -->
  <link name="rod"><inertial><mass value="1"/>
    <inertia ixx="0.5" ixy="0" ixz="0" iyy="0.5" iyz="0" izz="0"/> <!-- expect IN04 -->
  </inertial></link>
</robot>
