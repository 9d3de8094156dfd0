#include "groove/driver/mock_driver.hpp"

#include <stdexcept>
#include <utility>

namespace groove::driver {

namespace {
void require_failure_status(DriverStatus status) {
  if (status == DriverStatus::kOk) {
    throw std::invalid_argument("MockDriver: a scripted failure needs a status other than kOk");
  }
}
}  // namespace

MockDriver::MockDriver(std::size_t write_log_capacity) { write_log_.reserve(write_log_capacity); }

void MockDriver::push_state(const HalState& state) { script_.push_back(state); }

void MockDriver::fail_next_configure(DriverStatus status, std::string text) {
  require_failure_status(status);
  configure_failure_ = Failure{status, std::move(text)};
}
void MockDriver::fail_next_read(DriverStatus status, std::string text) {
  require_failure_status(status);
  read_failure_ = Failure{status, std::move(text)};
}
void MockDriver::fail_next_write(DriverStatus status, std::string text) {
  require_failure_status(status);
  write_failure_ = Failure{status, std::move(text)};
}

DriverStatus MockDriver::on_configure(const DriverConfig& config) {
  config_ = config;
  return take_failure(configure_failure_);
}

DriverStatus MockDriver::on_activate() { return DriverStatus::kOk; }
DriverStatus MockDriver::on_deactivate() { return DriverStatus::kOk; }

DriverStatus MockDriver::on_read(HalState& state) noexcept {
  if (const DriverStatus failed = take_failure(read_failure_); failed != DriverStatus::kOk) {
    return failed;
  }
  if (next_state_ < script_.size()) served_ = script_[next_state_++];
  state = served_;
  ++read_count_;
  return DriverStatus::kOk;
}

DriverStatus MockDriver::on_write(const TorqueCommand& command) noexcept {
  if (const DriverStatus failed = take_failure(write_failure_); failed != DriverStatus::kOk) {
    return failed;
  }
  last_write_ = command;
  if (write_log_.size() < write_log_.capacity()) write_log_.push_back(command);
  ++write_count_;
  return DriverStatus::kOk;
}

DriverStatus MockDriver::take_failure(std::optional<Failure>& failure) noexcept {
  if (!failure) return DriverStatus::kOk;
  const DriverStatus status = failure->status;
  set_error(failure->text);
  failure.reset();
  return status;
}

}  // namespace groove::driver
