set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/security)
file(MAKE_DIRECTORY ${work_dir})
add_test(NAME dds_security_admits_only_authorised_commanders
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_security_exchange.sh $<TARGET_FILE:groove-exchange>
          ${GROOVE_SOURCE_ROOT}/deploy/config/exchange.yaml ${GROOVE_SOURCE_ROOT}/deploy/security/make-pki.sh 15
  WORKING_DIRECTORY ${work_dir})
set_tests_properties(dds_security_admits_only_authorised_commanders PROPERTIES LABELS multiprocess TIMEOUT 180)
