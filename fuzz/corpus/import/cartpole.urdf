<?xml version="1.0"?>
<!-- A cart-pole as ROS/Gazebo users write it: a rail welded to the world, a cart on a
     prismatic joint along x, a uniform 1 m pole on a continuous joint about y, upright at
     q = 0, with a tip frame. Moves in the vertical world (x, z)-plane. Written for urdyn's
     tests. -->
<robot name="cartpole">
  <link name="world"/>
  <link name="rail"/>
  <joint name="world_to_rail" type="fixed">
    <parent link="world"/>
    <child link="rail"/>
    <origin xyz="0 0 0.5"/>
  </joint>
  <link name="cart">
    <inertial>
      <mass value="2.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/>
    </inertial>
  </link>
  <joint name="slider" type="prismatic">
    <parent link="rail"/>
    <child link="cart"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.4" upper="2.4" effort="100" velocity="10"/>
  </joint>
  <link name="pole">
    <inertial>
      <origin xyz="0 0 0.5"/>
      <mass value="0.3"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.025" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="hinge" type="continuous">
    <parent link="cart"/>
    <child link="pole"/>
    <origin xyz="0 0.15 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="pole_tip"/>
  <joint name="pole_tip_joint" type="fixed">
    <parent link="pole"/>
    <child link="pole_tip"/>
    <origin xyz="0 0 1"/>
  </joint>
</robot>
