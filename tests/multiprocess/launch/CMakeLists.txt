set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/launch)
file(MAKE_DIRECTORY ${work_dir})
add_test(NAME launch_supervises_exchange
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_launch_tests.sh $<TARGET_FILE:groove-launch>
          ${CMAKE_CURRENT_SOURCE_DIR}/exchange.launch.yaml 14
  WORKING_DIRECTORY ${work_dir})
set_tests_properties(launch_supervises_exchange PROPERTIES LABELS multiprocess TIMEOUT 180)
