# groove-estimator: IMU + leg kinematics (components/estimation/.../base_estimator.hpp).
robot:
  urdf: ../../hal/hyq/hyq.urdf           # paths are relative to this file
  joint_map: ../../hal/hyq/hyq_joint_map.yaml
estimator:
  rate_hz: 1000.0
  input_timeout_s: 0.5                  # wait this long for the planner's schedule of tick k-1
  bias_window_s: 0.5                    # robot still at start-up: IMU biases from this window
  still_gyro_rad_s: 0.05
  initial_base_position_W: [0.0, 0.0, 0.5957]   # m, where the robot starts (world origin convention)
  accel_noise_m_s2: 0.5
  position_process_noise_m: 0.0001
  stance_foot_noise_m: 0.0001
  swing_foot_noise_m: 1.0
  kinematic_position_noise_m: 0.002
  kinematic_velocity_noise_m_s: 0.02
  no_contact_noise_scale: 10000.0
  contact_force_N: 40.0
  slip_velocity_m_s: 0.1
  slip_noise_scale: 100.0
  orientation_noise_rad: 0.002
