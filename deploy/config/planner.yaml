# groove-planner: the quasi-static crawl planner (components/planning/.../crawl_planner.hpp,
# components/planning/README.md). This file: no terrain description, so each side's terrain plane
# is estimated from its footholds (flat ground, slopes, the V-groove). planner_vgroove50.yaml
# gives the planner the groove's terrain file instead.
robot:
  urdf: ../../hal/hyq/hyq.urdf           # paths are relative to this file
  joint_map: ../../hal/hyq/hyq_joint_map.yaml
bridge:
  rate_hz: 1000.0            # HAL rate (one reference per hal/state tick): the bridge's own key, so one
                             #   --set reaches every process; a process behind a bridge at another rate stops
planner:
  input_timeout_s: 0.5       # wait this long for the inputs of a tick before skipping it
  input_slack_ticks: 0       # accept inputs this many ticks older (real time; 0 = lockstep: tick k itself)
gait:                        # crawl order LH, LF, RH, RF; one cycle = 4 x (shift + swing)
  max_step_length_m: 0.25    # bound on the commanded step per cycle (step_length or speed x cycle time)
  max_yaw_rate_rad_s: 0.2
  step_height_m: 0.10        # swing clearance along the terrain normal
  swing_duration_s: 1.0
  shift_duration_s: 1.0      # CoM shift (minimum jerk) before each lift-off, all four feet down
  stability_margin_m: 0.12   # CoM projection to every edge of the support triangle during a swing
  foot_offset_x_m: 0.3674    # nominal footholds (+-x, +-y) about the gait centre: HyQ's standing
  foot_offset_y_m: 0.3233    #   pose, FACTS.md 5.1
  follow_slope: false        # false: level trunk (the paper); true: parallel to the footholds' plane
stand:
  com_height_m: 0.528        # CoM above the mean foot-centre height; 0 = keep the height at stand-up
                             #   (0.528: HyQ's standing pose, CoM 0.5496 m above ground, feet r 0.02175)
  sit_com_height_m: 0.30     # sit-down goes this low, or as low as the legs reach the footholds
  stand_up_duration_s: 2.0
  sit_down_duration_s: 2.0
touch_down:
  contact_source: auto       # auto | probability | joint_torque; auto: probability with
                             #   --state-source ground-truth, joint torques with the estimator
  contact_probability_threshold: 0.5
  contact_force_threshold_N: 20.0     # along the normal; = 1.3 cm of swing-impedance error at 1500 N/m
  early_contact_fraction: 0.5         # contacts before half the swing are ignored
  search_depth_m: 0.08                # past the target along -n, then halt
  search_speed_m_s: 0.15              # peak speed of the search
handover:                    # a foot's force moves off it before a lift-off and onto it after a touch-down
  unload_duration_s: 0.25    # the last part of the shift (CoM nearly at rest) that unloads the foot about to swing
  load_duration_s: 0.25      # after a touch-down
safe_stop:                   # while crawling: halt, land the swing foot, hold on four feet, when the stance stops holding the robot
  max_orientation_error_deg: 2.0      # base orientation vs reference; a walk stays below 0.5 deg (closing notes)
  max_slip_duration_s: 0.15           # the estimator's "a stance foot slips" without a break; a walk's longest is 0.06 s
  landing_duration_s: 0.25            # the swing foot's way down to the terrain under it
terrain:
  file: ""                   # terrain description (hal/sim schema), relative to this file; "" = estimate
  mu: 0.5                    # the controller's friction coefficient (the paper's conservative 0.5)
  plane_window: 10           # footholds per side in the plane estimate
  plane_min_spread_m: 0.005  # spread (standard deviation) below which footholds do not span a direction
  lateral_probe_m: 0.05      # when estimating: targets alternately 5 cm up and down each side's plane
  plane_sample_spacing_m: 0.01        # when estimating: a stance foot that moved 1 cm adds a sample
  plane_sample_settle_s: 0.01         # when estimating: the planes start from the feet as loaded 10 ms into the stand-up
  prior_force_threshold_N: 50.0       # a side's contact force direction is the first prior above this
scenario:
  step_length_m: 0.15        # step of --auto-start crawl
  yaw_rate_rad_s: 0.0        # yaw rate of --auto-start crawl
  distance_m: 0.0            # stop once the CoM is this far (horizontally) from the crawl start; 0 = never
