#pragma once
// A RobotDriver with no robot behind it, for unit tests of the bridge and the safety layer:
// read() returns states scripted by the test, write() records what it was given, and any call
// can be made to fail once with a chosen status.
//
// read()/write() are allocation-free: scripted states are stored before the run and the write log
// is reserved at construction (writes past its capacity are counted and kept as last_write() but
// not logged).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "groove/driver/robot_driver.hpp"

namespace groove::driver {

class MockDriver final : public RobotDriver {
 public:
  explicit MockDriver(std::size_t write_log_capacity = 4096);

  // Scripting (test set-up time; may allocate). read() serves the pushed states in order, then
  // repeats the last one; before any push it serves a default HalState.
  void push_state(const HalState& state);
  // The next call of that hook fails with `status` (not kOk) and `text` as last_error().
  void fail_next_configure(DriverStatus status, std::string text);
  void fail_next_read(DriverStatus status, std::string text);
  void fail_next_write(DriverStatus status, std::string text);

  // Observation.
  const std::vector<TorqueCommand>& write_log() const { return write_log_; }
  std::size_t write_count() const { return write_count_; }
  const TorqueCommand& last_write() const { return last_write_; }
  std::size_t read_count() const { return read_count_; }
  const DriverConfig& config() const { return config_; }

 private:
  struct Failure {
    DriverStatus status;
    std::string text;
  };

  DriverStatus on_configure(const DriverConfig& config) override;
  DriverStatus on_activate() override;
  DriverStatus on_deactivate() override;
  DriverStatus on_read(HalState& state) noexcept override;
  DriverStatus on_write(const TorqueCommand& command) noexcept override;
  DriverStatus take_failure(std::optional<Failure>& failure) noexcept;

  DriverConfig config_;
  std::vector<HalState> script_;
  std::size_t next_state_ = 0;
  HalState served_;
  std::vector<TorqueCommand> write_log_;
  std::size_t write_count_ = 0;
  TorqueCommand last_write_;
  std::size_t read_count_ = 0;
  std::optional<Failure> configure_failure_;
  std::optional<Failure> read_failure_;
  std::optional<Failure> write_failure_;
};

}  // namespace groove::driver
