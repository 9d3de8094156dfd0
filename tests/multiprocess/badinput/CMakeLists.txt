# Bad input on every input topic of every component (Step 11), lockstep, DDS domain 76: NaN, Inf,
# out-of-range and stale-tick values (GROOVE_FAULTS on each process), malformed CDR payloads and
# pushes the bridge must refuse (badinput_writer). The processes are started by hand with
# tests/multiprocess/faults/lib.sh.
groove_add_executable(badinput_writer SOURCES badinput_writer.cpp DEPS groove::runtime groove::topic_tool)
set_target_properties(badinput_writer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/badinput_every_input)
file(MAKE_DIRECTORY ${work_dir})
add_test(NAME badinput_every_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_badinput.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/tests
          ${GROOVE_SOURCE_ROOT}/deploy/config 76 ${GROOVE_SOURCE_ROOT}/tests/fuzz/msgs/corpus
  WORKING_DIRECTORY ${work_dir})
set_tests_properties(badinput_every_input PROPERTIES LABELS multiprocess TIMEOUT 240)
