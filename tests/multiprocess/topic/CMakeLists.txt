# groove-topic against live processes: a recorded lockstep exchange compared sample by sample with
# what was published, opened by an independent MCAP reader (@mcap/core under Node.js) and decoded by
# Foxglove's OMG IDL libraries; replay,
# the live tools, a killed recorder and damaged files, and the recorder under load. Each test has
# a DDS domain of its own (30-39).
groove_add_executable(topic_load_generator SOURCES topic_load_generator.cpp DEPS groove::runtime)
groove_add_executable(topic_record_check
  SOURCES record_check.cpp ${GROOVE_SOURCE_ROOT}/apps/groove-exchange/exchange_messages.cpp
  DEPS groove::mcap groove::runtime)
target_include_directories(topic_record_check PRIVATE ${GROOVE_SOURCE_ROOT}/apps/groove-exchange)
set_target_properties(topic_load_generator topic_record_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

set(npm_prefix ${CMAKE_BINARY_DIR}/npm)
set(topic_tools
  GROOVE_TOPIC=$<TARGET_FILE:groove-topic>
  LOAD_GENERATOR=$<TARGET_FILE:topic_load_generator>
  RECORD_CHECK=$<TARGET_FILE:topic_record_check>
  EXCHANGE=$<TARGET_FILE:groove-exchange>
  EXCHANGE_CONFIG=${GROOVE_SOURCE_ROOT}/deploy/config/exchange.yaml
  NPM_PREFIX=${npm_prefix}
  MCAP_COUNTS=${CMAKE_CURRENT_SOURCE_DIR}/mcap_counts.mjs)

# The independent reader and decoder, from the npm registry into the build tree (skipped when present).
add_test(NAME topic_npm_install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/npm_install.sh ${npm_prefix})
set_tests_properties(topic_npm_install PROPERTIES FIXTURES_SETUP foxglove_npm LABELS multiprocess TIMEOUT 300)

function(groove_topic_test name domain script)
  cmake_parse_arguments(ARG "NEEDS_NPM" "" "ARGS" ${ARGN})
  set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  file(MAKE_DIRECTORY ${work_dir})
  add_test(NAME topic_${name}
    COMMAND ${CMAKE_COMMAND} -E env ${topic_tools} GROOVE_DOMAIN_ID=${domain}
            ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARG_ARGS}
    WORKING_DIRECTORY ${work_dir})
  set_tests_properties(topic_${name} PROPERTIES LABELS multiprocess TIMEOUT 180)
  if(ARG_NEEDS_NPM)
    set_tests_properties(topic_${name} PROPERTIES FIXTURES_REQUIRED foxglove_npm)
  endif()
endfunction()
groove_topic_test(record_exchange 30 run_record_exchange.sh NEEDS_NPM ARGS 10000)
groove_topic_test(replay 31 run_replay.sh)
groove_topic_test(live_tools 32 run_live_tools.sh)
groove_topic_test(record_load_5s 33 run_record_load.sh ARGS 5 1000)
groove_topic_test(record_files 34 run_record_files.sh NEEDS_NPM)

# The figure of the recorder: every groove topic at 1 kHz for 60 s (`make bench`), in a folder of
# its own (the recording is some 400 MB).
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/record_60s)
groove_add_bench_command(topic_record_60s_1khz
  COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_BINARY_DIR}/record_60s
          ${CMAKE_COMMAND} -E env ${topic_tools} GROOVE_DOMAIN_ID=39
          ${CMAKE_CURRENT_SOURCE_DIR}/run_record_load.sh 60 1000
  DEPENDS groove-topic topic_load_generator topic_record_check)
