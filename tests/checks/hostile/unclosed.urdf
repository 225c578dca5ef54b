<robot name="unclosed">
  <link name="base">
    <visual>
</robot>
