# HyQ's safety layer (hal/driver/include/groove/driver/safety_layer.hpp), read by groove-bridge
# (robot.safety in deploy/config/bridge.yaml). Torque, position and velocity limits are not
# repeated here: they are the URDF's <limit effort lower upper velocity> of hyq.urdf beside this
# file (150 N m, the joint ranges, 12 rad/s).
safety:
  # D of the damping torque tau = -D qdot (idle, damping, e-stop and watchdog trips). A damper
  # held over a HAL period is stable for D < 2 I / dt; the lightest HyQ link about its joint (the
  # lower leg about the KFE, I ~ 0.02 kg m^2) gives 40 N m s/rad at 1 kHz, 32 at 800 Hz.
  damping_Nm_s_rad: 10.0
  # No fresh accepted wbc/command for this long -> damping, latched until a mode request.
  # 50 ms is 50 ticks at 1 kHz (40 at 800 Hz): a few controller periods, short against the time
  # a standing HyQ needs to sag noticeably once its joints are only damped.
  watchdog_timeout_s: 0.05
  # Soft limits: a restoring spring-damper inside this band at each end of every joint range.
  soft_limit_margin_rad: 0.05
  soft_limit_stiffness_Nm_rad: 500.0    # 25 N m at the hard limit
  soft_limit_damping_Nm_s_rad: 5.0
  # Largest joint-PD gains accepted in wbc/command (larger ones are rejected and counted).
  kp_max_Nm_rad: 3000.0
  kd_max_Nm_s_rad: 100.0
