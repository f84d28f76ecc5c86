<?xml version="1.0"?>
<!-- Valid URDF that urdf-rs alone rejects or misreads: a <texture/> without filename (as in every
     iCub model), a <material> inside <geometry>, package:// meshes that do not exist, gazebo and
     transmission blocks, a link without <inertial> next to one with an explicit zero mass, a joint
     without <axis>, a <mimic> on a fixed joint (ignored, as urdfdom does), and a suspicious inertia (triangle inequality violated). -->
<robot name="messy" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <material name="skin"><color rgba="1 0.8 0.6 1"/><texture/></material>
  <link name="base">
    <visual>
      <geometry><mesh filename="package://nowhere/meshes/base.dae"/><material name="inner"/></geometry>
    </visual>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="no_inertial"/>
  <link name="explicit_zero">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="arm">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0.5"/>
      <mass value="1.2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="mount" type="fixed"><parent link="base"/><child link="no_inertial"/></joint>
  <joint name="zero_mount" type="fixed"><parent link="no_inertial"/><child link="explicit_zero"/><origin xyz="0 0 0.1"/><mimic joint="shoulder"/></joint>
  <joint name="shoulder" type="continuous"><parent link="explicit_zero"/><child link="arm"/></joint>
  <transmission name="t1"><type>transmission_interface/SimpleTransmission</type></transmission>
  <gazebo reference="arm"><material>Gazebo/Orange</material></gazebo>
</robot>
