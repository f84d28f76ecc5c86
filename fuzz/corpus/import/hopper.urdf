<?xml version="1.0"?>
<!-- A planar hopper as ROS users write it without a planar joint type: massless x and z
     sliders and a pitch hinge carry the torso, a thigh and a leg hang below it. Moves in the
     vertical world (x, z)-plane. Written for urdyn's tests. -->
<robot name="hopper">
  <link name="world"/>
  <link name="slider_x"/>
  <link name="slider_z"/>
  <joint name="rootx" type="prismatic">
    <parent link="world"/>
    <child link="slider_x"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="0" velocity="100"/>
  </joint>
  <joint name="rootz" type="prismatic">
    <parent link="slider_x"/>
    <child link="slider_z"/>
    <origin xyz="0 0 1.25"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="0" velocity="100"/>
  </joint>
  <joint name="rooty" type="continuous">
    <parent link="slider_z"/>
    <child link="torso"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="torso">
    <inertial>
      <mass value="3.5"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="thigh_joint" type="revolute">
    <parent link="torso"/>
    <child link="thigh"/>
    <origin xyz="0 0 -0.2"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.6" upper="0" effort="200" velocity="10"/>
  </joint>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 -0.225"/>
      <mass value="3.9"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <joint name="leg_joint" type="revolute">
    <parent link="thigh"/>
    <child link="leg"/>
    <origin xyz="0 0 -0.45"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.6" upper="0" effort="200" velocity="10"/>
  </joint>
  <link name="leg">
    <inertial>
      <origin xyz="0 0 -0.25"/>
      <mass value="2.7"/>
      <inertia ixx="0.015" ixy="0" ixz="0" iyy="0.015" iyz="0" izz="0.003"/>
    </inertial>
  </link>
  <joint name="foot_joint" type="fixed">
    <parent link="leg"/>
    <child link="foot"/>
    <origin xyz="0 0 -0.5"/>
  </joint>
  <link name="foot"/>
</robot>
