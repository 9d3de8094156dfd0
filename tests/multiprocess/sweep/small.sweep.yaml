# The CI sweep (sweep_small_vgroove): three 0.2 m cells of the V-groove walk, no recording, on DDS
# domains 150-153: 50° and 55° walls walk the 0.2 m (55° halts later, after 5 steps); μ_true 0.6
# halts in the first swing with a sliding foot.
sweep:
  name: ci-small
  launch: ../../../deploy/launch/vgroove.yaml
  without: [recorder, report]
  # the recorder was one of the five hal/state readers the bridge waits for
  set: ["scenario.distance_m=0.2", "bridge.start_readers=4"]
  domains: [150, 153]
  axes:
    - key: sim.wall_angle_deg
      values: [50, 55]
  cases:
    - ["sim.wall_mu=0.6"]
