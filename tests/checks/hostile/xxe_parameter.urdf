<?xml version="1.0"?>
<!DOCTYPE robot [
  <!ENTITY % remote SYSTEM "secret.txt">
  %remote;
]>
<robot name="xxe_param"><link name="base"/></robot>
