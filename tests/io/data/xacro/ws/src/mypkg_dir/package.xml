<?xml version="1.0"?>
<package format="3">
  <name>mypkg</name>
  <version>0.0.1</version>
  <description>Test package whose folder name differs from its package name.</description>
  <maintainer email="robokin@example.com">robokin</maintainer>
  <license>MIT</license>
</package>
