# dds_security_intruders_change_nothing: the processes of deploy/launch/vgroove-2host.yaml on one
# computer, each with its identity (GROOVE_DDS_IDENTITY; security on when the test sets
# GROOVE_DDS_SECURITY_DIR; the test's environment also picks the DDS profile,
# groove_localhost_secure), without the sensor noise and without the report: the test compares
# scenario.json and the recording's message counts, and a shorter run leaves more of the CI
# budget. The bridge starts tick 0 once the five hal/state readers are matched and the scenario
# has activated it, and every per-tick wait is 10 s instead of 0.5 s, so that a process stalled
# by a loaded machine delays the run instead of changing it: the same run every time.
launch:
  name: secure-vgroove
  stop_grace_s: 5
processes:
  - name: recorder
    executable: groove-topic
    arguments: [record, -o, "${out}/run.mcap", --all]
    ready: started
    environment: {GROOVE_DDS_IDENTITY: recorder}
  - name: estimator
    executable: groove-estimator
    arguments: [--set, estimator.input_timeout_s=10]
    config: ../../../deploy/config/estimator.yaml
    environment: {GROOVE_DDS_IDENTITY: estimator}
  - name: planner
    executable: groove-planner
    arguments: [--auto-start, crawl, --set, planner.input_timeout_s=10]
    config: ../../../deploy/config/planner.yaml
    environment: {GROOVE_DDS_IDENTITY: planner}
  - name: wbc
    executable: groove-wbc
    arguments: [--set, wbc.input_timeout_s=10]
    config: ../../../deploy/config/wbc.yaml
    environment: {GROOVE_DDS_IDENTITY: wbc}
  - name: scenario
    executable: groove-scenario
    arguments: [--summary, "${out}/scenario.json", --set, limits.require_crawl_end=true]
    config: ../../../deploy/config/scenario.yaml
    ends_launch: true
    environment: {GROOVE_DDS_IDENTITY: scenario}
  - name: bridge
    executable: groove-bridge
    arguments: [--driver, sim, --clock, lockstep, --set, sim.terrain=terrain_vgroove50.yaml,
                --set, bridge.start_readers=5, --set, bridge.start_on_activation=true,
                --set, bridge.lockstep_timeout_s=10]
    config: ../../../deploy/config/bridge.yaml
    environment: {GROOVE_DDS_IDENTITY: bridge}
