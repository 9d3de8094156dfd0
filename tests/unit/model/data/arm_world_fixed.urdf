<?xml version="1.0"?>
<!-- Test robot for groove::model: a 5-DoF arm on a pedestal welded to the `world` root by a
     fixed joint with an offset (a fixed base whose base frame is the world). Authored for the
     tests. -->
<robot name="arm_world_fixed">
  <link name="world"/>
  <joint name="pedestal_weld" type="fixed">
    <origin xyz="0.2 -0.1 0.5" rpy="0 0 0.7"/>
    <parent link="world"/>
    <child link="pedestal"/>
  </joint>
  <link name="pedestal">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.05" iyy="0.05" izz="0.02" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="j1_yaw" type="revolute">
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <parent link="pedestal"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="50" velocity="3"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.0 0 0.02" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.003000" iyy="0.006000" izz="0.006750" ixy="0.000150" ixz="0" iyz="0.000075"/>
    </inertial>
  </link>
  <joint name="j2_pitch" type="revolute">
    <origin xyz="0 0 0.12" rpy="1.5707963267948966 0 0"/>
    <parent link="link1"/>
    <child link="link2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="50" velocity="3"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.1 0 0.04" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.002400" iyy="0.004800" izz="0.005400" ixy="0.000120" ixz="0" iyz="0.000060"/>
    </inertial>
  </link>
  <joint name="j3_pitch" type="revolute">
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <parent link="link2"/>
    <child link="link3"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.8" upper="2.8" effort="50" velocity="3"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.1 0 0.06" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.001800" iyy="0.003600" izz="0.004050" ixy="0.000090" ixz="0" iyz="0.000045"/>
    </inertial>
  </link>
  <joint name="j4_roll" type="revolute">
    <origin xyz="0.25 0 0" rpy="0 -1.5707963267948966 0"/>
    <parent link="link3"/>
    <child link="link4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="50" velocity="3"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0.0 0 0.08" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001000" iyy="0.002000" izz="0.002250" ixy="0.000050" ixz="0" iyz="0.000025"/>
    </inertial>
  </link>
  <joint name="j5_tilt" type="revolute">
    <origin xyz="0 0 0.08" rpy="0 1.5707963267948966 0.2"/>
    <parent link="link4"/>
    <child link="link5"/>
    <axis xyz="0.6 0 -0.8"/>
    <limit lower="-2.8" upper="2.8" effort="50" velocity="3"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0.0 0 0.10" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000600" iyy="0.001200" izz="0.001350" ixy="0.000030" ixz="0" iyz="0.000015"/>
    </inertial>
  </link>
  <joint name="flange_fix" type="fixed">
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <parent link="link5"/>
    <child link="flange"/>
  </joint>
  <link name="flange">
  </link>
</robot>
