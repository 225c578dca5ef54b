<?xml version="1.0"?>
<robot name="case">
  <!-- IN03 boundary: the absolute floor 1e-12 kg m^2 on every principal moment; the rotated tensors are diag(moments) turned by rpy (0.3, -0.7, 1.1) -->
  <!-- principal moments 0, 0, 1.2e-12: one moment above the floor (IN04's to judge) -->
  <link name="rotated"><inertial><mass value="1.34"/>
    <inertia ixx="2.9932267442559183e-16" ixy="1.2935575681078391e-14" ixz="-1.3848050297654833e-14" iyy="5.59025869062595e-13" iyz="-5.984595153188921e-13" izz="6.406748082629788e-13"/>
  </inertial></link>
  <!-- izz 1.01e-12 -->
  <link name="just_above"><inertial><mass value="1.34"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="1.01e-12"/>
  </inertial></link>
  <!-- principal moments -1.2e-12, 0, 0: beyond the floor on the negative side (IN02's to judge) -->
  <link name="negative"><inertial><mass value="1.34"/>
    <inertia ixx="-1.444320516454212e-13" ixy="-2.837742682865774e-13" ixz="-2.6819770522958865e-13" iyy="-5.575482340947231e-13" iyz="-5.269440314017618e-13" izz="-4.980197142598553e-13"/>
  </inertial></link>
</robot>
