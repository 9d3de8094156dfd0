# groove-scenario: drives a simulated run (activates the bridge) and judges it against
# sim/ground_truth as it goes (components/evaluation/.../run_evaluator.hpp has the definitions).
# Simulation only: it needs the bridge's ground truth.
bridge:
  rate_hz: 1000.0            # HAL rate: the bridge's own key, so one --set reaches every process
scenario:
  activate: true             # request activation of the bridge (system/mode) at the first tick
  settle_s: 1.0              # sim time before the figures are judged
  time_limit_s: 400.0        # sim time; the run ends here if nothing else ended it
  end_hold_s: 1.0            # after the crawl ended (planner back in stand), judge this much longer
  halt_hold_s: 5.0           # after the planner halted: the robot must hold on its feet (no fall) this long
  progress_interval_s: 10.0  # sim time between progress lines
  discovery_timeout_s: 60.0  # wall time to wait for the bridge's ground truth
  fall_tilt_deg: 30.0        # fell: the base tilted more than this
  fall_drop_m: 0.15          # fell: the CoM dropped more than this below its start height
  loaded_force_N: 20.0       # cone figures: a contact counts as loaded above this true normal force
  fail_on_limits: false      # exit 1 when a limit below is violated (tests); false: report only
limits:                      # checked at the end of the run
  min_distance_m: 0.0                 # CoM travel
  max_stance_slip_m: 0.002            # net contact-point slip per stance phase
  min_grf_inside_percent: 100.0       # ticks with every desired GRF inside the controller's pyramids
  max_qp_failures: 0                  # ticks whose QP was not solved to optimality
  max_com_error_m: 0.05               # CoM tracking
  require_crawl_end: false            # the planner must have ended its crawl (stand after crawl)
  # estimator/state against ground truth (checked when the estimator ran)
  max_velocity_rmse_m_s: 0.02
  max_height_error_m: 0.01
  max_roll_pitch_error_deg: 0.5
  max_drift_percent: 2.0
warnings:                    # checked like the limits, reported as warnings (failing limits from Step 14 on)
  min_actual_grf_in_controller_cone_percent: 99.0   # actual (ground-truth) loaded stance forces inside the mu_controller cone
  max_stance_slip_from_touchdown_m: 0.002           # net slip per stance phase, counted from the first touch-down
