<?xml version="1.0" encoding="UTF-8"?>
<!-- Semantically broken but syntactically valid: everything here must be kept as written
     (for `robokin check` to report), and written back unchanged. Written for robokin's tests. -->
<robot name="odd" xmlns:ext="http://example.com/ext" ext:vendor="acme" colour="green">
  <gazebo><static>true</static></gazebo>
  <link name="base" ext:id="7" note="a &amp; b &lt;c&gt; &quot;q&quot;">
    <inertial kind="lumped">
      <mass value="0" unit="kg"><provenance>guessed</provenance></mass>
      <inertia ixx="-1" iyy="0" izz="0" ixy="0" ixz="0" iyz="0" tag="neg"/>
      <inertia ixx="2"/>
      <note>second inertia is kept verbatim</note>
    </inertial>
    <inertial><mass value="3"/></inertial>
    <visual>
      <geometry>
        <box size="1 1 1"/>
        <sphere radius="0.5"/>
        <capsule radius="0.1" length="0.2"/>
      </geometry>
      <material><color rgba="0.5 0.5 0.5 1" space="srgb"/><texture/></material>
    </visual>
    <collision><geometry/></collision>
    <self_collision_checking/>
  </link>
  <link name="base"/>
  <link/>
  <link name="tip">
    <inertial><mass/></inertial>
  </link>
  <joint name="j1" type="hinge" ext:x="1">
    <child link="tip" side="right"><why>child before parent</why></child>
    <extension/>
    <parent link="base" side="left"/>
    <axis xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <mimic joint="ghost"/>
  </joint>
  <joint type="fixed">
    <parent link="nowhere"/>
    <child/>
  </joint>
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <transmission name="t"><type>x</type></transmission>
  <link name="after_transmission"/>
</robot>
