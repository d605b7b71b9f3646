<?xml version="1.0"?>
<!-- A box body with one leg (cylinder, 0.3 m) hinged about y at x = 0.2, and a ball on top. -->
<robot name="one_leg">
  <link name="base_link">
    <collision>
      <geometry><box size="0.4 0.2 0.1"/></geometry>
    </collision>
  </link>
  <link name="leg">
    <collision>
      <origin xyz="0 0 -0.15"/>
      <geometry><cylinder radius="0.02" length="0.3"/></geometry>
    </collision>
  </link>
  <link name="head">
    <collision>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <link name="foot"/>
  <joint name="hip" type="revolute">
    <parent link="base_link"/>
    <child link="leg"/>
    <origin xyz="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.2" upper="3.2" effort="1" velocity="1"/>
  </joint>
  <joint name="neck" type="fixed">
    <parent link="base_link"/>
    <child link="head"/>
    <origin xyz="0 0 0.1"/>
  </joint>
  <joint name="ankle" type="fixed">
    <parent link="leg"/>
    <child link="foot"/>
    <origin xyz="0 0 -0.3"/>
  </joint>
</robot>
