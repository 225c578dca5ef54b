<?xml version="1.0"?>
<robot name="case">
  <!-- JL02 boundary: lower > upper by the least amount, the absent bound counting as 0 -->
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <!-- lower above upper by 1e-12 -->
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="barely" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.500000000001" upper="0.5" effort="10" velocity="1"/> <!-- expect JL02 -->
  </joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="barely_prismatic" type="prismatic">
    <parent link="base"/><child link="l2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.249999999999" upper="-0.25" effort="10" velocity="1"/> <!-- expect JL02 -->
  </joint>
  <!-- an absent lower is 0, above upper -1e-9; an absent upper is 0, below lower 1e-9 -->
  <link name="l3"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="upper_negative" type="revolute">
    <parent link="base"/><child link="l3"/>
    <axis xyz="0 0 1"/>
    <limit upper="-1e-9" effort="10" velocity="1"/> <!-- expect JL02 -->
  </joint>
  <link name="l4"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="lower_positive" type="revolute">
    <parent link="base"/><child link="l4"/>
    <axis xyz="0 0 1"/>
    <limit lower="1e-9" effort="10" velocity="1"/> <!-- expect JL02 -->
  </joint>
</robot>
