# The V-groove walk of vgroove.yaml split across three onboard computers, the state estimator on
# a computer of its own, so that every link of the per-tick chain crosses the network:
#   locomotion  the real-time computer next to the actuators: bridge, wbc
#   state       the state-estimation computer: estimator
#   planning    the planning computer: planner, scenario judge, recorder (and the report after it)
# Each computer starts its own group (deploy/systemd/groove-<host>.service does it at boot):
#   groove-launch deploy/launch/vgroove-3host.yaml --host locomotion
#   groove-launch deploy/launch/vgroove-3host.yaml --host state
#   groove-launch deploy/launch/vgroove-3host.yaml --host planning [--set scenario.distance_m=0.5]
# Without --host every process starts on this computer, as with vgroove.yaml.
#
# The DDS profile comes from the environment, as for vgroove-2host.yaml (docs/deployment.md).
# DDS Security for every process: GROOVE_DDS_SECURITY_DIR=<make-pki.sh output> and
# GROOVE_DDS_IDENTITY=launch for groove-launch itself; each process below names its own identity.
#
# The bridge starts tick 0 once the five hal/state readers (recorder, planner, scenario on
# planning; estimator on state; wbc on locomotion) are matched and the scenario has activated it.
# The scenario's exit ends the planning group; the other groups keep running until stopped.
launch:
  name: vgroove-3host
  stop_grace_s: 5
processes:
  - name: recorder
    host: planning
    executable: groove-topic
    arguments: [record, -o, "${out}/run.mcap", --all]
    ready: started
    environment: {GROOVE_DDS_IDENTITY: recorder}
  - name: estimator
    host: state
    executable: groove-estimator
    config: ../config/estimator.yaml
    environment: {GROOVE_DDS_IDENTITY: estimator}
  - name: planner
    host: planning
    executable: groove-planner
    arguments: [--auto-start, crawl, --set, scenario.distance_m=2.55]
    config: ../config/planner.yaml
    environment: {GROOVE_DDS_IDENTITY: planner}
  - name: wbc
    host: locomotion
    executable: groove-wbc
    config: ../config/wbc.yaml
    environment: {GROOVE_DDS_IDENTITY: wbc}
  - name: scenario
    host: planning
    executable: groove-scenario
    arguments: [--summary, "${out}/scenario.json", --set, limits.require_crawl_end=true]
    config: ../config/scenario.yaml
    ends_launch: true
    environment: {GROOVE_DDS_IDENTITY: scenario}
  - name: bridge
    host: locomotion
    executable: groove-bridge
    # The sensor noise and biases of vgroove.yaml (components/estimation/README.md has the reasoning).
    arguments: [--driver, sim, --clock, lockstep, --set, sim.terrain=terrain_vgroove50.yaml,
                --set, bridge.start_readers=5, --set, bridge.start_on_activation=true,
                --set, sim.noise.q_stddev_rad=3.0e-5, --set, sim.noise.qd_stddev_rad_s=0.02,
                --set, sim.noise.tau_stddev_Nm=0.5, --set, sim.noise.tau_bias_Nm=0.3,
                --set, "sim.noise.orientation_bias_rad=[-0.0015, -0.002, 0.005]",
                --set, "sim.noise.orientation_stddev_rad=[5.0e-4, 5.0e-4, 5.0e-4]",
                --set, "sim.noise.gyro_bias_rad_s=[5.0e-4, -4.0e-4, 3.0e-4]",
                --set, "sim.noise.gyro_stddev_rad_s=[1.1e-4, 1.1e-4, 1.1e-4]",
                --set, "sim.noise.accel_bias_m_s2=[0.02, -0.015, 0.03]",
                --set, "sim.noise.accel_stddev_m_s2=[0.04, 0.04, 0.04]"]
    config: ../config/bridge.yaml
    environment: {GROOVE_DDS_IDENTITY: bridge}
after:
  - name: report
    host: planning
    executable: groove-report
    arguments: ["${out}/run.mcap", --out, "${out}"]
