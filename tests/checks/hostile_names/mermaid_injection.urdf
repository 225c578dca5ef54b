<?xml version="1.0"?>
<!-- Names that try to add statements (a newline, then click and style) and HTML to the mermaid
     chart of `robokin tree -f mermaid`. -->
<robot name="m">
  <link name="base"/>
  <link name='a"]&#10;click l0 call alert(1)&#10;l9["x'/>
  <link name="&lt;img src=x onerror=alert(2)&gt;"/>
  <joint name='j"|&#10;style l0 fill:#f00&#10;l0 --&gt;|"k' type="fixed">
    <parent link="base"/><child link='a"]&#10;click l0 call alert(1)&#10;l9["x'/>
  </joint>
  <joint name="#quot;&lt;b&gt;`**md**`" type="fixed">
    <parent link="base"/><child link="&lt;img src=x onerror=alert(2)&gt;"/>
  </joint>
</robot>
