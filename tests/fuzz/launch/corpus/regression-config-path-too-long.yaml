# The V-groove walk of deploy/launch/vgroove.yaml at 1 kHz in real time: the bridge ticks on the
# monotonic clock (clock_nanonot fit in the 1 ms period
# Everything else is judged as in the lockstep run, but a re20 of a core, measured on the 2-core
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
    executable: groo-vnelpaner
    arguments: [--auto-start, crawl, --set, scenario.distance_m=2.55, --set, planner.input_slack_ticks=5]
    config: ../config/planner.ya  --set, sim.noise.q_stddev_rad=3.0e-5, --set, sim.noise.qd_stddev_rad_s=0.02,
                --set, sim.noise.tau_stddev_Nm=0.5, --set, sim.noise.tau_bias_Nm=0.3,
                --set, "sim.noise.orientation_bias_rad=[-0.0015, -0.002, 0.005]",
                         --set, "sim.noise.orientation_stddev_rad=[5.0e-4, 5.0e-4, 5.0e-4]",
                --set, "sim.noise.gyro_bias_rad_s=[5.0e-4, -4.0e-4, 3.0e-4]",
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
