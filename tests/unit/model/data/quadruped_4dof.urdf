<?xml version="1.0"?>
<!-- Test robot for groove::model: a 4-DoF-leg quadruped (roll, pitch, knee, ankle), legs
     listed rear-right first so neither the file order nor the name order is LF RF LH RH; a knee
     axis points along -y and the ankle axis is not a coordinate axis; a continuous lidar joint and
     a fixed IMU link with mass. Authored for the tests; not a real robot. -->
<robot name="quadruped_4dof">
  <link name="world"/>
  <joint name="root_free" type="floating">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="chassis"/>
  </joint>
  <link name="chassis">
    <inertial>
      <origin xyz="0.03 -0.01 0.02" rpy="0.1 -0.2 0.3"/>
      <mass value="12.0"/>
      <inertia ixx="0.21" iyy="0.52" izz="0.61" ixy="0.012" ixz="-0.008" iyz="0.004"/>
    </inertial>
  </link>
  <joint name="imu_mount" type="fixed">
    <origin xyz="0.1 0.02 0.05" rpy="0.3 0 0.2"/>
    <parent link="chassis"/>
    <child link="imu"/>
  </joint>
  <link name="imu">
    <inertial>
      <origin xyz="0.005 0 -0.002" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0004" iyy="0.0005" izz="0.0006" ixy="0.00001" ixz="0" iyz="0.00002"/>
    </inertial>
  </link>
  <joint name="z_lidar_spin" type="continuous">
    <origin xyz="-0.05 0 0.12" rpy="0 0 0"/>
    <parent link="chassis"/>
    <child link="lidar"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="lidar">
    <inertial>
      <origin xyz="0 0.01 0.03" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0011" iyy="0.0012" izz="0.0009" ixy="0.0001" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <!-- rr leg -->
  <joint name="rr_1_roll" type="revolute">
    <origin xyz="-0.32 -0.15 -0.02" rpy="0 0 0.1"/>
    <parent link="chassis"/>
    <child link="rr_hip"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="40" velocity="20"/>
  </joint>
  <link name="rr_hip">
    <inertial>
      <origin xyz="0.0 -0.04 0.0" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.0012" iyy="0.0015" izz="0.0011" ixy="0.0001" ixz="0.00005" iyz="-0.00002"/>
    </inertial>
  </link>
  <joint name="rr_2_pitch" type="revolute">
    <origin xyz="0 -0.07 0" rpy="0 0 0"/>
    <parent link="rr_hip"/>
    <child link="rr_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="40" velocity="20"/>
  </joint>
  <link name="rr_thigh">
    <inertial>
      <origin xyz="0.01 0 -0.135" rpy="0 0.05 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.011" iyy="0.012" izz="0.0018" ixy="0.0002" ixz="0.0004" iyz="-0.0001"/>
    </inertial>
  </link>
  <joint name="rr_3_knee" type="revolute">
    <origin xyz="0 0 -0.27" rpy="0 0 0"/>
    <parent link="rr_thigh"/>
    <child link="rr_shank"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.5" upper="0.2" effort="60" velocity="25"/>
  </joint>
  <link name="rr_shank">
    <inertial>
      <origin xyz="0.005 0.002 -0.145" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.0035" iyy="0.0036" izz="0.0004" ixy="0" ixz="0.0001" iyz="0"/>
    </inertial>
  </link>
  <joint name="rr_4_ankle" type="revolute">
    <origin xyz="0 0 -0.29" rpy="0.1 0 0"/>
    <parent link="rr_shank"/>
    <child link="rr_paw"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-1" upper="1" effort="20" velocity="20"/>
  </joint>
  <link name="rr_paw">
    <inertial>
      <origin xyz="0.01 0 -0.035" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00006" iyy="0.00007" izz="0.00003" ixy="0" ixz="0" iyz="0.000001"/>
    </inertial>
  </link>
  <joint name="rr_foot_fix" type="fixed">
    <origin xyz="0.02 0 -0.07" rpy="0 0 0"/>
    <parent link="rr_paw"/>
    <child link="rr_foot"/>
  </joint>
  <link name="rr_foot">
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <!-- fl leg -->
  <joint name="fl_1_roll" type="revolute">
    <origin xyz="0.34 0.16 0.0" rpy="0.05 0 -0.1"/>
    <parent link="chassis"/>
    <child link="fl_hip"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="40" velocity="20"/>
  </joint>
  <link name="fl_hip">
    <inertial>
      <origin xyz="0.0 0.04 0.0" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.0012" iyy="0.0015" izz="0.0011" ixy="0.0001" ixz="0.00005" iyz="-0.00002"/>
    </inertial>
  </link>
  <joint name="fl_2_pitch" type="revolute">
    <origin xyz="0 0.07 0" rpy="0 0 0"/>
    <parent link="fl_hip"/>
    <child link="fl_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="40" velocity="20"/>
  </joint>
  <link name="fl_thigh">
    <inertial>
      <origin xyz="0.01 0 -0.125" rpy="0 0.05 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.011" iyy="0.012" izz="0.0018" ixy="0.0002" ixz="0.0004" iyz="-0.0001"/>
    </inertial>
  </link>
  <joint name="fl_3_knee" type="revolute">
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <parent link="fl_thigh"/>
    <child link="fl_shank"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.5" upper="0.2" effort="60" velocity="25"/>
  </joint>
  <link name="fl_shank">
    <inertial>
      <origin xyz="0.005 0.002 -0.14" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.0035" iyy="0.0036" izz="0.0004" ixy="0" ixz="0.0001" iyz="0"/>
    </inertial>
  </link>
  <joint name="fl_4_ankle" type="revolute">
    <origin xyz="0 0 -0.28" rpy="0.1 0 0"/>
    <parent link="fl_shank"/>
    <child link="fl_paw"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-1" upper="1" effort="20" velocity="20"/>
  </joint>
  <link name="fl_paw">
    <inertial>
      <origin xyz="0.01 0 -0.03" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00006" iyy="0.00007" izz="0.00003" ixy="0" ixz="0" iyz="0.000001"/>
    </inertial>
  </link>
  <joint name="fl_foot_fix" type="fixed">
    <origin xyz="0.02 0 -0.06" rpy="0 0 0"/>
    <parent link="fl_paw"/>
    <child link="fl_foot"/>
  </joint>
  <link name="fl_foot">
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <!-- fr leg -->
  <joint name="fr_1_roll" type="revolute">
    <origin xyz="0.34 -0.16 0.0" rpy="-0.05 0 0.1"/>
    <parent link="chassis"/>
    <child link="fr_hip"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="40" velocity="20"/>
  </joint>
  <link name="fr_hip">
    <inertial>
      <origin xyz="0.0 -0.04 0.0" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.0012" iyy="0.0015" izz="0.0011" ixy="0.0001" ixz="0.00005" iyz="-0.00002"/>
    </inertial>
  </link>
  <joint name="fr_2_pitch" type="revolute">
    <origin xyz="0 -0.07 0" rpy="0 0 0"/>
    <parent link="fr_hip"/>
    <child link="fr_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="40" velocity="20"/>
  </joint>
  <link name="fr_thigh">
    <inertial>
      <origin xyz="0.01 0 -0.125" rpy="0 0.05 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.011" iyy="0.012" izz="0.0018" ixy="0.0002" ixz="0.0004" iyz="-0.0001"/>
    </inertial>
  </link>
  <joint name="fr_3_knee" type="revolute">
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <parent link="fr_thigh"/>
    <child link="fr_shank"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.5" upper="0.2" effort="60" velocity="25"/>
  </joint>
  <link name="fr_shank">
    <inertial>
      <origin xyz="0.005 0.002 -0.14" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.0035" iyy="0.0036" izz="0.0004" ixy="0" ixz="0.0001" iyz="0"/>
    </inertial>
  </link>
  <joint name="fr_4_ankle" type="revolute">
    <origin xyz="0 0 -0.28" rpy="0.1 0 0"/>
    <parent link="fr_shank"/>
    <child link="fr_paw"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-1" upper="1" effort="20" velocity="20"/>
  </joint>
  <link name="fr_paw">
    <inertial>
      <origin xyz="0.01 0 -0.03" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00006" iyy="0.00007" izz="0.00003" ixy="0" ixz="0" iyz="0.000001"/>
    </inertial>
  </link>
  <joint name="fr_foot_fix" type="fixed">
    <origin xyz="0.02 0 -0.06" rpy="0 0 0"/>
    <parent link="fr_paw"/>
    <child link="fr_foot"/>
  </joint>
  <link name="fr_foot">
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <!-- rl leg -->
  <joint name="rl_1_roll" type="revolute">
    <origin xyz="-0.32 0.15 -0.02" rpy="0 0 -0.1"/>
    <parent link="chassis"/>
    <child link="rl_hip"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="40" velocity="20"/>
  </joint>
  <link name="rl_hip">
    <inertial>
      <origin xyz="0.0 0.04 0.0" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.0012" iyy="0.0015" izz="0.0011" ixy="0.0001" ixz="0.00005" iyz="-0.00002"/>
    </inertial>
  </link>
  <joint name="rl_2_pitch" type="revolute">
    <origin xyz="0 0.07 0" rpy="0 0 0"/>
    <parent link="rl_hip"/>
    <child link="rl_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="40" velocity="20"/>
  </joint>
  <link name="rl_thigh">
    <inertial>
      <origin xyz="0.01 0 -0.135" rpy="0 0.05 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.011" iyy="0.012" izz="0.0018" ixy="0.0002" ixz="0.0004" iyz="-0.0001"/>
    </inertial>
  </link>
  <joint name="rl_3_knee" type="revolute">
    <origin xyz="0 0 -0.27" rpy="0 0 0"/>
    <parent link="rl_thigh"/>
    <child link="rl_shank"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.5" upper="0.2" effort="60" velocity="25"/>
  </joint>
  <link name="rl_shank">
    <inertial>
      <origin xyz="0.005 0.002 -0.145" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.0035" iyy="0.0036" izz="0.0004" ixy="0" ixz="0.0001" iyz="0"/>
    </inertial>
  </link>
  <joint name="rl_4_ankle" type="revolute">
    <origin xyz="0 0 -0.29" rpy="0.1 0 0"/>
    <parent link="rl_shank"/>
    <child link="rl_paw"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-1" upper="1" effort="20" velocity="20"/>
  </joint>
  <link name="rl_paw">
    <inertial>
      <origin xyz="0.01 0 -0.035" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00006" iyy="0.00007" izz="0.00003" ixy="0" ixz="0" iyz="0.000001"/>
    </inertial>
  </link>
  <joint name="rl_foot_fix" type="fixed">
    <origin xyz="0.02 0 -0.07" rpy="0 0 0"/>
    <parent link="rl_paw"/>
    <child link="rl_foot"/>
  </joint>
  <link name="rl_foot">
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
</robot>
