#pragma once
// HyQ in the simulator with the shipped settings (deploy/config/bridge.yaml), for the physics
// tests: a SimDriver configured at 1 kHz and a joint PD that holds a posture.
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "groove/bridge/bridge_config.hpp"
#include "groove/sim/sim_driver.hpp"

namespace groove::sim::testing {

inline std::string source_path(const std::string& relative) { return std::string(GROOVE_SOURCE_DIR) + "/" + relative; }

// The shipped bridge configuration with `sets` applied (e.g. "sim.terrain=terrain_slope30.yaml").
inline bridge::LoadedBridge hyq(const std::vector<std::string>& sets = {}) {
  return bridge::load_bridge_file(source_path("deploy/config/bridge.yaml"), sets);
}

constexpr double kPeriod = 1e-3;

// Builds, configures (1 kHz) and activates a SimDriver; fails the test on any error.
inline std::unique_ptr<SimDriver> make_driver(const bridge::LoadedBridge& loaded, const SimConfig& config) {
  auto driver = std::make_unique<SimDriver>(loaded.model, loaded.joint_map, config);
  if (driver->configure({kPeriod, ""}) != driver::DriverStatus::kOk ||
      driver->activate() != driver::DriverStatus::kOk) {
    ADD_FAILURE() << "SimDriver: " << driver->last_error();
  }
  return driver;
}

// Joint PD gains of the tests: stiff enough to stand, kd well inside the 1 kHz hold limit.
constexpr double kKp = 400.0;  // N m/rad
constexpr double kKd = 10.0;   // N m s/rad

// One tick under joint PD towards q_des: read, τ = kp (q_des − q) − kd q̇, write.
inline bool pd_tick(SimDriver& driver, const JointVector& q_des, HalState& state) {
  if (driver.read(state) != driver::DriverStatus::kOk) return false;
  driver::TorqueCommand command;
  command.tau_Nm = kKp * (q_des - state.q_rad) - kKd * state.qd_rad_s;
  return driver.write(command) == driver::DriverStatus::kOk;
}

}  // namespace groove::sim::testing
