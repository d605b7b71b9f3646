<?xml version="1.0"?>
<!-- A hexapod in the spirit of L4XZ: a body, six legs of coxa, femur and tibia, and a head
     with pan and tilt joints carrying a lidar. Every link has collision geometry. -->
<robot name="hexapod">
  <material name="body"><color rgba="0.3 0.3 0.35 1"/></material>
  <material name="leg"><color rgba="0.8 0.5 0.1 1"/></material>
  <material name="head"><color rgba="0.2 0.5 0.8 1"/></material>
  <link name="base_link">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.44 0.26 0.08"/></geometry><material name="body"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.44 0.26 0.08"/></geometry></collision>
  </link>
  <link name="fl_coxa">
    <visual><origin xyz="0.025 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.022" length="0.05"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0.025 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.022" length="0.05"/></geometry></collision>
  </link>
  <link name="fl_femur">
    <visual><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.03 0.03"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.03 0.03"/></geometry></collision>
  </link>
  <link name="fl_tibia">
    <visual><origin xyz="0 0 -0.075" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.15"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0 0 -0.075" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.15"/></geometry></collision>
  </link>
  <link name="fl_foot">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.018"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.018"/></geometry></collision>
  </link>
  <joint name="fl_coxa_joint" type="revolute">
    <parent link="base_link"/>
    <child link="fl_coxa"/>
    <origin xyz="0.2 0.12 0" rpy="0 0 0.7853982"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="fl_femur_joint" type="revolute">
    <parent link="fl_coxa"/>
    <child link="fl_femur"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="fl_tibia_joint" type="revolute">
    <parent link="fl_femur"/>
    <child link="fl_tibia"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="fl_foot_joint" type="fixed">
    <parent link="fl_tibia"/>
    <child link="fl_foot"/>
    <origin xyz="0 0 -0.15" rpy="0 0 0"/>
  </joint>
  <link name="ml_coxa">
    <visual><origin xyz="0.025 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.022" length="0.05"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0.025 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.022" length="0.05"/></geometry></collision>
  </link>
  <link name="ml_femur">
    <visual><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.03 0.03"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.03 0.03"/></geometry></collision>
  </link>
  <link name="ml_tibia">
    <visual><origin xyz="0 0 -0.075" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.15"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0 0 -0.075" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.15"/></geometry></collision>
  </link>
  <link name="ml_foot">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.018"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.018"/></geometry></collision>
  </link>
  <joint name="ml_coxa_joint" type="revolute">
    <parent link="base_link"/>
    <child link="ml_coxa"/>
    <origin xyz="0.0 0.15 0" rpy="0 0 1.5707963"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="ml_femur_joint" type="revolute">
    <parent link="ml_coxa"/>
    <child link="ml_femur"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="ml_tibia_joint" type="revolute">
    <parent link="ml_femur"/>
    <child link="ml_tibia"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="ml_foot_joint" type="fixed">
    <parent link="ml_tibia"/>
    <child link="ml_foot"/>
    <origin xyz="0 0 -0.15" rpy="0 0 0"/>
  </joint>
  <link name="rl_coxa">
    <visual><origin xyz="0.025 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.022" length="0.05"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0.025 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.022" length="0.05"/></geometry></collision>
  </link>
  <link name="rl_femur">
    <visual><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.03 0.03"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.03 0.03"/></geometry></collision>
  </link>
  <link name="rl_tibia">
    <visual><origin xyz="0 0 -0.075" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.15"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0 0 -0.075" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.15"/></geometry></collision>
  </link>
  <link name="rl_foot">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.018"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.018"/></geometry></collision>
  </link>
  <joint name="rl_coxa_joint" type="revolute">
    <parent link="base_link"/>
    <child link="rl_coxa"/>
    <origin xyz="-0.2 0.12 0" rpy="0 0 2.3561945"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="rl_femur_joint" type="revolute">
    <parent link="rl_coxa"/>
    <child link="rl_femur"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="rl_tibia_joint" type="revolute">
    <parent link="rl_femur"/>
    <child link="rl_tibia"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="rl_foot_joint" type="fixed">
    <parent link="rl_tibia"/>
    <child link="rl_foot"/>
    <origin xyz="0 0 -0.15" rpy="0 0 0"/>
  </joint>
  <link name="fr_coxa">
    <visual><origin xyz="0.025 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.022" length="0.05"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0.025 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.022" length="0.05"/></geometry></collision>
  </link>
  <link name="fr_femur">
    <visual><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.03 0.03"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.03 0.03"/></geometry></collision>
  </link>
  <link name="fr_tibia">
    <visual><origin xyz="0 0 -0.075" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.15"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0 0 -0.075" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.15"/></geometry></collision>
  </link>
  <link name="fr_foot">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.018"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.018"/></geometry></collision>
  </link>
  <joint name="fr_coxa_joint" type="revolute">
    <parent link="base_link"/>
    <child link="fr_coxa"/>
    <origin xyz="0.2 -0.12 0" rpy="0 0 -0.7853982"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="fr_femur_joint" type="revolute">
    <parent link="fr_coxa"/>
    <child link="fr_femur"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="fr_tibia_joint" type="revolute">
    <parent link="fr_femur"/>
    <child link="fr_tibia"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="fr_foot_joint" type="fixed">
    <parent link="fr_tibia"/>
    <child link="fr_foot"/>
    <origin xyz="0 0 -0.15" rpy="0 0 0"/>
  </joint>
  <link name="mr_coxa">
    <visual><origin xyz="0.025 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.022" length="0.05"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0.025 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.022" length="0.05"/></geometry></collision>
  </link>
  <link name="mr_femur">
    <visual><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.03 0.03"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.03 0.03"/></geometry></collision>
  </link>
  <link name="mr_tibia">
    <visual><origin xyz="0 0 -0.075" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.15"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0 0 -0.075" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.15"/></geometry></collision>
  </link>
  <link name="mr_foot">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.018"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.018"/></geometry></collision>
  </link>
  <joint name="mr_coxa_joint" type="revolute">
    <parent link="base_link"/>
    <child link="mr_coxa"/>
    <origin xyz="0.0 -0.15 0" rpy="0 0 -1.5707963"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="mr_femur_joint" type="revolute">
    <parent link="mr_coxa"/>
    <child link="mr_femur"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="mr_tibia_joint" type="revolute">
    <parent link="mr_femur"/>
    <child link="mr_tibia"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="mr_foot_joint" type="fixed">
    <parent link="mr_tibia"/>
    <child link="mr_foot"/>
    <origin xyz="0 0 -0.15" rpy="0 0 0"/>
  </joint>
  <link name="rr_coxa">
    <visual><origin xyz="0.025 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.022" length="0.05"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0.025 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.022" length="0.05"/></geometry></collision>
  </link>
  <link name="rr_femur">
    <visual><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.03 0.03"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.12 0.03 0.03"/></geometry></collision>
  </link>
  <link name="rr_tibia">
    <visual><origin xyz="0 0 -0.075" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.15"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0 0 -0.075" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.15"/></geometry></collision>
  </link>
  <link name="rr_foot">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.018"/></geometry><material name="leg"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.018"/></geometry></collision>
  </link>
  <joint name="rr_coxa_joint" type="revolute">
    <parent link="base_link"/>
    <child link="rr_coxa"/>
    <origin xyz="-0.2 -0.12 0" rpy="0 0 -2.3561945"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="rr_femur_joint" type="revolute">
    <parent link="rr_coxa"/>
    <child link="rr_femur"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="rr_tibia_joint" type="revolute">
    <parent link="rr_femur"/>
    <child link="rr_tibia"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="rr_foot_joint" type="fixed">
    <parent link="rr_tibia"/>
    <child link="rr_foot"/>
    <origin xyz="0 0 -0.15" rpy="0 0 0"/>
  </joint>
  <link name="head_pan_link">
    <visual><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><cylinder radius="0.03" length="0.04"/></geometry><material name="head"/></visual>
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><cylinder radius="0.03" length="0.04"/></geometry></collision>
  </link>
  <link name="head_link">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.09 0.12 0.06"/></geometry><material name="head"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.09 0.12 0.06"/></geometry></collision>
  </link>
  <link name="lidar_link">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.05"/></geometry><material name="head"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.05"/></geometry></collision>
  </link>
  <joint name="head_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="head_pan_link"/>
    <origin xyz="0.17 0 0.04" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="5"/>
  </joint>
  <joint name="head_tilt_joint" type="revolute">
    <parent link="head_pan_link"/>
    <child link="head_link"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="10" velocity="5"/>
  </joint>
  <joint name="lidar_joint" type="fixed">
    <parent link="head_link"/>
    <child link="lidar_link"/>
    <origin xyz="0 0 0.055" rpy="0 0 0"/>
  </joint>
</robot>
