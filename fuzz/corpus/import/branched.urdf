<?xml version="1.0"?>
<!-- A small spatial tree exercising every joint type urdyn imports: revolute about principal
     and general axes, continuous, prismatic, fixed (with inertia to merge) and a mimic pair. -->
<robot name="branched">
  <link name="base">
    <inertial><origin xyz="0 0 0.05"/><mass value="3"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial>
  </link>
  <link name="torso">
    <inertial><origin xyz="0.01 0.02 0.2" rpy="0.1 0.2 0.3"/><mass value="2"/><inertia ixx="0.05" ixy="0.001" ixz="-0.002" iyy="0.04" iyz="0.003" izz="0.02"/></inertial>
  </link>
  <link name="left_arm">
    <inertial><origin xyz="0 0.15 0"/><mass value="0.8"/><inertia ixx="0.006" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.006"/></inertial>
  </link>
  <link name="left_hand">
    <inertial><origin xyz="0 0.05 0"/><mass value="0.3"/><inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0004"/></inertial>
  </link>
  <link name="right_arm">
    <inertial><origin xyz="0 -0.15 0"/><mass value="0.8"/><inertia ixx="0.006" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.006"/></inertial>
  </link>
  <link name="slider">
    <inertial><origin xyz="0.05 0 0"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <link name="sensor">
    <inertial><origin xyz="0 0 0.01"/><mass value="0.1"/><inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
  </link>
  <link name="finger_a">
    <inertial><origin xyz="0.02 0 0"/><mass value="0.05"/><inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00002" iyz="0" izz="0.00002"/></inertial>
  </link>
  <link name="finger_b">
    <inertial><origin xyz="0.02 0 0"/><mass value="0.05"/><inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00002" iyz="0" izz="0.00002"/></inertial>
  </link>
  <joint name="waist" type="revolute">
    <parent link="base"/><child link="torso"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="50" velocity="3"/>
  </joint>
  <joint name="left_shoulder" type="revolute">
    <parent link="torso"/><child link="left_arm"/><origin xyz="0 0.1 0.35" rpy="0.3 0 0"/><axis xyz="1 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="20" velocity="3"/>
  </joint>
  <joint name="left_wrist" type="continuous">
    <parent link="left_arm"/><child link="left_hand"/><origin xyz="0 0.3 0"/><axis xyz="0 -1 0"/>
  </joint>
  <joint name="right_shoulder" type="revolute">
    <parent link="torso"/><child link="right_arm"/><origin xyz="0 -0.1 0.35" rpy="-0.3 0.1 0"/><axis xyz="0.2 0.3 0.9"/>
    <limit lower="-1.5" upper="1.5" effort="20" velocity="3"/>
  </joint>
  <joint name="right_slide" type="prismatic">
    <parent link="right_arm"/><child link="slider"/><origin xyz="0 -0.3 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.1" upper="0.1" effort="30" velocity="1"/>
  </joint>
  <joint name="sensor_mount" type="fixed">
    <parent link="slider"/><child link="sensor"/><origin xyz="0.1 0 0.02" rpy="0 0.5 0"/>
  </joint>
  <joint name="finger_a_joint" type="revolute">
    <parent link="sensor"/><child link="finger_a"/><origin xyz="0 0.02 0.03"/><axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="2" velocity="2"/>
  </joint>
  <joint name="finger_b_joint" type="revolute">
    <parent link="sensor"/><child link="finger_b"/><origin xyz="0 -0.02 0.03"/><axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="2" velocity="2"/>
    <mimic joint="finger_a_joint" multiplier="-1.5" offset="0.1"/>
  </joint>
</robot>
