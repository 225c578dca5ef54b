<?xml version="1.0"?>
<!-- a bytes path without map: YAML's !!binary gives bytes of the secret's absolute path -->
<robot name="yaml_bytes" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="${xacro.load_yaml(xacro.load_yaml('paths.yaml').secret)}"/>
</robot>
