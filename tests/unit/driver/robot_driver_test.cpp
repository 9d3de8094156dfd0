// Lifecycle of RobotDriver (enforced by the base class for every implementation) and the mock.
#include "groove/driver/mock_driver.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "groove/testing/allocation_counter.hpp"

namespace groove::driver {
namespace {

DriverConfig valid_config() { return DriverConfig{.period_s = 0.001, .parameters_file = "mock.yaml"}; }

HalState state_with_tick(std::uint64_t tick) {
  HalState s;
  s.tick = tick;
  s.q_rad.setConstant(0.1 * static_cast<double>(tick));
  return s;
}

TEST(RobotDriver, ReadAndWriteOutsideActiveTouchNothing) {
  MockDriver driver;
  HalState s = state_with_tick(7);
  EXPECT_EQ(driver.read(s), DriverStatus::kNotActive);
  EXPECT_EQ(driver.write(TorqueCommand{}), DriverStatus::kNotActive);
  EXPECT_EQ(s.tick, 7u);
  ASSERT_EQ(driver.configure(valid_config()), DriverStatus::kOk);
  EXPECT_EQ(driver.read(s), DriverStatus::kNotActive);
  EXPECT_EQ(driver.write(TorqueCommand{}), DriverStatus::kNotActive);
  EXPECT_EQ(driver.read_count(), 0u);
  EXPECT_EQ(driver.write_count(), 0u);
}

TEST(RobotDriver, LifecycleTransitions) {
  MockDriver driver;
  EXPECT_EQ(driver.state(), DriverState::kUnconfigured);
  EXPECT_EQ(driver.activate(), DriverStatus::kInvalidTransition);
  EXPECT_EQ(driver.deactivate(), DriverStatus::kInvalidTransition);
  EXPECT_EQ(driver.state(), DriverState::kUnconfigured);

  ASSERT_EQ(driver.configure(valid_config()), DriverStatus::kOk);
  EXPECT_EQ(driver.state(), DriverState::kInactive);
  EXPECT_EQ(driver.config().parameters_file, "mock.yaml");
  EXPECT_EQ(driver.configure(valid_config()), DriverStatus::kOk) << "re-configure while inactive";
  ASSERT_EQ(driver.activate(), DriverStatus::kOk);
  EXPECT_EQ(driver.state(), DriverState::kActive);
  EXPECT_EQ(driver.activate(), DriverStatus::kInvalidTransition);
  EXPECT_EQ(driver.configure(valid_config()), DriverStatus::kInvalidTransition);
  EXPECT_EQ(driver.state(), DriverState::kActive);
  ASSERT_EQ(driver.deactivate(), DriverStatus::kOk);
  EXPECT_EQ(driver.state(), DriverState::kInactive);
  EXPECT_FALSE(driver.last_error().empty()) << "the refused calls left their reason";
}

TEST(RobotDriver, InvalidPeriodIsAConfigError) {
  MockDriver driver;
  DriverConfig cfg = valid_config();
  cfg.period_s = 0.0;
  EXPECT_EQ(driver.configure(cfg), DriverStatus::kInvalidConfig);
  EXPECT_EQ(driver.state(), DriverState::kError);
  EXPECT_NE(driver.last_error().find("period_s"), std::string_view::npos);
  EXPECT_EQ(driver.configure(valid_config()), DriverStatus::kOk);
  EXPECT_EQ(driver.state(), DriverState::kInactive);
  EXPECT_TRUE(driver.last_error().empty());
}

class ThrowingDriver final : public RobotDriver {
  DriverStatus on_configure(const DriverConfig& cfg) override {
    throw std::runtime_error(cfg.parameters_file + ": key 'terrain.mu': value -1 must be >= 0");
  }
  DriverStatus on_activate() override { return DriverStatus::kOk; }
  DriverStatus on_deactivate() override { return DriverStatus::kOk; }
  DriverStatus on_read(HalState&) noexcept override { return DriverStatus::kOk; }
  DriverStatus on_write(const TorqueCommand&) noexcept override { return DriverStatus::kOk; }
};

TEST(RobotDriver, ConfigureTurnsAThrowingHookIntoStatusAndText) {
  ThrowingDriver driver;
  EXPECT_EQ(driver.configure(valid_config()), DriverStatus::kInvalidConfig);
  EXPECT_EQ(driver.state(), DriverState::kError);
  EXPECT_EQ(driver.last_error(), "mock.yaml: key 'terrain.mu': value -1 must be >= 0");
}

TEST(RobotDriver, LongErrorTextIsTruncatedToCapacity) {
  MockDriver driver;
  const std::string text(1000, 'x');
  driver.fail_next_configure(DriverStatus::kInvalidConfig, text);
  EXPECT_EQ(driver.configure(valid_config()), DriverStatus::kInvalidConfig);
  EXPECT_EQ(driver.last_error().size(), RobotDriver::kErrorTextCapacity);
}

TEST(MockDriver, ServesScriptedStatesInOrderThenRepeatsTheLast) {
  MockDriver driver;
  driver.push_state(state_with_tick(1));
  driver.push_state(state_with_tick(2));
  ASSERT_EQ(driver.configure(valid_config()), DriverStatus::kOk);
  ASSERT_EQ(driver.activate(), DriverStatus::kOk);
  HalState s;
  for (std::uint64_t expected : {1u, 2u, 2u, 2u}) {
    ASSERT_EQ(driver.read(s), DriverStatus::kOk);
    EXPECT_EQ(s.tick, expected);
    EXPECT_DOUBLE_EQ(s.q_rad[5], 0.1 * static_cast<double>(expected));
  }
  EXPECT_EQ(driver.read_count(), 4u);
}

TEST(MockDriver, RecordsWritesUpToItsLogCapacity) {
  MockDriver driver(2);
  ASSERT_EQ(driver.configure(valid_config()), DriverStatus::kOk);
  ASSERT_EQ(driver.activate(), DriverStatus::kOk);
  for (std::uint64_t k = 0; k < 3; ++k) {
    TorqueCommand cmd;
    cmd.tick = k;
    cmd.tau_Nm.setConstant(static_cast<double>(k) + 0.5);
    ASSERT_EQ(driver.write(cmd), DriverStatus::kOk);
  }
  ASSERT_EQ(driver.write_log().size(), 2u);
  EXPECT_EQ(driver.write_log()[1].tick, 1u);
  EXPECT_EQ(driver.write_count(), 3u);
  EXPECT_EQ(driver.last_write().tick, 2u);
  EXPECT_DOUBLE_EQ(driver.last_write().tau_Nm[11], 2.5);
}

TEST(MockDriver, AScriptedFailurePutsTheDriverInErrorUntilReconfigured) {
  MockDriver driver;
  ASSERT_EQ(driver.configure(valid_config()), DriverStatus::kOk);
  ASSERT_EQ(driver.activate(), DriverStatus::kOk);
  driver.fail_next_read(DriverStatus::kCommunicationError, "EtherCAT link down");
  HalState s;
  EXPECT_EQ(driver.read(s), DriverStatus::kCommunicationError);
  EXPECT_EQ(driver.state(), DriverState::kError);
  EXPECT_EQ(driver.last_error(), "EtherCAT link down");
  EXPECT_EQ(driver.read(s), DriverStatus::kNotActive);
  EXPECT_EQ(driver.activate(), DriverStatus::kInvalidTransition);
  ASSERT_EQ(driver.configure(valid_config()), DriverStatus::kOk);
  ASSERT_EQ(driver.activate(), DriverStatus::kOk);
  EXPECT_EQ(driver.read(s), DriverStatus::kOk) << "the failure was one-shot";

  driver.fail_next_write(DriverStatus::kHardwareFault, "KFE valve fault");
  EXPECT_EQ(driver.write(TorqueCommand{}), DriverStatus::kHardwareFault);
  EXPECT_EQ(driver.state(), DriverState::kError);
  EXPECT_EQ(driver.write_count(), 0u);
}

TEST(MockDriver, RejectsAScriptedFailureWithOkStatus) {
  MockDriver driver;
  EXPECT_THROW(driver.fail_next_read(DriverStatus::kOk, "x"), std::invalid_argument);
}

TEST(MockDriver, ReadAndWriteDoNotAllocate) {
  MockDriver driver(16);
  driver.push_state(state_with_tick(3));
  ASSERT_EQ(driver.configure(valid_config()), DriverStatus::kOk);
  ASSERT_EQ(driver.activate(), DriverStatus::kOk);
  HalState s;
  TorqueCommand cmd;
  const groove::testing::AllocationCounter allocations;
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(driver.read(s), DriverStatus::kOk);
    ASSERT_EQ(driver.write(cmd), DriverStatus::kOk);
  }
  EXPECT_EQ(allocations.count(), 0u);
}

}  // namespace
}  // namespace groove::driver
