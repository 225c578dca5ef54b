<?xml version="1.0"?>
<!-- issue 7: a bytes path passed the folder check as "b'...'", and any file named package.xml
     passed the audit hook; evil/package.xml is a symlink to a secret outside the folder -->
<robot name="${xacro.load_yaml(list(map(str.encode, [xacro.abs_filename('evil/package.xml')]))[0])}"
       xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"/>
</robot>
