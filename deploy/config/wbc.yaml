# groove-wbc: the whole-body controller (components/control/.../whole_body_controller.hpp).
robot:
  urdf: ../../hal/hyq/hyq.urdf           # paths are relative to this file
  joint_map: ../../hal/hyq/hyq_joint_map.yaml
bridge:
  rate_hz: 1000.0            # HAL rate (the wbc answers every hal/state tick): the bridge's own key, so one
                             #   --set reaches every process; a process behind a bridge at another rate stops
wbc:
  decimation: 1              # compute every N-th tick, hold the torques between (6 at an 800 Hz bridge is the paper's 133 Hz)
  input_timeout_s: 0.5       # wait this long for the inputs of a tick before skipping it
  input_slack_ticks: 0       # accept inputs this many ticks older (real time; 0 = lockstep: tick k itself)
  kp_com: [100.0, 100.0, 100.0]       # 1/s^2, CoM PD (eq. 5), world x y z
  kd_com: [20.0, 20.0, 20.0]          # 1/s
  kp_base: [100.0, 100.0, 100.0]      # 1/s^2, base orientation PD (eq. 6)
  kd_base: [20.0, 20.0, 20.0]         # 1/s
  s_diag: [1.0, 1.0, 1.0, 10.0, 10.0, 10.0]   # S of eq. 7: force, moment weights
  alpha: 0.001                        # weight of the force regulariser
  w_diag: [1.0, 1.0, 1.0]             # W of eq. 7 per foot, world x y z
  f_min_N: 10.0                       # normal force bounds per stance foot
  f_max_N: 1500.0
  kp_swing: [1500.0, 1500.0, 1500.0]  # N/m, swing foot Cartesian impedance, world axes
  kd_swing: [80.0, 80.0, 80.0]        # N s/m
  base_com_approximation: false       # the paper's x_com = CoM of the base body
  torque_limits_in_qp: false          # joint-torque limits as QP rows
  torque_limit_margin: 1.0            # fraction of the URDF effort limit used
  fallback_blend_s: 0.2               # s, last feasible forces fade out after a QP failure
  idle_damping_Nm_s_rad: 5.0          # joint damping commanded while the inputs are not usable
  joint_kp_Nm_rad: [150.0, 150.0, 150.0]  # HAA HFE KFE: joint impedance of the HAL's low-level loop, HyQ-style (0: pure torque)
  joint_kd_Nm_s_rad: [6.0, 6.0, 6.0]
  joint_impedance_in_swing: false     # false: swing legs only get kp_swing/kd_swing, isotropic at the foot, so a
                                      #   foot that meets a wall early is pressed into it, not along it
