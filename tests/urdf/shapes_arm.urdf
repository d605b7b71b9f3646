<?xml version="1.0"?>
<!-- An arm with every kind of collision shape: a box body, a cylinder upper arm on a tilted shoulder,
     a mesh forearm (a hexagonal prism, tests/urdf/hex_prism.stl: circumradius 0.05 m about z, z 0 to
     0.3 m) and a sphere hand. -->
<robot name="shapes_arm">
  <link name="base_link">
    <collision><geometry><box size="0.3 0.3 0.1"/></geometry></collision>
  </link>
  <link name="upper_arm">
    <collision>
      <origin xyz="0 0 0.25"/>
      <geometry><cylinder radius="0.04" length="0.5"/></geometry>
    </collision>
  </link>
  <link name="forearm">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0.3"/>
      <geometry><mesh filename="package://aabb_body_filter/tests/urdf/hex_prism.stl"/></geometry>
    </collision>
  </link>
  <link name="hand">
    <collision><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="upper_arm"/>
    <origin xyz="0.1 0 0.05" rpy="0.3 0.4 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.5"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="wrist" type="fixed">
    <parent link="forearm"/>
    <child link="hand"/>
    <origin xyz="0 0 0.36"/>
  </joint>
</robot>
