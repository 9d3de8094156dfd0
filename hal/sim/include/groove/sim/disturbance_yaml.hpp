#pragma once
// Disturbance schedules: external wrenches on named links at given simulated times (push tests).
// Schema (SI units; force and torque in world axes, the force through the link frame origin):
//
//   disturbances:                 # required, a list (may be empty: [])
//     - body: trunk               # required, a URDF link name
//       start_s: 2.0              # required, >= 0, simulated time
//       duration_s: 0.1           # required, > 0
//       force: [0, 150, 0]        # required, N
//       torque: [0, 0, 0]         # optional, N m, default zero
//
// Unknown keys are errors. Every error is a config::ConfigError (a std::runtime_error) naming the
// file, the line, the key path, the offending value and why (groove/config/yaml_reader.hpp).
// Whether the link exists is checked by the SimDriver, which has the model.

#include <string>
#include <string_view>
#include <vector>

#include "groove/sim/sim_driver.hpp"

namespace groove::sim {

std::vector<ScheduledDisturbance> load_disturbance_file(const std::string& path);
// Same, from text; `source_name` stands for the file name in error messages.
std::vector<ScheduledDisturbance> parse_disturbance_yaml(std::string_view text, std::string_view source_name);

}  // namespace groove::sim
