<?xml version="1.0"?>
<!-- Loads (as in Pinocchio) but is physically suspicious: every lint of `urdyn check`. -->
<robot name="suspicious">
  <link name="base"/>
  <link name="not_psd">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0.2" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <link name="triangle">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.1"/></inertial>
  </link>
  <link name="grams">
    <inertial><origin xyz="150 0 0"/><mass value="25000"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <link name="empty_leaf"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="not_psd"/><axis xyz="0 0 1"/>
    <limit lower="1" upper="-1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="continuous"><parent link="not_psd"/><child link="triangle"/><origin xyz="0 0 250"/></joint>
  <joint name="j3" type="continuous"><parent link="triangle"/><child link="grams"/></joint>
  <joint name="j4" type="continuous"><parent link="grams"/><child link="empty_leaf"/><axis xyz="0 1 0"/></joint>
</robot>
