<robot name="r">
  <link name="base"/>
  <link name="l">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.030001"/>
    </inertial>
  </link>
  <joint name="j" type="fixed"><parent link="base"/><child link="l"/></joint>
</robot>
