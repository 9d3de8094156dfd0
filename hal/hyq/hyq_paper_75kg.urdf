<?xml version="1.0"?>
<!--
  HyQ scaled to the masses of the paper: a VARIANT of hyq.urdf (beside this file), for
  reproducing figures that depend on Focchi et al.'s "75 kg (47 kg base)" HyQ (see
  ../shared/reference/hyq/FACTS.md section 1.2: no published HyQ description has that split).

  Derived from hyq.urdf, whose figures come from iit-DLSLab/hyq-description (Apache License 2.0):
  every origin, axis, limit, centre of mass and the foot spheres are unchanged; only masses and
  inertias are scaled, so each link keeps its mass distribution:
    trunk                      58.96 kg -> 47 kg     (mass and inertia x 47 / 58.96)
    hip assembly, upper leg,   6.449 kg -> 7 kg per leg, (75 - 47) / 4
    lower leg                  (masses and inertias x 7 / 6.449)
  Total 75 kg. Use hyq.urdf for the plant and the controller; use this file only where a test
  reproduces the paper's mass figures, and say so.
-->
<robot name="hyq_paper_75kg">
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
      <mass value="47"/>
      <inertia ixx="1.253594028" iyy="6.777049891" izz="7.330191345" ixy="0.02261914858" ixz="-0.1619323779" iyz="-0.003556886024"/>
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
      <mass value="3.180338037"/>
      <inertia ixx="0.05504264227" iyy="0.05954721662" izz="0.006197860133" ixy="-4.341758412e-05" ixz="-0.001725848969" iyz="-5.427198015e-05"/>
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
      <mass value="2.863389673"/>
      <inertia ixx="0.003994417739" iyy="0.02951310281" izz="0.03051170724" ixy="-0.003278027601" ixz="0.0001085439603" iyz="2.170879206e-05"/>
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
      <mass value="0.9562722903"/>
      <inertia ixx="0.0005101566134" iyy="0.01363312141" izz="0.01338347031" ixy="6.512637618e-05" ixz="-1.085439603e-05" iyz="0"/>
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
      <mass value="3.180338037"/>
      <inertia ixx="0.05504264227" iyy="0.05954721662" izz="0.006197860133" ixy="4.341758412e-05" ixz="0.001725848969" iyz="-5.427198015e-05"/>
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
      <mass value="2.863389673"/>
      <inertia ixx="0.003994417739" iyy="0.02951310281" izz="0.03051170724" ixy="-0.003278027601" ixz="0.0001085439603" iyz="2.170879206e-05"/>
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
      <mass value="0.9562722903"/>
      <inertia ixx="0.0005101566134" iyy="0.01363312141" izz="0.01338347031" ixy="6.512637618e-05" ixz="-1.085439603e-05" iyz="0"/>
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
      <mass value="3.180338037"/>
      <inertia ixx="0.05504264227" iyy="0.05954721662" izz="0.006197860133" ixy="4.341758412e-05" ixz="0.001725848969" iyz="-5.427198015e-05"/>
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
      <mass value="2.863389673"/>
      <inertia ixx="0.003994417739" iyy="0.02951310281" izz="0.03051170724" ixy="0.003278027601" ixz="-0.0001085439603" iyz="2.170879206e-05"/>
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
      <mass value="0.9562722903"/>
      <inertia ixx="0.0005101566134" iyy="0.01363312141" izz="0.01338347031" ixy="-6.512637618e-05" ixz="1.085439603e-05" iyz="0"/>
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
      <mass value="3.180338037"/>
      <inertia ixx="0.05504264227" iyy="0.05954721662" izz="0.006197860133" ixy="-4.341758412e-05" ixz="-0.001725848969" iyz="-5.427198015e-05"/>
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
      <mass value="2.863389673"/>
      <inertia ixx="0.003994417739" iyy="0.02951310281" izz="0.03051170724" ixy="0.003278027601" ixz="-0.0001085439603" iyz="2.170879206e-05"/>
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
      <mass value="0.9562722903"/>
      <inertia ixx="0.0005101566134" iyy="0.01363312141" izz="0.01338347031" ixy="-6.512637618e-05" ixz="1.085439603e-05" iyz="0"/>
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
