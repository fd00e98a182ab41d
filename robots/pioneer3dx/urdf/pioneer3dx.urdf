<?xml version="1.0"?>
<!-- Pioneer 3-DX (455 x 381 x 237 mm, 9 kg, 195 mm wheels) carrying the
     nodding SICK LMS 2xx of the first paper on a pitch joint, and the 12 cm
     stereo pair of the second paper on a mast. base_link sits on the floor
     below the wheel axle; x forward, y left, z up. -->
<robot name="pioneer3dx">
  <material name="pioneer_red"><color rgba="0.72 0.08 0.06 1"/></material>
  <material name="rubber"><color rgba="0.08 0.08 0.08 1"/></material>
  <material name="aluminium"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="sick_blue"><color rgba="0.12 0.30 0.62 1"/></material>
  <material name="camera_black"><color rgba="0.1 0.1 0.12 1"/></material>

  <link name="base_link">
    <!-- Batteries in the rear keep the centre of mass behind the axle, so the
         heavy LMS in front does not tip the base onto its nose. -->
    <inertial>
      <origin xyz="-0.12 0 0.15"/>
      <mass value="9.0"/>
      <inertia ixx="0.0832" ixy="0" ixz="0" iyy="0.1766" iyz="0" izz="0.2140"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://pioneer3dx/meshes/chassis.stl"/></geometry>
      <material name="pioneer_red"/>
    </visual>
    <collision>
      <geometry><mesh filename="package://pioneer3dx/meshes/chassis.stl"/></geometry>
    </collision>
  </link>

  <link name="left_wheel">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0.0013" ixy="0" ixz="0" iyy="0.0024" iyz="0" izz="0.0013"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../meshes/wheel.obj"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.0975" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.165 0.0975"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="right_wheel">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0.0013" ixy="0" ixz="0" iyy="0.0024" iyz="0" izz="0.0013"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../meshes/wheel.obj"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.0975" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.165 0.0975"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="caster">
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.0375"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.0375"/></geometry>
    </collision>
  </link>
  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster"/>
    <origin xyz="-0.19 0 0.0375"/>
  </joint>

  <!-- Bracket on the front of the top plate that carries the pitch servo. -->
  <link name="laser_mount">
    <inertial>
      <mass value="0.4"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0075"/>
      <geometry><box size="0.10 0.20 0.015"/></geometry>
      <material name="aluminium"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0075"/>
      <geometry><box size="0.10 0.20 0.015"/></geometry>
    </collision>
  </link>
  <joint name="laser_mount_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser_mount"/>
    <origin xyz="0.12 0 0.237"/>
  </joint>

  <!-- The LMS's mirror centre: the scan plane is this frame's xy plane. -->
  <link name="laser">
    <inertial>
      <mass value="4.5"/>
      <inertia ixx="0.0218" ixy="0" ixz="0" iyy="0.0219" iyz="0" izz="0.0181"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://pioneer3dx/meshes/lms2xx.dae"/></geometry>
      <material name="sick_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02"/>
      <geometry><box size="0.156 0.155 0.185"/></geometry>
    </collision>
  </link>
  <!-- Pitch servo: positive pitch tilts the scan plane down (rotation about +y). -->
  <joint name="laser_tilt_joint" type="revolute">
    <parent link="laser_mount"/>
    <child link="laser"/>
    <origin xyz="0 0 0.12"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0472" upper="1.0472" effort="5.0" velocity="6.0"/>
  </joint>

  <link name="stereo_mast">
    <inertial>
      <origin xyz="0 0 0.135"/>
      <mass value="0.3"/>
      <inertia ixx="0.0018" ixy="0" ixz="0" iyy="0.0018" iyz="0" izz="0.00004"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.135"/>
      <geometry><cylinder radius="0.015" length="0.27"/></geometry>
      <material name="aluminium"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.135"/>
      <geometry><cylinder radius="0.015" length="0.27"/></geometry>
    </collision>
  </link>
  <joint name="stereo_mast_joint" type="fixed">
    <parent link="base_link"/>
    <child link="stereo_mast"/>
    <origin xyz="-0.06 0 0.237"/>
  </joint>

  <!-- Centre of the 12 cm stereo bar. -->
  <link name="stereo_mount">
    <inertial>
      <mass value="0.3"/>
      <inertia ixx="0.0007" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0007"/>
    </inertial>
    <visual>
      <geometry><box size="0.04 0.18 0.03"/></geometry>
      <material name="camera_black"/>
    </visual>
    <collision>
      <geometry><box size="0.04 0.18 0.03"/></geometry>
    </collision>
  </link>
  <joint name="stereo_mount_joint" type="fixed">
    <parent link="stereo_mast"/>
    <child link="stereo_mount"/>
    <origin xyz="0.03 0 0.285"/>
  </joint>

  <!-- Camera frames (x forward, body convention); optical frames come with the sensors. -->
  <link name="stereo_left"/>
  <joint name="stereo_left_joint" type="fixed">
    <parent link="stereo_mount"/>
    <child link="stereo_left"/>
    <origin xyz="0.02 0.06 0"/>
  </joint>
  <link name="stereo_right"/>
  <joint name="stereo_right_joint" type="fixed">
    <parent link="stereo_mount"/>
    <child link="stereo_right"/>
    <origin xyz="0.02 -0.06 0"/>
  </joint>
</robot>
