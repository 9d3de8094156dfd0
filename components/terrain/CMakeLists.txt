# groove::terrain — terrains and their files: planar surfaces with μ and bounds (flat ground,
# inclines, V-grooves), the sphere queries a plant's contact model and the planner ask of them, and
# the YAML terrain files with the scenario's wall overrides. Geometry only: the contact forces are
# the plant's (hal/sim). No middleware here.
groove_add_component(terrain
  SOURCES src/terrain.cpp src/terrain_yaml.cpp
  DEPS Eigen3::Eigen
  PRIVATE_DEPS groove::config yaml-cpp)
