<?xml version="1.0"?>
<robot name="case">
  <!-- IN04 compares the principal moments, not the diagonal: the tensor is rotated -->
  <!-- principal moments 1e-6, 0.5, 0.99: ratio 0.99e6, under max_ratio 1e6 (the diagonal alone shows ~1.3) -->
  <link name="body0"><inertial><mass value="1"/>
    <inertia ixx="0.4399423222665078" ixy="-0.11295701523774336" ixz="-0.1174034408857833" iyy="0.49595759695128666" iyz="-0.4639305427192555" izz="0.554101080782205"/>
  </inertial></link>
</robot>
