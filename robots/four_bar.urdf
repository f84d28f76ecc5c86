<?xml version="1.0"?>
<!-- A planar four-bar linkage in the x-z plane (joint axes along y, gravity in the plane), as
     URDF can write it: an open tree (ground - crank - coupler, ground - rocker) whose loop is
     closed by robots/four_bar.constraints.json (the coupler's tip pinned to the rocker's tip).
     Ground 0.6 m, crank 0.2 m, coupler 0.6 m, rocker 0.4 m (a crank-rocker); at q = 0 the loop
     is closed with the crank upright. -->
<robot name="four_bar">
  <link name="ground"/>
  <link name="crank"><inertial><origin xyz="0.1 0 0"/><mass value="0.5"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="0.00166666667" iyz="0" izz="0.00166666667"/></inertial></link>
  <link name="coupler"><inertial><origin xyz="0.3 0 0"/><mass value="1.0"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial></link>
  <link name="rocker"><inertial><origin xyz="0.2 0 0"/><mass value="0.8"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="0.0106666667" iyz="0" izz="0.0106666667"/></inertial></link>
  <link name="coupler_tip"/>
  <link name="rocker_tip"/>
  <joint name="crank_joint" type="continuous">
    <parent link="ground"/><child link="crank"/>
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="coupler_joint" type="continuous">
    <parent link="crank"/><child link="coupler"/>
    <origin xyz="0.2 0 0" rpy="0 1.2334888453651298 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="rocker_joint" type="continuous">
    <parent link="ground"/><child link="rocker"/>
    <origin xyz="0.6 0 0" rpy="0 -1.6554235530825845 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="coupler_tip_joint" type="fixed">
    <parent link="coupler"/><child link="coupler_tip"/><origin xyz="0.6 0 0"/>
  </joint>
  <joint name="rocker_tip_joint" type="fixed">
    <parent link="rocker"/><child link="rocker_tip"/><origin xyz="0.4 0 0"/>
  </joint>
</robot>
