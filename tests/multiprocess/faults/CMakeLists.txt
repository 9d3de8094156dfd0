# Faults and bad input (Step 11): the kill matrix and message faults, lockstep, DDS domains 71-76.
# The processes are started by hand (lib.sh), so any one can be SIGKILLed and restarted.
groove_add_executable(fault_check SOURCES fault_check.cpp DEPS groove::mcap groove::runtime)
set_target_properties(fault_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# groove_fault_test(NAME DOMAIN SCRIPT ARGS...): SCRIPT BIN TESTS CONFIG DOMAIN ARGS...
function(groove_fault_test name domain script)
  set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  file(MAKE_DIRECTORY ${work_dir})
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/tests
            ${GROOVE_SOURCE_ROOT}/deploy/config ${domain} ${ARGN}
    WORKING_DIRECTORY ${work_dir})
  set_tests_properties(${name} PROPERTIES LABELS multiprocess TIMEOUT 480)
endfunction()

# Kill matrix: VICTIM, the largest downward base speed in damping (m/s) and joint-torque step
# after the re-activation (N m) allowed — README "Faults" gives the measured figures. Sink speed:
# the safety layer's lowering measured 0.13-0.18 m/s in these cells (0.16 m/s at most over 21
# kill moments of a crawl cycle in-process): 0.25 m/s. Torque step: the recovery (held stand,
# activation blend, the stand-up putting a foot left in the air down first) measured 38-84 N m
# (the crawl's own touch-downs step 59 N m): 120 N m, below the joints' 150 N m limit.
groove_fault_test(faults_kill_estimator 71 run_kill.sh estimator 0.25 120)
groove_fault_test(faults_kill_planner 72 run_kill.sh planner 0.25 120)
groove_fault_test(faults_kill_wbc 73 run_kill.sh wbc 0.25 120)

# The injector, the GROOVE_FAULTS syntax and the rejection of bad values on every input topic.
groove_add_unit_test(fault_injection_test SOURCES fault_injection_test.cpp
  DEPS groove::runtime groove::test_support LABELS faults)

# The bridge cell: the others wait (CPU share of one core below this) and resume with a new bridge.
groove_fault_test(faults_kill_bridge 74 run_kill_bridge.sh 0.5)

# Message faults: walks with the loss README "Faults" documents, damping far beyond it, where the
# robot must be lowered no faster than the kill cells allow.
groove_fault_test(faults_message_loss 75 run_loss.sh 0.25)
