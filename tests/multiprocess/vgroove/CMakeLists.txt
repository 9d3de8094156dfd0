# Step 9: the V-groove walk of deploy/launch/vgroove.yaml as CI runs it — every component its own
# process (recorder, estimator, planner, wbc, scenario, bridge in lockstep with sensor noise), the
# report written at the end — over 1 m, asserted on summary.json: no fall, the crawl ended, the
# Step 6 criteria (stance slip < 2 mm, every desired GRF inside the pyramids, no QP failure), the
# Step 7 estimator criteria, the Step 12 figures present with the run's own μ (and the cone share
# recomputed from the CSV files); the same launch twice giving identical figures; and two
# variants beyond the crawl (55° walls, μ_true 0.6) that must stop safely with their reason and
# hold on four feet (scenario.halt_hold_s) instead of falling.
# DDS domains 70, 68, 69 and 96.
set(launch_file ${GROOVE_SOURCE_ROOT}/deploy/launch/vgroove.yaml)
set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/vgroove_1m)
file(MAKE_DIRECTORY ${work_dir})
add_test(NAME vgroove_scenario_1m
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_scenario.sh $<TARGET_FILE:groove-launch> ${launch_file} 70
          --set scenario.distance_m=1.0
          --check --equal fell=false --equal final_planner_mode=stand --min distance_m=1.0
                  --max max_stance_slip_m=0.002 --min grf_inside_percent=100 --max qp_failures=0
                  --max velocity_rmse_m_s=0.02 --max max_height_error_m=0.01
                  --max max_roll_pitch_error_deg=0.5 --max horizontal_drift_percent=2.0
                  --max feedback_ratio=0.18
                  --min actual_grf_contacts=100000 --equal mu_controller_min=0.5 --equal mu_true_min=0.7
                  --min max_actual_friction_ratio=0.0 --min settle_slip_m=0.0 --min force_tracking_samples=100000
                  --files run.mcap scenario.json report.html fig3_lf_contact_force.png
                          fig4_force_distribution.png com_tracking.png qp_solve_time.png estimator.png
  WORKING_DIRECTORY ${work_dir})
set_tests_properties(vgroove_scenario_1m PROPERTIES LABELS multiprocess TIMEOUT 900)

set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/vgroove_deterministic)
file(MAKE_DIRECTORY ${work_dir})
add_test(NAME vgroove_lockstep_deterministic
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../crawl/same_run_twice.sh $<TARGET_FILE:groove-launch> ${launch_file} 68
          --set scenario.distance_m=0.2
  WORKING_DIRECTORY ${work_dir})
set_tests_properties(vgroove_lockstep_deterministic PROPERTIES LABELS multiprocess TIMEOUT 900)

# Beyond the crawl: the planner's safe stop (components/planning/README.md) must halt with the
# reason the README's symptom table names, and the robot must not fall in the 5 s that follow.
foreach(variant "55deg;69;sim.wall_angle_deg=55;the stance does not hold the trunk"
                "mu06;96;sim.wall_mu=0.6;a stance foot keeps sliding")
  list(GET variant 0 name)
  list(GET variant 1 domain)
  list(GET variant 2 setting)
  list(GET variant 3 reason)
  set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/vgroove_${name})
  file(MAKE_DIRECTORY ${work_dir})
  add_test(NAME vgroove_${name}_stops_safely
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_scenario.sh $<TARGET_FILE:groove-launch> ${launch_file} ${domain}
            --set ${setting}
            --check --equal fell=false --equal final_planner_mode=halted --log "planner.log=halted (${reason}"
                    --files run.mcap scenario.json report.html
    WORKING_DIRECTORY ${work_dir})
  set_tests_properties(vgroove_${name}_stops_safely PROPERTIES LABELS multiprocess TIMEOUT 600)
endforeach()
