# groove-sweep end to end (run_sweep_tests.sh): a bad sweep file, three 0.2 m cells of the V-groove
# walk two at a time with their envelope checked, --resume, and a clean stop on SIGINT.
# DDS domains 150-155.
set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/sweep)
file(MAKE_DIRECTORY ${work_dir})
add_test(NAME sweep_small_vgroove
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_sweep_tests.sh $<TARGET_FILE:groove-sweep> ${CMAKE_CURRENT_SOURCE_DIR}
  WORKING_DIRECTORY ${work_dir})
set_tests_properties(sweep_small_vgroove PROPERTIES LABELS multiprocess TIMEOUT 600)

# The shipped sweeps (deploy/sweeps/) stay valid: every cell of each passes groove-launch --check
# (keys the launch's processes have, values that parse); nothing runs, no DDS.
foreach(name vgroove-terrain vgroove-robot vgroove-rates)
  add_test(NAME sweep_${name}_checks
    COMMAND $<TARGET_FILE:groove-sweep> ${GROOVE_SOURCE_ROOT}/deploy/sweeps/${name}.yaml --check)
  set_tests_properties(sweep_${name}_checks PROPERTIES LABELS multiprocess TIMEOUT 120)
endforeach()
