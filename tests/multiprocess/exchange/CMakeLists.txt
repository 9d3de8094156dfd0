# Two groove-exchange processes, 10,000 ticks each way, once per transport. Each multi-process
# test has a DDS domain of its own so tests run in parallel without seeing each other.
function(groove_exchange_test transport domain)
  set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/exchange_${transport})
  file(MAKE_DIRECTORY ${work_dir})
  add_test(NAME exchange_${transport}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_exchange.sh $<TARGET_FILE:groove-exchange>
            ${GROOVE_SOURCE_ROOT}/deploy/config/exchange.yaml groove_${transport} ${domain}
    WORKING_DIRECTORY ${work_dir})
  # Alone: its check that a clean stop leaves no /dev/shm segment counts every process's segments.
  set_tests_properties(exchange_${transport} PROPERTIES LABELS multiprocess TIMEOUT 180 RUN_SERIAL TRUE)
endfunction()
groove_exchange_test(shm 11)
groove_exchange_test(udp_loopback 12)

# No packet leaves loopback with the localhost profiles; groove_lan does send (so the check can fail).
function(groove_leak_test profiles_file profile expect)
  set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/leak_${profile})
  file(MAKE_DIRECTORY ${work_dir})
  set(name dds_traffic_${expect}_outside_loopback_${profile})
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_leak_check.sh $<TARGET_FILE:groove-exchange>
            ${GROOVE_SOURCE_ROOT}/deploy/config/exchange.yaml ${GROOVE_SOURCE_ROOT}/deploy/dds/${profiles_file}
            ${profile} ${expect}
    WORKING_DIRECTORY ${work_dir})
  set_tests_properties(${name} PROPERTIES LABELS multiprocess TIMEOUT 120 SKIP_RETURN_CODE 77)
endfunction()
groove_leak_test(localhost.xml groove_localhost none)
groove_leak_test(localhost.xml groove_shm none)
groove_leak_test(localhost.xml groove_udp_loopback none)
groove_leak_test(lan.xml groove_lan some)
