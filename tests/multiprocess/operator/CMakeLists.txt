# The README's operator start-up sequence, sent with groove-mode to bridge + wbc + planner.
set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/operator)
file(MAKE_DIRECTORY ${work_dir})
add_test(NAME operator_start_up_sequence
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_operator.sh ${CMAKE_BINARY_DIR}/bin ${GROOVE_SOURCE_ROOT}/deploy/config 58
  WORKING_DIRECTORY ${work_dir})
set_tests_properties(operator_start_up_sequence PROPERTIES LABELS multiprocess TIMEOUT 300)
