# A sweep whose second axis value sets a key no process of the launch has: groove-sweep must stop
# before any cell starts, naming the sweep file, the cell and the key.
sweep:
  name: ci-bad-key
  launch: ../../../deploy/launch/vgroove.yaml
  without: [recorder, report]
  domains: [154, 155]
  axes:
    - key: sim.wall_angle_deg
      values: [50]
  cases:
    - ["sim.wall_mu_typo=0.6"]
