# The V-groove walk at three HAL/WBC rates: 1000/1000 Hz (the shipped launch), 800/133 Hz (the
# paper's: the controller computes every 6th tick of an 800 Hz bridge, holding its torques between)
# and 500/250 Hz. `bridge.rate_hz` reaches every process that has it (the bridge, estimator,
# planner, wbc and scenario read the bridge's key). Three cases, each a 1 m crawl without the
# recorder and the report; no axes, so no heat map: envelope.html has the table.
sweep:
  name: vgroove-rates
  launch: ../launch/vgroove.yaml
  without: [recorder, report]
  # bridge.start_readers: the recorder was one of the launch's five hal/state readers
  set: ["scenario.distance_m=1.0", "bridge.start_readers=4"]
  domains: [100, 199]
  cases:
    - ["bridge.rate_hz=1000", "wbc.decimation=1"]
    - ["bridge.rate_hz=800", "wbc.decimation=6"]
    - ["bridge.rate_hz=500", "wbc.decimation=2"]
