<?xml version="1.0"?>
<!DOCTYPE robot SYSTEM "http://127.0.0.1:9/evil.dtd">
<robot name="net"><link name="base"/></robot>
