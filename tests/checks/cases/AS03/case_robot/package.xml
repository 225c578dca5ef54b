<?xml version="1.0"?>
<package format="3"><name>case_robot</name><version>0.0.0</version><description>test package</description><maintainer email="a@b.c">a</maintainer><license>MIT</license></package>
