<robot name="r">
  <link name="base"/>
  <link name="l">
    <inertial><mass value="1"/><inertia ixx="0.00395833" ixy="0" ixz="0" iyy="0.00395833" iyz="0" izz="0.00125"/></inertial>
    <visual><geometry><cylinder radius="0.05" length="0.2"/></geometry></visual>
  </link>
  <joint name="j" type="revolute"><parent link="base"/><child link="l"/><axis xyz="0 0 1"/>
    <limit effort="10" velocity="1" lower="-1" upper="1"/></joint>
</robot>
