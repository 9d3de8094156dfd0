# groove::config — the one reader of groove's YAML files (parameter files, launch and sweep files,
# terrains, disturbance schedules, joint maps): parsing, the checked reads of keys and values, and
# one error format naming the file, the line, the key, the value and why. No DDS here.
groove_add_component(config
  SOURCES src/yaml_reader.cpp
  DEPS yaml-cpp Eigen3::Eigen)
