// The bridge's hal/status report (groove::bridge::StatusReporter) around a real SafetyLayer:
// conversion rejections are counted with the safety layer's, and last_event names the cause of
// each mode change and rejection.
#include "groove/bridge/status_report.hpp"

#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "hyq_sim.hpp"

namespace groove::bridge {
namespace {

TEST(BridgeStatus, CountsConversionRejectsAndNamesEveryEvent) {
  const LoadedBridge loaded = sim::testing::hyq();
  driver::SafetyLayer safety(loaded.config.safety);
  StatusReporter reporter(loaded.config.safety.watchdog_ticks);
  HalState state;
  JointCommand command;
  command.q_des_rad = loaded.config.standing_q_rad;
  command.kp_Nm_rad.setConstant(100.0);

  const ModeRequest activate = ModeRequest::kActivate;
  reporter.on_mode_request(activate, "operator", "stand up");
  reporter.on_step(safety.step(state, {nullptr, {&activate, 1}, false}), nullptr);
  EXPECT_STREQ(reporter.last_event(), "idle -> active: activate by operator (stand up)");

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
}

TEST(BridgeStatus, ReportsPeriodStatisticsPerWindowAndOverruns) {
  StatusReporter reporter(50);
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
