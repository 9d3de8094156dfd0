groove_add_executable(stand-check SOURCES stand_check.cpp DEPS groove::runtime groove::sim)
set_target_properties(stand-check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# Step 5: the robot holds its pose for 10 s under the whole-body controller (lockstep, ground truth),
# and recovers from a 100 N lateral push of 0.2 s.
function(groove_stand_test name terrain domain)
  set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  file(MAKE_DIRECTORY ${work_dir})
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_stand.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/tests
            ${GROOVE_SOURCE_ROOT}/deploy/config ${terrain} ${domain} ${ARGN}
    WORKING_DIRECTORY ${work_dir})
  set_tests_properties(${name} PROPERTIES LABELS multiprocess TIMEOUT 600)
endfunction()
groove_stand_test(wbc_stand_flat terrain_flat.yaml 50 --duration-s 10)
groove_stand_test(wbc_stand_vgroove50 terrain_vgroove50.yaml 52 --duration-s 10 --mu 0.5)
groove_stand_test(wbc_push_recovery_flat terrain_flat.yaml 53 --duration-s 6 --push-at-s 2 --push-N 100 --push-duration-s 0.2)
