<?xml version="1.0"?>
<robot name="case">
  <!-- GE01 boundary: zero, signed zero and the least negative size, on every solid -->
  <link name="negative_box">
    <collision><geometry>
      <box size="1 -1e-9 1"/> <!-- expect GE01 -->
    </geometry></collision>
  </link>
  <link name="minus_zero_box">
    <visual><geometry>
      <box size="-0 1 1"/> <!-- expect GE01 -->
    </geometry></visual>
  </link>
  <link name="flat_cylinder">
    <collision><geometry>
      <cylinder radius="0.1" length="0"/> <!-- expect GE01 -->
    </geometry></collision>
  </link>
  <link name="thin_cylinder">
    <collision><geometry>
      <cylinder radius="-1e-9" length="1"/> <!-- expect GE01 -->
    </geometry></collision>
  </link>
  <link name="point">
    <visual><geometry>
      <sphere radius="0"/> <!-- expect GE01 -->
    </geometry></visual>
  </link>
</robot>
