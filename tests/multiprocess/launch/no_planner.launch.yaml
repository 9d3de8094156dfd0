# A launch whose per-tick chain cannot run: the whole-body controller waits for planner/reference,
# which no process of it publishes. groove-launch --print-chain must refuse it (print_chain.sh).
launch:
  name: no-planner
  dds_profile: groove_localhost
processes:
  - name: wbc
    executable: groove-wbc
    arguments: [--state-source, ground-truth]
    config: ../../../deploy/config/wbc.yaml
  - name: bridge
    executable: groove-bridge
    arguments: [--driver, sim, --clock, lockstep]
    config: ../../../deploy/config/bridge.yaml
