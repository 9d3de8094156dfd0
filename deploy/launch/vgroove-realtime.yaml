# The V-groove walk of deploy/launch/vgroove.yaml at 1 kHz in real time: the bridge ticks on the
# monotonic clock (clock_nanosleep to absolute deadlines) and never waits for the controller; a
# command that is not there in time is simply not applied that tick (the bridge keeps the newest
# one it has, and the watchdog trips after the safety file's limit). The figures that matter here
# are the wall-clock ones:
#   summary.json  deadline_misses: commands that came more than 1 ms after their hal/state;
#                 latency_hal_state_to_wbc_command_us: median, p99, p999, max
#   bridge.log    "N overruns": ticks whose own work did not fit in the 1 ms period
# Everything else is judged as in the lockstep run, but a real-time run is not reproducible tick
# for tick. The processes run with the default scheduler here: the chain needs about 1.5 cores at
# 1 kHz (bridge 0.56, wbc 0.48, estimator 0.22, planner 0.20 of a core, measured on the 2-core
# CI machine), and at SCHED_FIFO a chain that cannot keep up starves everything else on such a
# machine. On a robot computer with cores to spare give the four chain processes
# `realtime_priority: 80` (docs/deployment.md). On a shared 2-core machine misses are expected, and
# a stall of 50 ms trips the watchdog.
#
#   groove-launch deploy/launch/vgroove-realtime.yaml [--set key=value ...] [--out DIR]
launch:
  name: vgroove-realtime
  dds_profile: groove_localhost
  stop_grace_s: 5
processes:
  - name: recorder
    executable: groove-topic
    arguments: [record, -o, "${out}/run.mcap", --all]
    ready: started
  - name: estimator
    executable: groove-estimator
    # in real time every process answers the newest tick with the newest upstream data, up to 5
    # ticks old (input_slack_ticks), instead of waiting for tick k itself and chasing the clock.
    # The planner's schedule flows backwards: after a hiccup of a few ticks the planner may wait
    # for this estimator while it waits for the planner's schedule, so it waits 2 ms at most
    arguments: [--set, estimator.input_slack_ticks=5, --set, estimator.input_timeout_s=0.002]
    config: ../config/estimator.yaml
  - name: planner
    executable: groove-planner
    arguments: [--auto-start, crawl, --set, scenario.distance_m=2.55, --set, planner.input_slack_ticks=5]
    config: ../config/planner.yaml
  - name: wbc
    executable: groove-wbc
    arguments: [--set, wbc.input_slack_ticks=5]
    config: ../config/wbc.yaml
  - name: scenario
    executable: groove-scenario
    arguments: [--summary, "${out}/scenario.json", --set, limits.require_crawl_end=true]
    config: ../config/scenario.yaml
    ends_launch: true
  - name: bridge
    executable: groove-bridge
    # real time: the bridge holds tick 0 until the chain's five hal/state readers and the wbc are
    # matched (bridge.start_readers) and the scenario has activated it (bridge.start_on_activation):
    # in idle's damping the simulated standing robot would drop 0.15 m in the 0.2 s that discovery
    # and the activation take. Then the clock runs; the planner stands the robot up once the
    # estimator converged.
    # Sensor noise and biases of a HyQ-class robot (components/estimation/README.md has the
    # reasoning): 80,000-count encoders, differenced velocities, load cells, a tactical-grade IMU.
    arguments: [--driver, sim, --clock, realtime, --set, sim.terrain=terrain_vgroove50.yaml,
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
