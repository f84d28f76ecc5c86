<?xml version="1.0"?>
<!-- An acrobot as control courses write it: two slender rods hanging along -z from a pivot
     1.5 m up, both joints about +x (the first passive in the real system), a tip frame at the
     end. Moves in the vertical world (y, z)-plane. Written for urdyn's tests. -->
<robot name="acrobot">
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
    <axis xyz="1 0 0"/>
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
