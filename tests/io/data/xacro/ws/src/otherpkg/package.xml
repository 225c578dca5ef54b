<?xml version="1.0"?>
<package format="3">
  <name>otherpkg</name>
  <version>0.0.1</version>
  <description>Sibling test package found by the upward search.</description>
  <maintainer email="robokin@example.com">robokin</maintainer>
  <license>MIT</license>
</package>
