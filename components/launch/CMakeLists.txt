# Launch descriptions (YAML) and the process supervisor behind groove-launch. Free of DDS: the
# shell adds heartbeat-based readiness.
groove_add_component(launch
  SOURCES src/launch_description.cpp src/supervisor.cpp
  DEPS groove::runtime yaml-cpp)
