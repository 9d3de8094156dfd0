# Flat ground at z = 0. Schema: hal/sim/include/groove/sim/terrain_yaml.hpp, hal/sim/README.md.
# mu 0.8: a rubber foot on a dry hard floor (the Gazebo tags of HyQ's URDF use 1.0; 0.8 keeps
# the controller's conservative 0.5 pyramid well inside the real cone).
surfaces:
  - type: flat
    name: ground
    height: 0.0
    mu: 0.8
