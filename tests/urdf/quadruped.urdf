<?xml version="1.0"?>
<!-- A quadruped in the spirit of the common 12-joint ones: a trunk, four legs of hip, thigh and calf,
     and a lidar on the front of the trunk, 2 cm in front of its face padded by 2.5 cm: the front
     hips are 7 cm from it. -->
<robot name="quadruped">
  <link name="base_link">
    <collision><geometry><box size="0.5 0.24 0.11"/></geometry></collision>
  </link>
  <link name="lidar_link">
    <collision><geometry><cylinder radius="0.035" length="0.05"/></geometry></collision>
  </link>
  <joint name="lidar_joint" type="fixed">
    <parent link="base_link"/><child link="lidar_link"/>
    <origin xyz="0.295 0 0.0" rpy="0 0 0"/>
  </joint>
  <link name="fl_hip">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.04" length="0.07"/></geometry></collision>
  </link>
  <joint name="fl_hip_joint" type="revolute">
    <parent link="base_link"/><child link="fl_hip"/>
    <origin xyz="0.22 0.12 -0.01" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="30" velocity="10"/>
  </joint>
  <link name="fl_thigh">
    <collision><origin xyz="0 0 -0.11" rpy="0 0 0"/><geometry><box size="0.05 0.035 0.22"/></geometry></collision>
  </link>
  <joint name="fl_thigh_joint" type="revolute">
    <parent link="fl_hip"/><child link="fl_thigh"/>
    <origin xyz="0 0.06 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="30" velocity="10"/>
  </joint>
  <link name="fl_calf">
    <collision><origin xyz="0 0 -0.11" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.22"/></geometry></collision>
  </link>
  <joint name="fl_calf_joint" type="revolute">
    <parent link="fl_thigh"/><child link="fl_calf"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="0" effort="30" velocity="10"/>
  </joint>
  <link name="fl_foot">
    <collision><geometry><sphere radius="0.022"/></geometry></collision>
  </link>
  <joint name="fl_foot_joint" type="fixed">
    <parent link="fl_calf"/><child link="fl_foot"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/>
  </joint>
  <link name="fr_hip">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.04" length="0.07"/></geometry></collision>
  </link>
  <joint name="fr_hip_joint" type="revolute">
    <parent link="base_link"/><child link="fr_hip"/>
    <origin xyz="0.22 -0.12 -0.01" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="30" velocity="10"/>
  </joint>
  <link name="fr_thigh">
    <collision><origin xyz="0 0 -0.11" rpy="0 0 0"/><geometry><box size="0.05 0.035 0.22"/></geometry></collision>
  </link>
  <joint name="fr_thigh_joint" type="revolute">
    <parent link="fr_hip"/><child link="fr_thigh"/>
    <origin xyz="0 -0.06 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="30" velocity="10"/>
  </joint>
  <link name="fr_calf">
    <collision><origin xyz="0 0 -0.11" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.22"/></geometry></collision>
  </link>
  <joint name="fr_calf_joint" type="revolute">
    <parent link="fr_thigh"/><child link="fr_calf"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="0" effort="30" velocity="10"/>
  </joint>
  <link name="fr_foot">
    <collision><geometry><sphere radius="0.022"/></geometry></collision>
  </link>
  <joint name="fr_foot_joint" type="fixed">
    <parent link="fr_calf"/><child link="fr_foot"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/>
  </joint>
  <link name="rl_hip">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.04" length="0.07"/></geometry></collision>
  </link>
  <joint name="rl_hip_joint" type="revolute">
    <parent link="base_link"/><child link="rl_hip"/>
    <origin xyz="-0.22 0.12 -0.01" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="30" velocity="10"/>
  </joint>
  <link name="rl_thigh">
    <collision><origin xyz="0 0 -0.11" rpy="0 0 0"/><geometry><box size="0.05 0.035 0.22"/></geometry></collision>
  </link>
  <joint name="rl_thigh_joint" type="revolute">
    <parent link="rl_hip"/><child link="rl_thigh"/>
    <origin xyz="0 0.06 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="30" velocity="10"/>
  </joint>
  <link name="rl_calf">
    <collision><origin xyz="0 0 -0.11" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.22"/></geometry></collision>
  </link>
  <joint name="rl_calf_joint" type="revolute">
    <parent link="rl_thigh"/><child link="rl_calf"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="0" effort="30" velocity="10"/>
  </joint>
  <link name="rl_foot">
    <collision><geometry><sphere radius="0.022"/></geometry></collision>
  </link>
  <joint name="rl_foot_joint" type="fixed">
    <parent link="rl_calf"/><child link="rl_foot"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/>
  </joint>
  <link name="rr_hip">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.04" length="0.07"/></geometry></collision>
  </link>
  <joint name="rr_hip_joint" type="revolute">
    <parent link="base_link"/><child link="rr_hip"/>
    <origin xyz="-0.22 -0.12 -0.01" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="30" velocity="10"/>
  </joint>
  <link name="rr_thigh">
    <collision><origin xyz="0 0 -0.11" rpy="0 0 0"/><geometry><box size="0.05 0.035 0.22"/></geometry></collision>
  </link>
  <joint name="rr_thigh_joint" type="revolute">
    <parent link="rr_hip"/><child link="rr_thigh"/>
    <origin xyz="0 -0.06 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="30" velocity="10"/>
  </joint>
  <link name="rr_calf">
    <collision><origin xyz="0 0 -0.11" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.22"/></geometry></collision>
  </link>
  <joint name="rr_calf_joint" type="revolute">
    <parent link="rr_thigh"/><child link="rr_calf"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="0" effort="30" velocity="10"/>
  </joint>
  <link name="rr_foot">
    <collision><geometry><sphere radius="0.022"/></geometry></collision>
  </link>
  <joint name="rr_foot_joint" type="fixed">
    <parent link="rr_calf"/><child link="rr_foot"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/>
  </joint>
</robot>
