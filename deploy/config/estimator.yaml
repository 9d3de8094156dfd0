# groove-estimator: IMU + leg kinematics (components/estimation/.../base_estimator.hpp; the choice
# of filter, these values and the measured figures: components/estimation/README.md).
robot:
  urdf: ../../hal/hyq/hyq.urdf           # paths are relative to this file
  joint_map: ../../hal/hyq/hyq_joint_map.yaml
bridge:
  rate_hz: 1000.0                       # HAL rate: the bridge's own key, so one --set reaches every
                                        #   process; a process behind a bridge at another rate stops
estimator:
  input_timeout_s: 0.5                  # wait this long for the planner's schedule of tick k-1
  input_slack_ticks: 0                  # accept a schedule this many ticks older (real time; 0 = lockstep)
  initial_base_position_W: [0.0, 0.0, 0.5957]   # m, where the robot starts (world origin convention)
  initial_base_yaw_rad: 0.0             # the world frame's heading: the robot's at start-up
  # IMU: sigma per sample at bridge.rate_hz; bias walks per sqrt(s)
  gyro_noise_rad_s: 2.0e-4
  gyro_bias_prior_rad_s: 0.005
  gyro_bias_walk_rad_s_sqrt_s: 1.0e-5
  orientation_noise_rad: 0.001
  accel_noise_m_s2: 0.05
  accel_bias_prior_m_s2: 0.1
  accel_bias_walk_m_s2_sqrt_s: 1.0e-4
  # Legs
  position_process_noise_m_sqrt_s: 1.0e-4
  stance_foot_noise_m_sqrt_s: 0.002
  swing_foot_noise_m_sqrt_s: 10.0
  initial_velocity_noise_m_s: 0.01
  kinematic_position_noise_m: 0.002
  kinematic_velocity_noise_m_s: 0.02
  no_contact_noise_scale: 10000.0
  contact_force_N: 40.0
  slip_velocity_m_s: 0.03
  slip_filter_time_s: 0.02
