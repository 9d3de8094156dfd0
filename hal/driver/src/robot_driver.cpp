#include "groove/driver/robot_driver.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

namespace groove::driver {

std::string_view to_string(DriverStatus status) {
  switch (status) {
    case DriverStatus::kOk: return "ok";
    case DriverStatus::kNotActive: return "not active";
    case DriverStatus::kInvalidTransition: return "invalid lifecycle transition";
    case DriverStatus::kInvalidConfig: return "invalid configuration";
    case DriverStatus::kTimeout: return "timeout";
    case DriverStatus::kCommunicationError: return "communication error";
    case DriverStatus::kHardwareFault: return "hardware fault";
  }
  return "unknown";
}

std::string_view to_string(DriverState state) {
  switch (state) {
    case DriverState::kUnconfigured: return "unconfigured";
    case DriverState::kInactive: return "inactive";
    case DriverState::kActive: return "active";
    case DriverState::kError: return "error";
  }
  return "unknown";
}

DriverStatus RobotDriver::configure(const DriverConfig& config) {
  if (state_ == DriverState::kActive) {
    set_error("configure() called while active; deactivate() first");
    return DriverStatus::kInvalidTransition;
  }
  if (!(config.period_s > 0.0) || !std::isfinite(config.period_s)) {
    set_error("DriverConfig.period_s must be a finite value > 0");
    state_ = DriverState::kError;
    return DriverStatus::kInvalidConfig;
  }
  error_length_ = 0;
  DriverStatus status = DriverStatus::kOk;
  try {
    status = on_configure(config);
  } catch (const std::exception& e) {
    set_error(e.what());
    status = DriverStatus::kInvalidConfig;
  }
  return finish(status, DriverState::kInactive);
}

DriverStatus RobotDriver::activate() {
  if (state_ != DriverState::kInactive) {
    set_error("activate() is only allowed from the inactive (configured) state");
    return DriverStatus::kInvalidTransition;
  }
  return finish(on_activate(), DriverState::kActive);
}

DriverStatus RobotDriver::deactivate() {
  if (state_ != DriverState::kActive) {
    set_error("deactivate() is only allowed from the active state");
    return DriverStatus::kInvalidTransition;
  }
  return finish(on_deactivate(), DriverState::kInactive);
}

DriverStatus RobotDriver::read(HalState& state) noexcept {
  if (state_ != DriverState::kActive) return DriverStatus::kNotActive;
  return finish(on_read(state), DriverState::kActive);
}

DriverStatus RobotDriver::write(const TorqueCommand& command) noexcept {
  if (state_ != DriverState::kActive) return DriverStatus::kNotActive;
  return finish(on_write(command), DriverState::kActive);
}

void RobotDriver::set_error(std::string_view text) noexcept {
  error_length_ = std::min(text.size(), error_text_.size());
  std::copy_n(text.data(), error_length_, error_text_.data());
}

DriverStatus RobotDriver::finish(DriverStatus status, DriverState on_success) noexcept {
  state_ = status == DriverStatus::kOk ? on_success : DriverState::kError;
  return status;
}

}  // namespace groove::driver
