<?xml version="1.0"?>
<!--
  HyQ, the hydraulic quadruped of IIT's Dynamic Legged Systems lab: the groove robot description.

  Authored for groove from the figures in ../shared/reference/hyq/FACTS.md, which come from the
  public HyQ description iit-DLSLab/hyq-description (Apache License 2.0; urdfs/common.xacro at
  commit f95d651be787, trunk 58.96 kg, lower leg 0.341 m), as exported by mfocchi/locosim
  robot_urdf/hyq.urdf ("[U]" in FACTS.md):
    masses, centres of mass and inertias        FACTS.md section 6 (total 84.756 kg, section 1.1)
    HAA origins (+-0.3735, +-0.207, 0)           FACTS.md section 2.2
    segments 0.080 / 0.350 / 0.341 m             FACTS.md section 2.3
    joint axes and signs                         FACTS.md section 2.4 (link frame rotations of [U])
    limits, effort 150 N m, velocity 12 rad/s    FACTS.md section 3.2
    foot sphere radius 0.02175 m at the foot     FACTS.md section 4
  No meshes: dynamics needs none, and the only collision shapes are the foot spheres.

  Frames: `base_link` is the base frame (x forward, y left, z up, origin at the height of the HAA
  axes); `trunk` coincides with it and carries the trunk inertia. The root is an empty `world`
  link with a floating joint, so a loader sees the base as a free-flyer.
  Legs in the project order LF, RF, LH, RH, joints HAA, HFE, KFE; the joint map is
  hyq_joint_map.yaml beside this file.
