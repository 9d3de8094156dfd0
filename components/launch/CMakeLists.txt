# Launch descriptions (YAML) and the process supervisor behind groove-launch; sweep files, their
# grid and the cells' outcomes behind groove-sweep. Free of DDS: the shell adds heartbeat-based
# readiness.
groove_add_component(launch
  SOURCES src/launch_description.cpp src/supervisor.cpp src/sweep.cpp src/sweep_result.cpp src/chain.cpp
  DEPS groove::runtime yaml-cpp
  PRIVATE_DEPS groove::config)
