set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/launch)
file(MAKE_DIRECTORY ${work_dir})
add_test(NAME launch_supervises_exchange
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_launch_tests.sh $<TARGET_FILE:groove-launch>
          ${CMAKE_CURRENT_SOURCE_DIR}/exchange.launch.yaml 14
  WORKING_DIRECTORY ${work_dir})
set_tests_properties(launch_supervises_exchange PROPERTIES LABELS multiprocess TIMEOUT 180)

# groove-launch --print-chain: the per-tick chain from the processes' declared ports (no DDS).
add_test(NAME launch_print_chain
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/print_chain.sh $<TARGET_FILE:groove-launch> ${GROOVE_SOURCE_ROOT}
  WORKING_DIRECTORY ${work_dir})
set_tests_properties(launch_print_chain PROPERTIES LABELS multiprocess TIMEOUT 60)
