<robot name="r">
  <link name="base"/>
  <link name="l">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.0100004" ixy="0" ixz="0" iyy="0.0200004" iyz="0" izz="0.0300006"/>
    </inertial>
  </link>
  <joint name="j" type="fixed"><parent link="base"/><child link="l"/></joint>
</robot>
