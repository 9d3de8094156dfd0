# groove-bridge with a test commander and a probe over DDS (domains 45 and 46).
groove_add_executable(bridge_commander SOURCES bridge_commander.cpp DEPS groove::bridge groove::runtime)
groove_add_executable(bridge_probe SOURCES bridge_probe.cpp DEPS groove::runtime)

set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/watchdog)
file(MAKE_DIRECTORY ${work_dir})
add_test(NAME bridge_watchdog_nan_and_mode
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_bridge_watchdog.sh $<TARGET_FILE:groove-bridge> $<TARGET_FILE:groove-mode>
          $<TARGET_FILE:bridge_commander> $<TARGET_FILE:bridge_probe> ${GROOVE_SOURCE_ROOT}/deploy/config/bridge.yaml 45
  WORKING_DIRECTORY ${work_dir})
set_tests_properties(bridge_watchdog_nan_and_mode PROPERTIES LABELS multiprocess TIMEOUT 180)

set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/realtime)
file(MAKE_DIRECTORY ${work_dir})
add_test(NAME bridge_realtime_pacing
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_bridge_realtime.sh $<TARGET_FILE:groove-bridge> $<TARGET_FILE:groove-mode>
          $<TARGET_FILE:bridge_commander> ${GROOVE_SOURCE_ROOT}/deploy/config/bridge.yaml 46
  WORKING_DIRECTORY ${work_dir})
set_tests_properties(bridge_realtime_pacing PROPERTIES LABELS multiprocess TIMEOUT 120)
