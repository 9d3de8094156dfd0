# groove::planning — the quasi-static crawl planner: mode machine, CoM shifts inside the support
# triangles, swing-foot trajectories, touch-down handling, terrain normals (from a terrain
# description or estimated from the footholds), the gate between operator commands and the bridge's
# mode. No middleware here.
groove_add_component(planning
  SOURCES
    src/bridge_gate.cpp
    src/contact_source.cpp
    src/crawl_config.cpp
    src/crawl_planner.cpp
    src/foothold_model.cpp
    src/gait_sequencer.cpp
    src/mode_machine.cpp
    src/plane_estimate.cpp
    src/robot_kinematics.cpp
    src/support_triangle.cpp
    src/swing_trajectory.cpp
    src/terrain_map.cpp
  DEPS groove::model groove::terrain groove::types Eigen3::Eigen)
