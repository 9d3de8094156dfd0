# DDS glue: participants from XML profiles, typed pub/sub, QoS per topic class, the tick
# synchroniser and the HAL rate check, parameter files, logging, shutdown, IDL <-> plain type
# conversions, and message fault injection for tests (GROOVE_FAULTS, off by default).
groove_add_component(runtime
  SOURCES
    src/log.cpp src/shutdown.cpp src/parameters.cpp src/command_line.cpp src/heartbeat.cpp
    src/participant.cpp src/message_registry.cpp src/qos.cpp src/fault_injection.cpp
    src/hal_conversions.cpp src/control_conversions.cpp src/estimation_conversions.cpp
    src/planning_conversions.cpp src/operator_conversions.cpp src/system_conversions.cpp
    src/sim_conversions.cpp src/hal_rate_check.cpp src/ports.cpp src/ticked_node.cpp
  DEPS groove::msgs groove::types Eigen3::Eigen yaml-cpp
  PRIVATE_DEPS groove::config)
target_compile_definitions(groove_runtime PRIVATE
  GROOVE_DEFAULT_DDS_PROFILES_FILE="${GROOVE_SOURCE_ROOT}/deploy/dds/localhost.xml")
