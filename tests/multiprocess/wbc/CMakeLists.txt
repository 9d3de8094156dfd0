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
# The 30° incline (μ_true 0.7): the weight alone needs tangential/normal = tan 30° = 0.577 at the
# feet, so the groove's 0.5 pyramid is infeasible by construction. μ 0.65 (between 0.577 and
# μ_true) leaves ≈ 44 N of uphill force beyond the weight's share for the CoM PD; 0.6 leaves 14 N,
# less than the ≈ 17 N by which the realised forces fall short of the desired ones (the ground
# pushes on the foot spheres 2.2 cm below their centres, where the controller's Jacobians are; on
# the incline those forces have large tangential parts), and the robot creeps downhill.
groove_stand_test(wbc_stand_slope30 terrain_slope30.yaml 54 --duration-s 10 --mu 0.65)
groove_stand_test(wbc_push_recovery_flat terrain_flat.yaml 53 --duration-s 6 --push-at-s 2 --push-N 100 --push-duration-s 0.2)
