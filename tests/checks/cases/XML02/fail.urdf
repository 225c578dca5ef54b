<?xml version="1.0"?>
<!DOCTYPE robot [<!ENTITY len "0.5">]> <!-- expect XML02 -->
<robot name="case">
  <link name="base"/>
</robot>
