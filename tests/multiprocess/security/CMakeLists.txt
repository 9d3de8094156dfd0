# DDS Security (Step 10), domains 15 and 67.
#  - dds_security_admits_only_authorised_commanders: groove-exchange between the bridge's and the
#    wbc's identities, encrypted; intruders playing the commander (no identity, another CA,
#    permissions without wbc/command) are never discovered.
#  - dds_security_intruders_change_nothing: the V-groove scenario under DDS Security on one
#    computer, run twice, the second time with three intruders writing wbc/command throughout;
#    the bridge must accept none of them, so both runs give the same figures.
groove_add_executable(intruder_commander SOURCES intruder_commander.cpp DEPS groove::runtime)
set_target_properties(intruder_commander PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/security)
file(MAKE_DIRECTORY ${work_dir})
add_test(NAME dds_security_admits_only_authorised_commanders
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_security_exchange.sh $<TARGET_FILE:groove-exchange>
          ${GROOVE_SOURCE_ROOT}/deploy/config/exchange.yaml ${GROOVE_SOURCE_ROOT}/deploy/security/make-pki.sh 15
  WORKING_DIRECTORY ${work_dir})
set_tests_properties(dds_security_admits_only_authorised_commanders PROPERTIES LABELS multiprocess TIMEOUT 180)

set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/intruders)
file(MAKE_DIRECTORY ${work_dir})
add_test(NAME dds_security_intruders_change_nothing
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_secure_intruders.sh $<TARGET_FILE:groove-launch>
          ${CMAKE_CURRENT_SOURCE_DIR}/secure_vgroove.launch.yaml $<TARGET_FILE:intruder_commander>
          ${GROOVE_SOURCE_ROOT}/deploy/security/make-pki.sh 67
  WORKING_DIRECTORY ${work_dir})
# RUN_SERIAL: two scenario runs of seven processes each, plus the intruders, on a 2-core machine.
set_tests_properties(dds_security_intruders_change_nothing PROPERTIES LABELS multiprocess TIMEOUT 600 RUN_SERIAL TRUE)