-->
<robot name="hyq">
  <link name="world"/>
  <joint name="floating_base_joint" type="floating">
    <parent link="world"/>
    <child link="base_link"/>
  </joint>
  <link name="base_link"/>
  <joint name="base_to_trunk" type="fixed">
    <parent link="base_link"/>
    <child link="trunk"/>
  </joint>
  <link name="trunk">
    <inertial>
      <origin xyz="0.01 0.0 0.00358"/>
      <mass value="58.96"/>
      <inertia ixx="1.5725937" iyy="8.5015928" izz="9.1954911" ixy="0.028375" ixz="-0.203139" iyz="-0.004462"/>
    </inertial>
  </link>
  <!-- LF leg -->
  <joint name="lf_haa_joint" type="revolute">
    <origin xyz="0.3735 0.207 0" rpy="0 1.5707963267948966 3.141592653589793"/>
    <parent link="trunk"/>
    <child link="lf_hipassembly"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2217304763960306" upper="0.4363323129985824" effort="150" velocity="12.0"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="lf_hipassembly">
    <inertial>
      <origin xyz="0.04263 0.0 0.16931"/>
      <mass value="2.93"/>
      <inertia ixx="0.05071" iyy="0.05486" izz="0.00571" ixy="-4e-05" ixz="-0.00159" iyz="-5e-05"/>
    </inertial>
  </link>
  <joint name="lf_hfe_joint" type="revolute">
    <origin xyz="0.08 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="lf_hipassembly"/>
    <child link="lf_upperleg"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8726646259971648" upper="1.2217304763960306" effort="150" velocity="12.0"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="lf_upperleg">
    <inertial>
      <origin xyz="0.15074 -0.02625 0.0"/>
      <mass value="2.638"/>
      <inertia ixx="0.00368" iyy="0.02719" izz="0.02811" ixy="-0.00302" ixz="0.0001" iyz="2e-05"/>
    </inertial>
  </link>
  <joint name="lf_kfe_joint" type="revolute">
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
    <parent link="lf_upperleg"/>
    <child link="lf_lowerleg"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.443460952792061" upper="-0.3490658503988659" effort="150" velocity="12.0"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="lf_lowerleg">
    <inertial>
      <origin xyz="0.1254 4e-05 -0.0001"/>
      <mass value="0.881"/>
      <inertia ixx="0.00047" iyy="0.01256" izz="0.01233" ixy="6e-05" ixz="-1e-05" iyz="0.0"/>
    </inertial>
  </link>
  <joint name="lf_foot_joint" type="fixed">
    <origin xyz="0.341 0 0" rpy="1.5707963267948966 0 -1.5707963267948966"/>
    <parent link="lf_lowerleg"/>
    <child link="lf_foot"/>
  </joint>
  <link name="lf_foot">
    <collision>
      <geometry>
        <sphere radius="0.02175"/>
      </geometry>
    </collision>
  </link>
  <!-- RF leg -->
  <joint name="rf_haa_joint" type="revolute">
    <origin xyz="0.3735 -0.207 0" rpy="0 1.5707963267948966 0"/>
    <parent link="trunk"/>
    <child link="rf_hipassembly"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2217304763960306" upper="0.4363323129985824" effort="150" velocity="12.0"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rf_hipassembly">
    <inertial>
      <origin xyz="0.04263 0.0 -0.16931"/>
      <mass value="2.93"/>
      <inertia ixx="0.05071" iyy="0.05486" izz="0.00571" ixy="4e-05" ixz="0.00159" iyz="-5e-05"/>
    </inertial>
  </link>
  <joint name="rf_hfe_joint" type="revolute">
    <origin xyz="0.08 0 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="rf_hipassembly"/>
    <child link="rf_upperleg"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8726646259971648" upper="1.2217304763960306" effort="150" velocity="12.0"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rf_upperleg">
    <inertial>
      <origin xyz="0.15074 -0.02625 0.0"/>
      <mass value="2.638"/>
      <inertia ixx="0.00368" iyy="0.02719" izz="0.02811" ixy="-0.00302" ixz="0.0001" iyz="2e-05"/>
    </inertial>
  </link>
  <joint name="rf_kfe_joint" type="revolute">
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
    <parent link="rf_upperleg"/>
    <child link="rf_lowerleg"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.443460952792061" upper="-0.3490658503988659" effort="150" velocity="12.0"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rf_lowerleg">
    <inertial>
      <origin xyz="0.1254 4e-05 -0.0001"/>
      <mass value="0.881"/>
      <inertia ixx="0.00047" iyy="0.01256" izz="0.01233" ixy="6e-05" ixz="-1e-05" iyz="0.0"/>
    </inertial>
  </link>
  <joint name="rf_foot_joint" type="fixed">
    <origin xyz="0.341 0 0" rpy="1.5707963267948966 0 -1.5707963267948966"/>
    <parent link="rf_lowerleg"/>
    <child link="rf_foot"/>
  </joint>
  <link name="rf_foot">
    <collision>
      <geometry>
        <sphere radius="0.02175"/>
      </geometry>
    </collision>
  </link>
  <!-- LH leg -->
  <joint name="lh_haa_joint" type="revolute">
    <origin xyz="-0.3735 0.207 0" rpy="0 1.5707963267948966 3.141592653589793"/>
    <parent link="trunk"/>
    <child link="lh_hipassembly"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2217304763960306" upper="0.4363323129985824" effort="150" velocity="12.0"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="lh_hipassembly">
    <inertial>
      <origin xyz="0.04263 0.0 -0.16931"/>
      <mass value="2.93"/>
      <inertia ixx="0.05071" iyy="0.05486" izz="0.00571" ixy="4e-05" ixz="0.00159" iyz="-5e-05"/>
    </inertial>
  </link>
  <joint name="lh_hfe_joint" type="revolute">
    <origin xyz="0.08 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="lh_hipassembly"/>
    <child link="lh_upperleg"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2217304763960306" upper="0.8726646259971648" effort="150" velocity="12.0"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="lh_upperleg">
    <inertial>
      <origin xyz="0.15074 0.02625 0.0"/>
      <mass value="2.638"/>
      <inertia ixx="0.00368" iyy="0.02719" izz="0.02811" ixy="0.00302" ixz="-0.0001" iyz="2e-05"/>
    </inertial>
  </link>
  <joint name="lh_kfe_joint" type="revolute">
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
    <parent link="lh_upperleg"/>
    <child link="lh_lowerleg"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.3490658503988659" upper="2.443460952792061" effort="150" velocity="12.0"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="lh_lowerleg">
    <inertial>
      <origin xyz="0.1254 -4e-05 0.0001"/>
      <mass value="0.881"/>
      <inertia ixx="0.00047" iyy="0.01256" izz="0.01233" ixy="-6e-05" ixz="1e-05" iyz="0.0"/>
    </inertial>
  </link>
  <joint name="lh_foot_joint" type="fixed">
    <origin xyz="0.341 0 0" rpy="1.5707963267948966 0 -1.5707963267948966"/>
    <parent link="lh_lowerleg"/>
    <child link="lh_foot"/>
  </joint>
  <link name="lh_foot">
    <collision>
      <geometry>
        <sphere radius="0.02175"/>
      </geometry>
    </collision>
  </link>
  <!-- RH leg -->
  <joint name="rh_haa_joint" type="revolute">
    <origin xyz="-0.3735 -0.207 0" rpy="0 1.5707963267948966 0"/>
    <parent link="trunk"/>
    <child link="rh_hipassembly"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2217304763960306" upper="0.4363323129985824" effort="150" velocity="12.0"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_hipassembly">
    <inertial>
      <origin xyz="0.04263 0.0 0.16931"/>
      <mass value="2.93"/>
      <inertia ixx="0.05071" iyy="0.05486" izz="0.00571" ixy="-4e-05" ixz="-0.00159" iyz="-5e-05"/>
    </inertial>
  </link>
  <joint name="rh_hfe_joint" type="revolute">
    <origin xyz="0.08 0 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="rh_hipassembly"/>
    <child link="rh_upperleg"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2217304763960306" upper="0.8726646259971648" effort="150" velocity="12.0"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_upperleg">
    <inertial>
      <origin xyz="0.15074 0.02625 0.0"/>
      <mass value="2.638"/>
      <inertia ixx="0.00368" iyy="0.02719" izz="0.02811" ixy="0.00302" ixz="-0.0001" iyz="2e-05"/>
    </inertial>
  </link>
  <joint name="rh_kfe_joint" type="revolute">
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
    <parent link="rh_upperleg"/>
    <child link="rh_lowerleg"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.3490658503988659" upper="2.443460952792061" effort="150" velocity="12.0"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_lowerleg">
    <inertial>
      <origin xyz="0.1254 -4e-05 0.0001"/>
      <mass value="0.881"/>
      <inertia ixx="0.00047" iyy="0.01256" izz="0.01233" ixy="-6e-05" ixz="1e-05" iyz="0.0"/>
    </inertial>
  </link>
  <joint name="rh_foot_joint" type="fixed">
    <origin xyz="0.341 0 0" rpy="1.5707963267948966 0 -1.5707963267948966"/>
    <parent link="rh_lowerleg"/>
    <child link="rh_foot"/>
  </joint>
  <link name="rh_foot">
    <collision>
      <geometry>
        <sphere radius="0.02175"/>
      </geometry>
    </collision>
  </link>
</robot>
