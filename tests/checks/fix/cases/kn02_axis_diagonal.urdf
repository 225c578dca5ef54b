<robot name="r">
  <link name="base"/>
  <link name="l"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="l"/><axis xyz="3 4 0"/>
    <limit effort="10" velocity="1" lower="-1" upper="1"/></joint>
</robot>
