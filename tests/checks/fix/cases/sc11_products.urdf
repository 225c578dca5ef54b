<robot name="r">
  <link name="base"/>
  <link name="l"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"/></inertial></link>
  <joint name="j" type="fixed"><parent link="base"/><child link="l"/></joint>
</robot>
