<?xml version="1.0"?>
<!-- Names that try to start GitHub workflow commands (a newline, then ::error / ::add-mask::) and to
     drive the terminal (C1 CSI U+009B, an RTL override): every text output must escape them.
     The moving tip without an inertial gives `check` a finding that names it and its joint. -->
<robot name="evil&#10;::add-mask::robot">
  <link name="base&#10;::error file=README.md,line=1::pwned"/>
  <link name="tip&#x9b;31mRED&#x202e;txt.exe"/>
  <joint name="j1&#13;&#10;::warning::joint" type="revolute">
    <parent link="base&#10;::error file=README.md,line=1::pwned"/>
    <child link="tip&#x9b;31mRED&#x202e;txt.exe"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
