# The V-groove walk of Focchi et al., every component its own process: the simulated HyQ crawls
# 2.5 m inside a groove of two 50° walls (μ_true 0.7) with the controller respecting μ 0.5, the
# wall normals estimated from the footholds, the base state from the estimator (the simulator's
# sensor noise and biases on). Lockstep: the sim advances when the controller has answered, so a
# run is deterministic and as fast as the machine allows.
#
#   groove-launch deploy/launch/vgroove.yaml [--set key=value ...] [--out DIR]
#
# groove-scenario activates the bridge, prints the progress and ends the run at the end of the
# crawl (or on a fall, a planner halt, the time limit) and writes its verdict to scenario.json;
# groove-report then writes summary.json, the plots and report.html into the output folder.
# --set reaches every process whose parameter file has the key, for example
#   --set scenario.distance_m=1.0        planner: crawl 1 m (the CoM's farthest point from the start)
#   --set scenario.step_length_m=0.12    planner: the step of the crawl
#   --set terrain.mu=0.4                 planner: the μ the controller respects
#   --set sim.terrain=FILE               bridge: another terrain (deploy/config/terrain_*.yaml)
#   --set limits.max_stance_slip_m=0.001 scenario
launch:
  name: vgroove
  dds_profile: groove_localhost
  stop_grace_s: 5
processes:
  - name: recorder
    executable: groove-topic
    arguments: [record, -o, "${out}/run.mcap", --all]
    ready: started
  - name: estimator
    executable: groove-estimator
    config: ../config/estimator.yaml
  - name: planner
    executable: groove-planner
    arguments: [--auto-start, crawl, --set, scenario.distance_m=2.55]
    config: ../config/planner.yaml
  - name: wbc
    executable: groove-wbc
    config: ../config/wbc.yaml
  - name: scenario
    executable: groove-scenario
    arguments: [--summary, "${out}/scenario.json", --set, limits.require_crawl_end=true]
    config: ../config/scenario.yaml
    ends_launch: true
  - name: bridge
    executable: groove-bridge
    # tick 0 once the five hal/state readers (recorder, estimator, planner, wbc, scenario) are
    # matched and the scenario has activated: the same run every time
    # Sensor noise and biases of a HyQ-class robot (components/estimation/README.md has the
    # reasoning): 80,000-count encoders, differenced velocities, load cells, a tactical-grade IMU.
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
after:
  - name: report
    executable: groove-report
    arguments: ["${out}/run.mcap", --out, "${out}"]
