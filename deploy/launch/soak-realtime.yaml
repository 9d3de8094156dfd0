# The soak of `make soak` (deploy/soak.sh): the real-time V-groove walk of vgroove-realtime.yaml
# (1 kHz on the monotonic clock, the same processes, sensor noise and options) for as long as
# soak.sh says, the robot crawling forward and back along the groove, with these differences:
# - the planner crawls with no scenario distance (scenario.distance_m 0: never stops by itself);
#   soak.sh turns it round with operator/command from the judge's progress lines;
# - the judge (groove-scenario) ends the run at its sim time limit (soak.sh sets
#   scenario.time_limit_s), or earlier on a fall or a planner halt; its summary has the
#   wall-clock figures: deadline_misses (commands more than 1 ms after their hal/state) and
#   latency_hal_state_to_wbc_command_us, from the DDS source timestamps (the recorder's receive
#   times in groove-report);
# - no recorder: `groove-topic record --all` keeps 3.5 kB per tick (measured: 329 MB for 92,714
#   ticks of the lockstep walk, 25 MB for 7,146 real-time ticks), 213 MB per minute at 1 kHz,
#   6.4 GB for 30 minutes, and nothing in the soak's figures needs it.
#
#   deploy/soak.sh BUILD_DIR       (make soak; SOAK_MINUTES, default 30)
launch:
  name: soak-realtime
  dds_profile: groove_localhost
  stop_grace_s: 5
processes:
  - name: estimator
    executable: groove-estimator
    arguments: [--set, estimator.input_slack_ticks=5]
    config: ../config/estimator.yaml
  - name: planner
    executable: groove-planner
    arguments: [--auto-start, crawl, --set, scenario.distance_m=0, --set, planner.input_slack_ticks=5]
    config: ../config/planner.yaml
  - name: wbc
    executable: groove-wbc
    arguments: [--set, wbc.input_slack_ticks=5]
    config: ../config/wbc.yaml
  - name: scenario
    executable: groove-scenario
    arguments: [--summary, "${out}/scenario.json", --set, scenario.progress_interval_s=5]
    config: ../config/scenario.yaml
    ends_launch: true
  - name: bridge
    executable: groove-bridge
    # As in vgroove-realtime.yaml: the bridge holds tick 0 until its four hal/state readers and
    # the wbc are matched and the scenario has activated it. Sensor noise and biases of a
    # HyQ-class robot.
    arguments: [--driver, sim, --clock, realtime, --set, sim.terrain=terrain_vgroove50.yaml,
                --set, bridge.start_readers=4, --set, bridge.start_on_activation=true,
                --set, sim.noise.q_stddev_rad=3.0e-5, --set, sim.noise.qd_stddev_rad_s=0.02,
                --set, sim.noise.tau_stddev_Nm=0.5, --set, sim.noise.tau_bias_Nm=0.3,
                --set, "sim.noise.orientation_bias_rad=[-0.0015, -0.002, 0.005]",
                --set, "sim.noise.orientation_stddev_rad=[5.0e-4, 5.0e-4, 5.0e-4]",
                --set, "sim.noise.gyro_bias_rad_s=[5.0e-4, -4.0e-4, 3.0e-4]",
                --set, "sim.noise.gyro_stddev_rad_s=[1.1e-4, 1.1e-4, 1.1e-4]",
                --set, "sim.noise.accel_bias_m_s2=[0.02, -0.015, 0.03]",
                --set, "sim.noise.accel_stddev_m_s2=[0.04, 0.04, 0.04]"]
    config: ../config/bridge.yaml
