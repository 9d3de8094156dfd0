// The bridge's hal/status report (groove::driver::StatusReporter) around a real SafetyLayer:
// conversion rejections are counted with the safety layer's, and last_event names the cause of
// each mode change and rejection.
#include "groove/driver/status_report.hpp"

#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "hyq_sim.hpp"

namespace groove::bridge {
namespace {

TEST(BridgeStatus, CountsConversionRejectsAndNamesEveryEvent) {
  const LoadedBridge loaded = sim::testing::hyq();
  driver::SafetyLayer safety(loaded.config.safety);
  driver::StatusReporter reporter(loaded.config.safety);
  HalState state;
  JointCommand command;
  command.q_des_rad = loaded.config.standing_q_rad;
  command.kp_Nm_rad.setConstant(100.0);

  const ModeRequest activate = ModeRequest::kActivate;
  reporter.on_mode_request(activate, "operator", "stand up");
  reporter.on_step(safety.step(state, {nullptr, {&activate, 1}, false}), nullptr);
  EXPECT_STREQ(reporter.last_event(), "idle -> active: activate by operator (stand up)");
  reporter.report(safety.output());  // published: from now on a rejection may replace it

  reporter.on_conversion_reject(1, "tau_ff", "NaN or Inf");
  state.tick = 1;
  reporter.on_step(safety.step(state, {}), nullptr);
  EXPECT_STREQ(reporter.last_event(), "wbc/command tick 1 rejected: tau_ff is NaN or Inf");

  state.tick = 2;
  command.tick = 2;
  command.kp_Nm_rad[0] = 1e5;  // above kp_max
  reporter.on_step(safety.step(state, {&command, {}, false}), &command);
  EXPECT_STREQ(reporter.last_event(), "wbc/command tick 2 rejected by the safety layer: gain out of range");

  command.kp_Nm_rad[0] = 100.0;
  state.tick = 3;
  command.tick = 3;
  reporter.on_step(safety.step(state, {&command, {}, false}), &command);
  const std::uint32_t limit = loaded.config.safety.watchdog_ticks;
  for (std::uint64_t k = 4; k <= 3 + limit + 1; ++k) {
    state.tick = k;
    reporter.on_step(safety.step(state, {}), nullptr);
  }
  ASSERT_EQ(safety.mode(), HalMode::kDamping);
  const std::string expected = "active -> damping: watchdog at tick " + std::to_string(4 + limit) +
                               ", last command tick 3, limit " + std::to_string(limit);
  EXPECT_EQ(reporter.last_event(), expected);

  const HalStatus& status = reporter.report(safety.output());
  EXPECT_EQ(status.rejected_commands, 2u) << "one by the conversion, one by the safety layer";
  EXPECT_EQ(status.watchdog_trips, 1u);
  EXPECT_EQ(status.mode, HalMode::kDamping);
  EXPECT_EQ(std::string(status.last_event.data()), expected);

  // Activated again with no command after that: the watchdog counted from the activation, and the
  // event says so instead of naming the old command.
  const std::uint64_t activation = 100;
  state.tick = activation;
  reporter.on_mode_request(activate, "operator", "again");
  reporter.on_step(safety.step(state, {nullptr, {&activate, 1}, false}), nullptr);
  ASSERT_EQ(safety.mode(), HalMode::kActive);
  std::uint64_t k = activation;
  while (safety.mode() == HalMode::kActive && k < activation + 10 * limit) {
    state.tick = ++k;
    reporter.on_step(safety.step(state, {}), nullptr);
  }
  ASSERT_EQ(safety.mode(), HalMode::kDamping);
  EXPECT_EQ(reporter.last_event(), "active -> damping: watchdog at tick " + std::to_string(k) + ", activated at tick " +
                                       std::to_string(activation) + ", no command, limit " + std::to_string(limit));
  EXPECT_EQ(k, activation + limit + 1);
}

TEST(BridgeStatus, NamesACommandRateTrip) {
  const LoadedBridge loaded = sim::testing::hyq();
  const driver::SafetyConfig& config = loaded.config.safety;
  // Ticks 1 .. window - 1 after the activation at tick 0, a command in every watchdog_ticks-th.
  const std::uint32_t in_window = (config.command_window_ticks - 1) / config.watchdog_ticks;
  ASSERT_LT(in_window, config.min_commands_in_window);
  driver::SafetyLayer safety(config);
  driver::StatusReporter reporter(config);
  HalState state;
  JointCommand command;
  command.q_des_rad = loaded.config.standing_q_rad;
  command.kp_Nm_rad.setConstant(100.0);
  const ModeRequest activate = ModeRequest::kActivate;
  reporter.on_step(safety.step(state, {nullptr, {&activate, 1}, false}), nullptr);
  // A command every watchdog_ticks ticks: never silent for longer than the limit, far too few.
  std::uint64_t k = 0;
  while (safety.mode() == HalMode::kActive && k < 10 * config.command_window_ticks) {
    state.tick = ++k;
    command.tick = k;
    const JointCommand* sent = k % config.watchdog_ticks == 0 ? &command : nullptr;
    reporter.on_step(safety.step(state, {sent, {}, false}), sent);
  }
  ASSERT_EQ(safety.mode(), HalMode::kDamping);
  EXPECT_EQ(safety.output().trip, driver::WatchdogTrip::kCommandRate);
  EXPECT_EQ(k + 1, config.command_window_ticks) << "tripped as soon as the window was full";
  const std::string trip = "active -> damping: command rate at tick " + std::to_string(k) + ", " +
                           std::to_string(in_window) + " commands in " + std::to_string(config.command_window_ticks) +
                           " ticks, min " + std::to_string(config.min_commands_in_window);
  EXPECT_EQ(reporter.last_event(), trip);

  // A rejection in the same status period does not hide why the mode changed; once published, the
  // event is the latest again.
  reporter.on_conversion_reject(k, "tau_ff", "NaN or Inf");
  EXPECT_EQ(reporter.last_event(), trip);
  EXPECT_EQ(std::string(reporter.report(safety.output()).last_event.data()), trip);
  reporter.on_conversion_reject(k + 1, "tau_ff", "NaN or Inf");
  EXPECT_EQ(reporter.last_event(), "wbc/command tick " + std::to_string(k + 1) + " rejected: tau_ff is NaN or Inf");
}

TEST(BridgeStatus, ReportsPeriodStatisticsPerWindowAndOverruns) {
  driver::StatusReporter reporter(sim::testing::hyq().config.safety);
  driver::SafetyOutput out;
  reporter.on_period(0.001);
  reporter.on_period(0.003);
  reporter.on_overrun();
  const HalStatus& first = reporter.report(out);
  EXPECT_DOUBLE_EQ(first.period_mean_s, 0.002);
  EXPECT_DOUBLE_EQ(first.period_max_s, 0.003);
  EXPECT_EQ(first.overruns, 1u);
  reporter.on_period(0.001);
  const HalStatus& second = reporter.report(out);
  EXPECT_DOUBLE_EQ(second.period_max_s, 0.001) << "a new window";
  EXPECT_EQ(second.overruns, 1u) << "overruns are cumulative";
}

}  // namespace
}  // namespace groove::bridge
