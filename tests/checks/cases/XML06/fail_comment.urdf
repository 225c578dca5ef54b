<!-- generated -->
<?xml version="1.0" ?> <!-- expect XML06 -->
<robot name="case">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial></link>
</robot>
