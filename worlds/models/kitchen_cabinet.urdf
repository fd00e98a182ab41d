<?xml version="1.0"?>
<!-- Kitchen base cabinet, 600 mm wide, 550 mm deep, 900 mm tall, front facing
     +x. Its drawer (z 0.455 to 0.615 m, above a horizontal laser's plane at
     0.357 m and below the robot's top) slides out along +x by up to 0.40 m. -->
<robot name="kitchen_cabinet">
  <material name="cabinet_white"><color rgba="0.93 0.92 0.88 1"/></material>
  <material name="countertop"><color rgba="0.25 0.22 0.20 1"/></material>
  <material name="steel"><color rgba="0.8 0.8 0.82 1"/></material>

  <link name="carcass">
    <visual><origin xyz="0 0.29 0.45"/><geometry><box size="0.55 0.02 0.9"/></geometry><material name="cabinet_white"/></visual>
    <visual><origin xyz="0 -0.29 0.45"/><geometry><box size="0.55 0.02 0.9"/></geometry><material name="cabinet_white"/></visual>
    <visual><origin xyz="0.01 0 0.885"/><geometry><box size="0.6 0.62 0.03"/></geometry><material name="countertop"/></visual>
    <visual><origin xyz="0 0 0.05"/><geometry><box size="0.55 0.56 0.1"/></geometry><material name="cabinet_white"/></visual>
    <visual><origin xyz="-0.265 0 0.45"/><geometry><box size="0.02 0.56 0.9"/></geometry><material name="cabinet_white"/></visual>
    <visual><origin xyz="0 0 0.44"/><geometry><box size="0.53 0.56 0.02"/></geometry><material name="cabinet_white"/></visual>
    <visual><origin xyz="0.265 0 0.27"/><geometry><box size="0.02 0.56 0.34"/></geometry><material name="cabinet_white"/></visual>
    <visual><origin xyz="0.265 0 0.745"/><geometry><box size="0.02 0.56 0.25"/></geometry><material name="cabinet_white"/></visual>
    <collision><origin xyz="0 0.29 0.45"/><geometry><box size="0.55 0.02 0.9"/></geometry></collision>
    <collision><origin xyz="0 -0.29 0.45"/><geometry><box size="0.55 0.02 0.9"/></geometry></collision>
    <collision><origin xyz="0.01 0 0.885"/><geometry><box size="0.6 0.62 0.03"/></geometry></collision>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.55 0.56 0.1"/></geometry></collision>
    <collision><origin xyz="-0.265 0 0.45"/><geometry><box size="0.02 0.56 0.9"/></geometry></collision>
    <collision><origin xyz="0 0 0.44"/><geometry><box size="0.53 0.56 0.02"/></geometry></collision>
    <collision><origin xyz="0.265 0 0.27"/><geometry><box size="0.02 0.56 0.34"/></geometry></collision>
    <collision><origin xyz="0.265 0 0.745"/><geometry><box size="0.02 0.56 0.25"/></geometry></collision>
  </link>

  <link name="drawer">
    <inertial>
      <origin xyz="0.02 0 0.535"/>
      <mass value="3.0"/>
      <inertia ixx="0.08" ixy="0" ixz="0" iyy="0.07" iyz="0" izz="0.14"/>
    </inertial>
    <visual><origin xyz="0 0 0.535"/><geometry><box size="0.5 0.54 0.15"/></geometry><material name="cabinet_white"/></visual>
    <visual><origin xyz="0.265 0 0.535"/><geometry><box size="0.02 0.56 0.16"/></geometry><material name="cabinet_white"/></visual>
    <visual><origin xyz="0.295 0 0.535" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.01" length="0.3"/></geometry><material name="steel"/></visual>
    <collision><origin xyz="0 0 0.535"/><geometry><box size="0.5 0.54 0.15"/></geometry></collision>
    <collision><origin xyz="0.265 0 0.535"/><geometry><box size="0.02 0.56 0.16"/></geometry></collision>
    <collision><origin xyz="0.295 0 0.535" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.01" length="0.3"/></geometry></collision>
  </link>
  <joint name="drawer_joint" type="prismatic">
    <parent link="carcass"/>
    <child link="drawer"/>
    <origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0" upper="0.40" effort="60.0" velocity="0.5"/>
  </joint>
</robot>
