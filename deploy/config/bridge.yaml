# groove-bridge: the HAL process (apps/groove-bridge/README.md). Paths are relative to this file.
robot:
  urdf: ../../hal/hyq/hyq.urdf
  joint_map: ../../hal/hyq/hyq_joint_map.yaml
  safety: ../../hal/hyq/safety.yaml      # safety layer: damping, watchdog, soft limits, gain bounds
bridge:
  rate_hz: 1000.0               # HAL rate (--rate); the paper's low-level loop ran at 800 Hz
  lockstep_timeout_s: 0.5       # lockstep: longest wait for the wbc/command of a tick (writer matched)
  start_wait_s: 30.0            # wait for a controller (wbc/command writer) before tick 0 (both clocks)
  start_readers: 1              # ... and this many hal/state readers (each process of the launch that reads it)
  start_on_activation: false    # then hold tick 0 until activated (deterministic lockstep scenarios; real time: no drop before it)
  status_rate_hz: 50.0          # hal/status publication rate
  start: standing               # resting | standing (--start)

# The simulated plant (--driver sim): hal/sim/README.md explains the models and these values.
sim:
  terrain: terrain_flat.yaml    # terrain_slope30.yaml, terrain_slope30_mu03.yaml, terrain_vgroove50.yaml
  wall_angle_deg: 0.0           # > 0: every V-groove wall of the terrain gets this angle (scenario variants)
  wall_mu: 0.0                  # > 0: every V-groove wall gets this friction coefficient (mu_true)
  disturbances: none            # or a schedule file (hal/sim/include/groove/sim/disturbance_yaml.hpp)
  seed: 1                       # sensor noise
  contact:                      # foot sphere vs terrain (contact_model.hpp)
    stiffness: 2.0e6            # N/m^1.5: 2.2 mm penetration per standing foot
    exponent: 1.5
    dissipation_s_m: 5.0
    tangential_stiffness_N_m: 2.0e5
    tangential_damping_N_s_m: 1.0e3
    stick_fraction: 0.9
    engagement_force_N: 1.0
    relaxation_time_s: 0.005
  actuators:                    # on top of the URDF's effort and position limits
    viscous_friction_from_urdf: true   # <dynamics damping> (0.1 N m s/rad on HyQ)
    stop_stiffness_Nm_rad: 2000.0      # hard-limit stops: 0.05 rad into the stop holds 100 N m
    stop_damping_Nm_s_rad: 20.0
    lag_time_constant_s: 0.0           # first-order torque-tracking lag; 0: ideal torque source
    coulomb_friction_Nm: 0.0           # >= 0, every joint: -c tanh(qd / eps) opposing the joint's motion
    coulomb_velocity_scale_rad_s: 0.01 # eps: >= 99 % of c above 0.027 rad/s (hal/sim/README.md)
  # The plant differs from the URDF the controllers use (they are not told); 1 / 0: no difference.
  model_error:
    mass_scale: 1.0             # > 0 (0.01..100): every link's mass and rotational inertia x this
  payload:                      # a point mass rigidly fixed to the trunk (not scaled by mass_scale)
    mass_kg: 0.0                # >= 0
    com_offset_m: [0.0, 0.0, 0.0]  # trunk frame, from the trunk's own CoM
  quaternion_stabilization_per_s: 10.0
  integrator:                   # CVODE; the choice is measured in hal/sim/README.md
    method: bdf                 # bdf | adams
    iteration: newton           # newton (dense, Eigen LU) | fixed_point
    restart_on_input_change: false
    jacobian_max_age_steps: 500
    lsetup_max_age_steps: 100
    lsetup_max_gamma_change: 10.0
    max_step_s: 0.0             # 0: no limit (the tick is the stop time anyway)
    max_order: 0                # 0: the method's maximum
  tolerances:
    relative: 1.0e-4
    position: 1.0e-6            # m, rad
    velocity: 1.0e-4            # m/s, rad/s
    anchor_m: 1.0e-6
  rk4_step_s: 0.0               # > 0: the RK4 oracle at this step instead of CVODE (tests only)
  noise:                        # y = x + bias + stddev * N(0, 1), per joint / per IMU axis
    latency_ticks: 0            # 0..1000: hal/state of tick k carries the sample of tick k - latency (ground truth: none)
    q_bias_rad: 0.0
    q_stddev_rad: 0.0
    qd_bias_rad_s: 0.0
    qd_stddev_rad_s: 0.0
    tau_bias_Nm: 0.0
    tau_stddev_Nm: 0.0
    orientation_bias_rad: [0.0, 0.0, 0.0]
    orientation_stddev_rad: [0.0, 0.0, 0.0]
    gyro_bias_rad_s: [0.0, 0.0, 0.0]
    gyro_stddev_rad_s: [0.0, 0.0, 0.0]
    accel_bias_m_s2: [0.0, 0.0, 0.0]
    accel_stddev_m_s2: [0.0, 0.0, 0.0]
  # Joints in project order LF RF LH RH x HAA HFE KFE, for flat ground. Every foot is put on the
  # terrain (apps/groove-bridge/include/groove/bridge/start_pose.hpp): the base tilts by
  # terrain_tilt_fraction of the support plane's inclination, each foot moves vertically onto the
  # terrain and the leg IK gives the joints; the base height makes the feet touch (+ clearance_m).
  # Flat ground and the symmetric V-groove keep these joints and orientation exactly.
  poses:
    standing:
      # FACTS.md 5.1: HAA -0.2, HFE +-0.75, KFE -+1.5; base 0.5957 m above flat ground
      joints_rad: [-0.2, 0.75, -1.5, -0.2, 0.75, -1.5, -0.2, -0.75, 1.5, -0.2, -0.75, 1.5]
      rpy_deg: [0.0, 0.0, 0.0]
      xy_m: [0.0, 0.0]
      clearance_m: 0.0
      # 0.5: on the 30° incline the base pitches 15° nose-up. Level (0) the hind feet are out of
      # reach; parallel (1) the vertical through the CoM falls 0.26 m behind the middle of the
      # feet (the hind legs carry ~90 %). At 0.5 it is 0.14 m behind and every joint stays
      # >= 0.3 rad inside its range.
      terrain_tilt_fraction: 0.5
    resting:                    # legs folded, feet on the ground; the joints are damped until activated
      joints_rad: [-0.2, 1.1, -2.35, -0.2, 1.1, -2.35, -0.2, -1.1, 2.35, -0.2, -1.1, 2.35]
      rpy_deg: [0.0, 0.0, 0.0]
      xy_m: [0.0, 0.0]
      clearance_m: 0.0
      terrain_tilt_fraction: 1.0  # the trunk lies parallel to the ground, the folded legs unchanged
