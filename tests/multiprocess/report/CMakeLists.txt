# groove-report on a recorded lockstep stand of groove-bridge + groove-wbc in the 50° V-groove
# (stand-check plays the planner): the summary's figures, the plots, report.html, a second
# identical summary, and the error paths. DDS domain 60.
set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/report_stand)
file(MAKE_DIRECTORY ${work_dir})
add_test(NAME report_stand_vgroove50
  COMMAND ${CMAKE_COMMAND} -E env GROOVE_DOMAIN_ID=60
          ${CMAKE_CURRENT_SOURCE_DIR}/run_report.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/tests
          ${GROOVE_SOURCE_ROOT}/deploy/config 5
  WORKING_DIRECTORY ${work_dir})
set_tests_properties(report_stand_vgroove50 PROPERTIES LABELS multiprocess TIMEOUT 180)
