#include "groove/bridge/bridge_setup.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "groove/runtime/log.hpp"
#include "groove/sim/sim_driver.hpp"

namespace groove::bridge {

const driver::DriverRegistry<LoadedBridge>& drivers() {
  static const driver::DriverRegistry<LoadedBridge> registry = [] {
    driver::DriverRegistry<LoadedBridge> r;
    r.add("sim", "the simulated plant of hal/sim, in-process", [](const LoadedBridge& loaded) {
      return std::make_unique<sim::SimDriver>(loaded.model, loaded.joint_map, loaded.config.sim);
    });
    return r;
  }();
  return registry;
}

driver::BridgeLoopConfig loop_config(const BridgeConfig& config, driver::ClockMode clock, double duration_s) {
  driver::BridgeLoopConfig c;
  c.rate_hz = config.rate_hz;
  c.clock = clock;
  c.lockstep_timeout_s = config.lockstep_timeout_s;
  c.status_rate_hz = config.status_rate_hz;
  c.start_wait_s = config.start_wait_s;
  c.start_readers = config.start_readers;
  c.start_on_activation = config.start_on_activation;
  c.duration_s = duration_s;
  c.safety = config.safety;
  return c;
}

void log_start(const LoadedBridge& loaded, std::string_view driver_name, driver::ClockMode clock) {
  const BridgeConfig& config = loaded.config;
  for (std::size_t begin = 0, end = 0; begin < loaded.description.size(); begin = end + 1) {
    end = std::min(loaded.description.find('\n', begin), loaded.description.size());
    GROOVE_LOG_INFO("  %s", loaded.description.substr(begin, end - begin).c_str());
  }
  GROOVE_LOG_INFO("driver %.*s, clock %s, %.1f Hz, start %s, watchdog %u ticks, at least %u commands in %u ticks, "
                  "lowering %u ticks, activation blend %u ticks, terrain of %d surfaces",
                  static_cast<int>(driver_name.size()), driver_name.data(), driver::to_string(clock), config.rate_hz,
                  to_string(config.start), config.safety.watchdog_ticks, config.safety.min_commands_in_window,
                  config.safety.command_window_ticks, config.safety.lowering_ticks,
                  config.safety.activation_blend_ticks, config.sim.terrain.size());
  const sim::InitialPose& start = config.sim.initial_pose;
  const Eigen::Vector3d rpy_deg = start.rpy_rad * 180.0 / M_PI;
  const JointVector& q0 = start.q_rad;
  GROOVE_LOG_INFO("start pose on the terrain: base roll %.2f pitch %.2f yaw %.2f deg; joints (rad) LF %.4f %.4f %.4f, "
                  "RF %.4f %.4f %.4f, LH %.4f %.4f %.4f, RH %.4f %.4f %.4f",
                  rpy_deg.x(), rpy_deg.y(), rpy_deg.z(), q0[0], q0[1], q0[2], q0[3], q0[4], q0[5], q0[6], q0[7], q0[8],
                  q0[9], q0[10], q0[11]);
}

}  // namespace groove::bridge
