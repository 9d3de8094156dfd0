<?xml version="1.0"?>
<!-- Test robot for groove::model: a branched tree rooted at `base` (no world link) with
     prismatic, continuous, revolute and fixed joints, an unaligned revolute axis, a massless
     intermediate link and links with mass merged by fixed joints. Authored for the tests. -->
<robot name="branched_tree">
  <link name="base">
    <inertial>
      <origin xyz="0.02 0.01 0.05" rpy="0.2 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.031" iyy="0.042" izz="0.027" ixy="0.002" ixz="-0.001" iyz="0.0015"/>
    </inertial>
  </link>
  <joint name="lift" type="prismatic">
    <origin xyz="0.1 0 0.2" rpy="0 0 0.4"/>
    <parent link="base"/>
    <child link="carriage"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.3" upper="0.5" effort="200" velocity="1"/>
  </joint>
  <link name="carriage">
    <inertial>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.006" iyy="0.005" izz="0.007" ixy="0.0003" ixz="0" iyz="0.0002"/>
    </inertial>
  </link>
  <joint name="shoulder_a" type="revolute">
    <origin xyz="0.05 0.12 0.03" rpy="0.3 -0.2 0.1"/>
    <parent link="carriage"/>
    <child link="arm_a1"/>
    <axis xyz="0.3 -0.4 0.866"/>
    <limit lower="-2" upper="2" effort="30" velocity="5"/>
  </joint>
  <link name="arm_a1">
    <inertial>
      <origin xyz="0.12 0 0" rpy="0 0 0.3"/>
      <mass value="0.8"/>
      <inertia ixx="0.0008" iyy="0.006" izz="0.0062" ixy="0.0001" ixz="-0.0002" iyz="0"/>
    </inertial>
  </link>
  <joint name="elbow_a" type="continuous">
    <origin xyz="0.25 0 0" rpy="0 0.5 0"/>
    <parent link="arm_a1"/>
    <child link="arm_a2"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="arm_a2">
    <inertial>
      <origin xyz="0.1 0.01 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0004" iyy="0.0025" izz="0.0026" ixy="0" ixz="0.0001" iyz="0"/>
    </inertial>
  </link>
  <joint name="tool_a_fix" type="fixed">
    <origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/>
    <parent link="arm_a2"/>
    <child link="tool_a"/>
  </joint>
  <link name="tool_a">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0001" iyy="0.0001" izz="0.00005" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="bracket_fix" type="fixed">
    <origin xyz="-0.04 -0.1 0.02" rpy="0 0 -0.6"/>
    <parent link="carriage"/>
    <child link="bracket"/>
  </joint>
  <link name="bracket">
  </link>
  <joint name="shoulder_b" type="revolute">
    <origin xyz="0 -0.05 0" rpy="-0.4 0 0"/>
    <parent link="bracket"/>
    <child link="arm_b1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7" upper="1.7" effort="30" velocity="5"/>
  </joint>
  <link name="arm_b1">
    <inertial>
      <origin xyz="0.1 0 0.01" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.0007" iyy="0.005" izz="0.0052" ixy="0.0001" ixz="0" iyz="0.0001"/>
    </inertial>
  </link>
  <joint name="slide_b" type="prismatic">
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <parent link="arm_b1"/>
    <child link="arm_b2"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.15" effort="100" velocity="0.5"/>
  </joint>
  <link name="arm_b2">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0003" iyy="0.0011" izz="0.0012" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="wrist_b" type="continuous">
    <origin xyz="0.12 0 0" rpy="0.2 0.1 0"/>
    <parent link="arm_b2"/>
    <child link="hand_b"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="hand_b">
    <inertial>
      <origin xyz="0.03 0 0.01" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.00012" iyy="0.00015" izz="0.0001" ixy="0.00001" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0.05 0 0"/>
      <geometry><sphere radius="0.015"/></geometry>
    </collision>
  </link>
  <joint name="turret" type="revolute">
    <origin xyz="-0.15 0 0.1" rpy="0 0 0"/>
    <parent link="base"/>
    <child link="turret_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="20" velocity="3"/>
  </joint>
  <link name="turret_link">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" iyy="0.011" izz="0.008" ixy="0.0005" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="camera_fix" type="fixed">
    <origin xyz="0.05 0 0.1" rpy="0 0.3 0"/>
    <parent link="turret_link"/>
    <child link="camera"/>
  </joint>
  <link name="camera">
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.00002" iyy="0.00003" izz="0.00003" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
</robot>
