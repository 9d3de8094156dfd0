#pragma once
// The parameters of groove-bridge, loaded and validated from its parameter file
// (deploy/config/bridge.yaml) and the robot's safety file it names (hal/hyq/safety.yaml), with
// the robot's limits taken from its URDF. Used by the bridge executable and by the tests and
// benchmarks that simulate the robot with the shipped settings.
//
// bridge.yaml (paths relative to the file):
//   robot.urdf, robot.joint_map, robot.safety     files
//   bridge.rate_hz                 HAL rate, Hz (the paper's low-level loop ran at 800 Hz)
//   bridge.start_wait_s            before tick 0, wait up to this long until a wbc/command writer
//                                  and start_readers hal/state readers are matched (0: start at
//                                  once), so a run does not depend on the order its processes were
//                                  started in; in real time, so that the simulated robot, standing
//                                  at tick 0, is not left to the damping of idle while the chain
//                                  is still being discovered (it drops 0.15 m in 0.2 s)
//   bridge.start_readers           how many hal/state readers that wait means (every process of a
//                                  launch that reads it: none then misses tick 0)
//   bridge.start_on_activation     after that, hold tick 0 (up to the same wait)
//                                 until an activation request arrived, and handle it at tick 0:
//                                 a scenario then starts at the same tick every run
//   bridge.lockstep_timeout_s      lockstep: longest wait for the wbc/command of a tick while a
//                                  wbc/command writer is matched
//   bridge.status_rate_hz          hal/status publication rate
//   bridge.start                   resting | standing
//   sim.*                          the simulated plant (see deploy/config/bridge.yaml); each pose
//                                  sim.poses.* is placed with every foot on the terrain (start_pose.hpp)
// safety.yaml: safety.* (damping, watchdog timeout, soft limits, gain bounds, the controlled
// lowering and the activation blend); torque, position and velocity limits come from the URDF
// (<limit effort lower upper velocity>). Durations become ticks at bridge.rate_hz.

#include <optional>
#include <string>

#include "groove/driver/safety_layer.hpp"
#include "groove/model/joint_map.hpp"
#include "groove/model/model.hpp"
#include "groove/runtime/parameters.hpp"
#include "groove/sim/sim_driver.hpp"

namespace groove::bridge {

enum class StartPose { kResting, kStanding };
// "resting" / "standing"; throws std::invalid_argument otherwise.
StartPose parse_start_pose(const std::string& text);
const char* to_string(StartPose pose);

struct BridgeConfig {
  double rate_hz = 0.0;
  double lockstep_timeout_s = 0.0;
  double start_wait_s = 0.0;  // wait this long for a controller before tick 0
  int start_readers = 1;
  bool start_on_activation = false;
  double status_rate_hz = 0.0;
  StartPose start = StartPose::kStanding;
  driver::SafetyConfig safety;
  sim::SimConfig sim;                 // initial_pose is the one `start` selects
  // The joints of the two poses as placed on sim.terrain (the file's on flat ground).
  JointVector standing_q_rad{JointVector::Zero()};
  JointVector resting_q_rad{JointVector::Zero()};
};

struct LoadedBridge {
  model::Model model;
  model::JointMapSpec joint_map;
  BridgeConfig config;
  std::string description;            // every value read, for the start-up log
};

struct BridgeOverrides {
  std::optional<StartPose> start;     // instead of bridge.start
  std::optional<double> rate_hz;      // instead of bridge.rate_hz
};

// Reads everything, then rejects keys nobody read (typos) in both files. Throws
// runtime::ParameterError / std::runtime_error / std::invalid_argument naming file, key and value.
LoadedBridge load_bridge(const runtime::Parameters& parameters, const BridgeOverrides& overrides = {});

// The standard way to open the shipped configuration (tests, benchmarks): load_bridge on
// `path` with "key=value" overrides applied.
LoadedBridge load_bridge_file(const std::string& path, const std::vector<std::string>& sets = {},
                              const BridgeOverrides& overrides = {});

}  // namespace groove::bridge
