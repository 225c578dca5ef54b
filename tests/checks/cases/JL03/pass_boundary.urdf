<?xml version="1.0"?>
<robot name="case">
  <!-- JL03 boundary: bounds that differ, however little, and mimic joints -->
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <!-- 1e-10 apart: a tiny range, but a range -->
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="nearly" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.3" upper="0.3000000001" effort="10" velocity="1"/>
  </joint>
  <!-- a mimic joint follows its source: equal bounds do not stop anything -->
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="source" type="revolute">
    <parent link="base"/><child link="l2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="l3"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="follower" type="revolute">
    <parent link="base"/><child link="l3"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.3" upper="0.3" effort="10" velocity="1"/>
    <mimic joint="source"/>
  </joint>
  <!-- one bound only is JL01's finding -->
  <link name="l4"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="half" type="revolute">
    <parent link="base"/><child link="l4"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" effort="10" velocity="1"/>
  </joint>
</robot>
