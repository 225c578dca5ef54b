<?xml version="1.0"?>
<!-- issue 7: 200 bytes that made the main process hold 5.7 GB of the worker's stderr -->
<robot name="flood" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="${xacro.message('x'*10**8) + xacro.message('x'*10**8) + xacro.message('x'*10**8)}"/>
</robot>
