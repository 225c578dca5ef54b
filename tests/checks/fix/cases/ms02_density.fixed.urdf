<robot name="r">
  <link name="base"/>
  <link name="l">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5708"/>
      <inertia ixx="0.00621774" ixy="0" ixz="0" iyy="0.00621774" iyz="0" izz="0.0019635"/>
    </inertial>
    <collision><geometry><cylinder radius="0.05" length="0.2"/></geometry></collision>
  </link>
  <joint name="j" type="revolute"><parent link="base"/><child link="l"/><axis xyz="0 0 1"/>
    <limit effort="10" velocity="1" lower="-1" upper="1"/></joint>
</robot>
