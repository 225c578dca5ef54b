<?xml version="1.0"?>
<!DOCTYPE robot [
  <!ENTITY secret SYSTEM "secret.txt">
  <!ENTITY passwd SYSTEM "file:///etc/passwd">
]>
<robot name="xxe">
  <link name="base">&secret;&passwd;</link>
  <joint name="j" type="fixed"><parent link="base"/><child link="&secret;"/></joint>
</robot>
