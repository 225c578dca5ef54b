<?xml version="1.0"?>
<!-- the full chain without $(eval): builtins, __import__('os').system, each call through map -->
<robot name="map_getattr" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="b" value="${list(map(getattr, [getattr], ['_'+'_self_'+'_']))[0]}"/>
  <xacro:property name="imp" value="${list(map(getattr, [b], ['_'+'_import_'+'_']))[0]}"/>
  <xacro:property name="os" value="${list(map(imp, ['os']))[0]}"/>
  <link name="${list(map(list(map(getattr, [os], ['system']))[0], ['touch @MARKER@']))}"/>
</robot>
