# Step 10: the V-groove scenario (0.5 m) split across two and three simulated onboard computers
# (network namespaces on a veth bridge, each with its own /dev/shm), with Simple discovery and
# with the Discovery Server, plus the same split under DDS Security and the one-computer run the
# latencies are compared with. run_hosts.sh says what each mode sets up and checks.
# DDS domains 61-66. RUN_SERIAL: each test runs seven to ten DDS processes on this 2-core machine,
# and the latency each one prints is only comparable without another run beside it.
function(groove_hosts_test name launch_file hosts discovery domain)
  set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  file(MAKE_DIRECTORY ${work_dir})
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_hosts.sh ${CMAKE_BINARY_DIR}/bin
            ${GROOVE_SOURCE_ROOT}/deploy/launch/${launch_file} ${hosts} ${discovery} ${domain} ${ARGN}
    WORKING_DIRECTORY ${work_dir})
  set_tests_properties(${name} PROPERTIES LABELS multiprocess TIMEOUT 360 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endfunction()
groove_hosts_test(hosts1_vgroove_one_computer vgroove-2host.yaml planning one-host 66)
groove_hosts_test(hosts2_vgroove_simple_discovery vgroove-2host.yaml locomotion,planning simple 61)
groove_hosts_test(hosts2_vgroove_discovery_server vgroove-2host.yaml locomotion,planning server 62)
groove_hosts_test(hosts3_vgroove_simple_discovery vgroove-3host.yaml locomotion,planning,state simple 63)
groove_hosts_test(hosts3_vgroove_discovery_server_backup vgroove-3host.yaml locomotion,planning,state server-env 64)
groove_hosts_test(hosts2_vgroove_secure vgroove-2host.yaml locomotion,planning simple 65
                  ${GROOVE_SOURCE_ROOT}/deploy/security/make-pki.sh)
