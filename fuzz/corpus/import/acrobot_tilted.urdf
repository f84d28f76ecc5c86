<?xml version="1.0"?>
<!-- The acrobot with its elbow axis tilted by 2e-5 rad: not planar (tolerance 1e-9 rad), so
     every planar command refuses it naming the elbow. Written for urdyn's tests. -->
<robot name="acrobot_tilted">
  <link name="base_link"/>
  <joint name="shoulder" type="continuous">
    <parent link="base_link"/>
    <child link="upper_link"/>
    <origin xyz="0 0 1.5"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="upper_link">
    <inertial>
      <origin xyz="0 0 -0.5"/>
      <mass value="1"/>
      <inertia ixx="0.083333333333333333" ixy="0" ixz="0" iyy="0.083333333333333333" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="upper_link"/>
    <child link="lower_link"/>
    <origin xyz="0 0 -1"/>
    <axis xyz="1 0 0.00002"/>
  </joint>
  <link name="lower_link">
    <inertial>
      <origin xyz="0 0 -1"/>
      <mass value="1"/>
      <inertia ixx="0.33" ixy="0" ixz="0" iyy="0.33" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="tip_joint" type="fixed">
    <parent link="lower_link"/>
    <child link="tip"/>
    <origin xyz="0 0 -2"/>
  </joint>
  <link name="tip"/>
</robot>
