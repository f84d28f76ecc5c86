<?xml version="1.0"?>
<!-- A planar hopper whose torso floats on a URDF planar joint. urdyn's planar joint moves in
     its frame's xy-plane (axis 0 0 1), so the joint origin is turned by rpy to stand that
     plane upright in the world (x, z)-plane; a thigh and a leg hang below. Written for urdyn's
     tests. -->
<robot name="hopper_planar_joint">
  <link name="world"/>
  <joint name="torso_joint" type="planar">
    <parent link="world"/>
    <child link="torso"/>
    <origin xyz="0 0 1.25" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="0 0.05 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.05"/>
    </inertial>
  </link>
  <joint name="thigh_joint" type="revolute">
    <parent link="torso"/>
    <child link="thigh"/>
    <origin xyz="0 -0.2 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="0" effort="200" velocity="10"/>
  </joint>
  <link name="thigh">
    <inertial>
      <origin xyz="0 -0.225 0"/>
      <mass value="3.9"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.02"/>
    </inertial>
  </link>
  <joint name="leg_joint" type="revolute">
    <parent link="thigh"/>
    <child link="leg"/>
    <origin xyz="0 -0.45 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="0" effort="200" velocity="10"/>
  </joint>
  <link name="leg">
    <inertial>
      <origin xyz="0 -0.25 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.015" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.015"/>
    </inertial>
  </link>
  <joint name="foot_joint" type="fixed">
    <parent link="leg"/>
    <child link="foot"/>
    <origin xyz="0 -0.5 0"/>
  </joint>
  <link name="foot"/>
</robot>
