# Step 9: the V-groove walk of deploy/launch/vgroove.yaml as CI runs it — every component its own
# process (recorder, estimator, planner, wbc, scenario, bridge in lockstep with sensor noise), the
# report written at the end — over 1 m, asserted on summary.json: no fall, the crawl ended, the
# Step 6 criteria (stance slip < 2 mm, every desired GRF inside the pyramids, no QP failure) and
# the Step 7 estimator criteria; and the same launch twice giving identical figures.
# DDS domains 70 and 68.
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
