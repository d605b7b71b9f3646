<?xml version="1.0"?>
<!-- A base with a lidar above it and an arm swinging about z beneath the lidar: a cylinder upper arm
     and a box hand, 0.7 m out, whose tip moves at about 2 m/s at the fastest. -->
<robot name="swinging_arm">
  <link name="base_link">
    <collision><origin xyz="0 0 0.1"/><geometry><box size="0.4 0.4 0.2"/></geometry></collision>
  </link>
  <link name="lidar_link"/>
  <link name="arm">
    <collision>
      <origin xyz="0.35 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.04" length="0.5"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.65 0 0"/>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
    </collision>
  </link>
  <joint name="lidar_mount" type="fixed">
    <parent link="base_link"/>
    <child link="lidar_link"/>
    <origin xyz="0 0 0.45"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="arm"/>
    <origin xyz="0 0 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="4"/>
  </joint>
</robot>
