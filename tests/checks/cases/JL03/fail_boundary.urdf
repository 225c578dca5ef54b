<?xml version="1.0"?>
<robot name="case">
  <!-- JL03 boundary: equal bounds however written -->
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="zero" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0" effort="10" velocity="1"/> <!-- expect JL03 -->
  </joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="written_differently" type="prismatic">
    <parent link="base"/><child link="l2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="-5e-1" effort="10" velocity="1"/> <!-- expect JL03 -->
  </joint>
</robot>
