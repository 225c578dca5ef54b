<?xml version="1.0"?>
<robot name="case">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial>
    <collision><geometry><box size="1 1 1"/></geometry>
      <drake:proximity_properties><drake:mu_static value="1"/></drake:proximity_properties> <!-- expect XML07 -->
    </collision>
  </link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1" sim:acceleration="2"/> <!-- expect XML07 -->
  </joint>
</robot>
