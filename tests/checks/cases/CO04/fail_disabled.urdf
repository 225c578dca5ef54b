<?xml version="1.0"?>
<robot name="co04_fail">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <link name="arm"><collision><origin xyz="0.3 0 0"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/><limit lower="-3.1" upper="3.1" effort="1" velocity="1"/></joint>
  <link name="tool"><collision><origin xyz="-0.3 0 0"/><geometry><sphere radius="0.08"/></geometry></collision></link>
  <joint name="j2" type="revolute"><parent link="base"/><child link="tool"/><axis xyz="0 0 1"/><limit lower="-3.1" upper="3.1" effort="1" velocity="1"/></joint>
  <link name="far"><collision><origin xyz="5 0 0"/><geometry><sphere radius="0.1"/></geometry></collision></link>
  <joint name="jf" type="fixed"><parent link="base"/><child link="far"/></joint>
</robot>
