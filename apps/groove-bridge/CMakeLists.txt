# groove::bridge: what the bridge executable needs besides wiring — its parameter files ->
# SafetyConfig and SimConfig (so the physics tests and the plant benchmark run the shipped
# settings), the start pose on the terrain, the drivers --driver can name and the bridge loop's
# parameters (the loop itself and the hal/status report are hal/driver's). No DDS in the library.
groove_add_component(bridge
  SOURCES src/bridge_config.cpp src/start_pose.cpp src/bridge_setup.cpp
  DEPS groove::sim groove::driver groove::model groove::runtime)

groove_add_executable(groove-bridge SOURCES main.cpp DEPS groove::bridge groove::runtime)
