groove_add_unit_test(planning_test
  SOURCES support_triangle_test.cpp swing_trajectory_test.cpp plane_estimate_test.cpp crawl_planner_test.cpp bridge_gate_test.cpp
          contact_source_test.cpp mode_machine_test.cpp gait_sequencer_test.cpp foothold_model_test.cpp
  DEPS groove::planning groove::control groove::test_support)
