# HyQ's safety layer (hal/driver/include/groove/driver/safety_layer.hpp), read by groove-bridge
# (robot.safety in deploy/config/bridge.yaml). Torque, position and velocity limits are not
# repeated here: they are the URDF's <limit effort lower upper velocity> of hyq.urdf beside this
# file (150 N m, the joint ranges, 12 rad/s).
safety:
  # D of the damping torque tau = -D qdot (idle and e-stop). A damper
  # held over a HAL period is stable for D < 2 I / dt; the lightest HyQ link about its joint (the
  # lower leg about the KFE, I ~ 0.02 kg m^2) gives 40 N m s/rad at 1 kHz, 32 at 800 Hz.
  damping_Nm_s_rad: 10.0
  # No fresh accepted wbc/command for this long -> damping, latched until a mode request.
  # 50 ms is 50 ticks at 1 kHz (40 at 800 Hz): a few controller periods, short against the time
  # a standing HyQ needs to sag noticeably once its joints are only damped.
  watchdog_timeout_s: 0.05
  # Commands that come, but too seldom: fewer than min_command_share of the ticks of the last
  # command_window_s (in active) with a fresh accepted command -> damping too. The simulated HyQ
  # crawled the V-groove with 40 % of its commands lost (60 % of the ticks with one), slipped more
  # than 2 mm with 60 % lost, and fell, still active, with 80 % lost. With 30 % over 0.2 s, 40 %
  # lost never trips (60 of 200 ticks is 8 standard deviations below the mean) and 80 % trips at
  # once (README "Faults").
  command_window_s: 0.2
  min_command_share: 0.3
  # Soft limits: a restoring spring-damper inside this band at each end of every joint range.
  soft_limit_margin_rad: 0.05
  soft_limit_stiffness_Nm_rad: 500.0    # 25 N m at the hard limit
  soft_limit_damping_Nm_s_rad: 5.0
  # Largest joint-PD gains accepted in wbc/command (larger ones are rejected and counted).
  kp_max_Nm_rad: 3000.0
  kd_max_Nm_s_rad: 100.0
  # Controlled lowering, the mode "damping" (a watchdog trip or a damping request; the law is in
  # hal/driver/include/groove/driver/safety_layer.hpp). Joint damping alone let HyQ drop at
  # 1.7 m/s in the V-groove; instead the joint targets move linearly from the joints at the trip
  # by the fold below, under a joint PD, and the torque that held the robot at the trip (its
  # weight, the feet pressed into the 50-degree walls) stays in force, then the folded posture is
  # held until a mode request. The numbers were chosen in the lockstep V-groove crawl (sim, wbc,
  # planner, ground-truth base state, one process) with the controller lost at 21 moments over a
  # crawl cycle (every phase of shift and swing): the largest tilt of the trunk while it sinks and
  # rests is quoted; then checked with the kill matrix (README "Faults").
  lowering:
    # 1.5 s: the trunk sinks ~0.16-0.17 m at a peak of 0.13-0.18 m/s (the kill matrix rejects
    # 1 m/s) and is at rest ~2 s after the trip; tilt up to 4.6 degrees. 1.0 s: up to 0.23 m/s,
    # 6.2 degrees; 2.0 s: 0.12 m/s, 4.3 degrees, but a slower test with a process dead (one tick
    # per lockstep timeout).
    duration_s: 1.5
    # Target change per joint [HAA, HFE, KFE] of the front (LF, RF) and hind (LH, RH) legs, rad,
    # from the joints at the trip (each target stops at its soft band's edge): every knee flexes
    # by 0.6 rad (front KFE towards its lower limit, hind towards its upper) and every hip by
    # half of that the other way. Thigh (0.35 m) and shank (0.341 m) are nearly equal, so the
    # leg keeps its hip-to-foot direction and the foot its place under the hip: the CoM stays
    # over the support the controller left it on, also on three feet. HAA keeps its angle: the
    # feet stay where the walls hold them. A fixed target posture instead (all HAA -0.32, HFE
    # +-1.10, KFE -+2.21, the held torque faded out) pushed the trunk sideways over feet the crawl
    # had shifted and turned the robot over (144 degrees, wbc cell); a 0.9 rad knee fold tilted
    # it 37 degrees.
    fold_front_rad: [0.0, 0.3, -0.6]
    fold_hind_rad: [0.0, -0.3, 0.6]
    # Joint PD of the lowering [HAA, HFE, KFE], N m/rad and N m s/rad, within kp_max_Nm_rad and
    # kd_max_Nm_s_rad below, kd far under the 40 N m s/rad a 1 kHz damper on the lightest link
    # allows. HFE and KFE 600: the legs follow the fold (300 let the trunk drop at 0.37 m/s and
    # tilt 60 degrees). HAA soft: a folding leg's foot has to move outwards from the hip to stay
    # where it is on a wall, and a stiff HAA dragged the feet down the walls (450: 72 degrees of
    # tilt, 600: 99); 75 and 300 held (11 and 5.8 degrees).
    kp_Nm_rad: [200.0, 600.0, 600.0]
    kd_Nm_s_rad: [10.0, 15.0, 15.0]
    # A joint read this far past one of its hard limits while lowering is taken for a sensor
    # fault: pure damping from then on. The lowering itself keeps every joint inside its limits
    # (in the kill matrix at least 0.022 rad inside); only an impact pushes a joint deeper into
    # its stop (the simulated stops, 2000 N m/rad, went 0.22 rad deep in falls), and a robot
    # that falls is left to damping as well.
    reading_margin_rad: 0.1
  # Re-activation from damping: the command takes over from the lowering's torque linearly in
  # this time (from idle, whose damping holds nothing, at once). 0.1 s = 100 ticks at 1 kHz: the
  # hand-over from the hold to the controller's first commands stepped 62-80 N m in one tick
  # without it, at most 1 N m per tick with it (in-process crawl); it spans the 20 ms (one
  # hal/status period) a planner takes to see the activation.
  activation_blend_s: 0.1
