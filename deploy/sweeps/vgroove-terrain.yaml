# The terrain envelope of the V-groove walk (deploy/launch/vgroove.yaml): wall angle 40°-60° every
# 2.5° x the walls' true friction μ_true 0.5-1.0 every 0.1, the controller respecting μ 0.5 (the
# planner's default, written here so the maps say what they assume). 54 cells, each a 1 m crawl
# without the recorder and the report.
#
#   groove-sweep deploy/sweeps/vgroove-terrain.yaml [--jobs N] [--out DIR] [--resume]
#   make envelope      (all three shipped sweeps into build/envelope/<name>/)
sweep:
  name: vgroove-terrain
  launch: ../launch/vgroove.yaml
  without: [recorder, report]
  # bridge.start_readers: the recorder was one of the launch's five hal/state readers
  set: ["scenario.distance_m=1.0", "bridge.start_readers=4", "terrain.mu=0.5"]
  domains: [100, 199]
  axes:
    - key: sim.wall_angle_deg
      values: [40, 42.5, 45, 47.5, 50, 52.5, 55, 57.5, 60]
    - key: sim.wall_mu
      values: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
