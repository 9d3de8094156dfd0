# Step 6 crawl test: groove-bridge (sim, lockstep) + groove-wbc + groove-planner, both on the
# simulator's ground truth (no estimator yet), and groove-scenario judging the run. The terrain,
# the planner's terrain description and the distance are given with --set by the test.
# The bridge starts last, so every reader exists before tick 0.
launch:
  name: crawl
  stop_grace_s: 5
processes:
  - name: planner
    executable: groove-planner
    arguments: [--state-source, ground-truth, --auto-start, crawl]
    config: ../../../deploy/config/planner.yaml
  - name: wbc
    executable: groove-wbc
    arguments: [--state-source, ground-truth]
    config: ../../../deploy/config/wbc.yaml
  - name: scenario
    executable: groove-scenario
    arguments: [--summary, "${out}/scenario.json"]
    config: ../../../deploy/config/scenario.yaml
    ends_launch: true
  - name: bridge
    executable: groove-bridge
    # tick 0 once the three hal/state readers (planner, wbc, scenario) are matched and the scenario
    # has activated: the same run every time
    arguments: [--driver, sim, --clock, lockstep, --set, bridge.start_readers=3,
                --set, bridge.start_on_activation=true]
    config: ../../../deploy/config/bridge.yaml
