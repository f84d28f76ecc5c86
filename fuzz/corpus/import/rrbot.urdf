<?xml version="1.0"?>
<!-- An RRBot-style two-link arm as ROS tutorials write it (xacro expanded by hand): a 2 m
     post welded to the world, two links standing up along +z, both joints about +y, a sensor
     frame on the last link. It moves in the vertical world (x, z)-plane under the URDF
     default gravity. Written for urdyn's tests. -->
<robot name="rrbot">
  <link name="world"/>
  <joint name="fixed" type="fixed">
    <parent link="world"/>
    <child link="link1"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 1" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.3341666" ixy="0" ixz="0" iyy="0.3341666" iyz="0" izz="0.0016666"/>
    </inertial>
  </link>
  <joint name="joint1" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0.1 1.95" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.7"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0.45" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0841666" ixy="0" ixz="0" iyy="0.0841666" iyz="0" izz="0.0016666"/>
    </inertial>
  </link>
  <joint name="joint2" type="continuous">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.1 0.9" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.7"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0.45" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0841666" ixy="0" ixz="0" iyy="0.0841666" iyz="0" izz="0.0016666"/>
    </inertial>
  </link>
  <joint name="hokuyo_joint" type="fixed">
    <axis xyz="0 1 0"/>
    <origin xyz="0 0 0.975" rpy="0 0 0"/>
    <parent link="link3"/>
    <child link="hokuyo_link"/>
  </joint>
  <link name="hokuyo_link">
    <inertial>
      <mass value="1e-5"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
  </link>
  <joint name="camera_joint" type="fixed">
    <origin xyz="0.05 0 0.9" rpy="0 1.5707963267948966 0"/>
    <parent link="link3"/>
    <child link="camera_link"/>
  </joint>
  <link name="camera_link"/>
</robot>
