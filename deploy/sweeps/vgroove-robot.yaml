# The robot envelope of the V-groove walk (50° walls, μ_true 0.7, controller μ 0.5): what the
# controller survives of a robot that is not the one it models. The grid: a payload fixed to the
# trunk, 0, 5 or 10 kg, at the trunk's CoM or 5 cm off it forwards, backwards, left or right
# (15 cells); then one case per other model error, one at a time: every link's mass and inertia
# x0.9 and x1.1, a first-order torque lag of 5 and 10 ms, sensor latency of 1 and 2 ticks, joint
# Coulomb friction of 1 and 2 N m (8 cells). Each a 1 m crawl without the recorder and the report. hal/sim/README.md describes
# the models behind the keys.
sweep:
  name: vgroove-robot
  launch: ../launch/vgroove.yaml
  without: [recorder, report]
  # bridge.start_readers: the recorder was one of the launch's five hal/state readers
  set: ["scenario.distance_m=1.0", "bridge.start_readers=4"]
  domains: [100, 199]
  axes:
    - key: sim.payload.mass_kg
      values: [0, 5, 10]
    - key: sim.payload.com_offset_m
      values: [[0, 0, 0], [0.05, 0, 0], [-0.05, 0, 0], [0, 0.05, 0], [0, -0.05, 0]]
  cases:
    - ["sim.model_error.mass_scale=0.9"]
    - ["sim.model_error.mass_scale=1.1"]
    - ["sim.actuators.lag_time_constant_s=0.005"]
    - ["sim.actuators.lag_time_constant_s=0.01"]
    - ["sim.noise.latency_ticks=1"]
    - ["sim.noise.latency_ticks=2"]
    - ["sim.actuators.coulomb_friction_Nm=1.0"]
    - ["sim.actuators.coulomb_friction_Nm=2.0"]
