#include "groove/runtime/hal_rate_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "groove/testing/allocation_counter.hpp"

namespace groove::runtime {
namespace {

// The bridge's lockstep stamp: tick × the period rounded to whole ns (apps/groove-bridge/main.cpp).
std::int64_t lockstep_stamp_ns(std::uint64_t tick, double rate_hz) {
  return static_cast<std::int64_t>(tick) * std::llround(1e9 / rate_hz);
}

// Feeds ticks [first, first + count) of a lockstep bridge at `rate_hz`; returns the last status.
HalRateStatus feed_lockstep(HalRateCheck& check, double rate_hz, std::uint64_t first, std::uint64_t count) {
  HalRateStatus status = check.status();
  for (std::uint64_t k = first; k < first + count; ++k) status = check.observe(k, lockstep_stamp_ns(k, rate_hz));
  return status;
}

TEST(HalRateCheck, LockstepAtTheConfiguredRateIsConsistentAfterOneWindow) {
  HalRateCheck check(1000.0);
  // 100 periods take 101 samples.
  EXPECT_EQ(feed_lockstep(check, 1000.0, 0, 100), HalRateStatus::kMeasuring);
  EXPECT_EQ(check.measured_rate_hz(), 0.0);
  EXPECT_EQ(feed_lockstep(check, 1000.0, 100, 1), HalRateStatus::kConsistent);
  EXPECT_DOUBLE_EQ(check.measured_rate_hz(), 1000.0);
  EXPECT_EQ(feed_lockstep(check, 1000.0, 101, 1000), HalRateStatus::kConsistent);
}

TEST(HalRateCheck, TheIssuesCaseAn800HzBridgeBehindA1kHzProcessIsAMismatchAfterTwoWindows) {
  HalRateCheck check(1000.0);
  EXPECT_EQ(feed_lockstep(check, 800.0, 0, 101), HalRateStatus::kMeasuring);
  EXPECT_EQ(feed_lockstep(check, 800.0, 101, 100), HalRateStatus::kMismatch);
  EXPECT_DOUBLE_EQ(check.measured_rate_hz(), 800.0);
  const std::string message = check.mismatch_message("deploy/config/estimator.yaml");
  EXPECT_NE(message.find("the bridge ticks at 800.0 Hz"), std::string::npos) << message;
  EXPECT_NE(message.find("bridge.rate_hz = 1000.0 Hz (deploy/config/estimator.yaml)"), std::string::npos) << message;
  EXPECT_NE(message.find("--set bridge.rate_hz=800 "), std::string::npos) << message;
}

TEST(HalRateCheck, RatesWhosePeriodIsNotWholeNanosecondsAreConsistent) {
  for (const double rate_hz : {800.0, 300.0, 7.0, 3000.0}) {
    HalRateCheck check(rate_hz);
    EXPECT_EQ(feed_lockstep(check, rate_hz, 5, 101), HalRateStatus::kConsistent) << rate_hz;
    // The bridge rounds its period to whole ns: at most 0.5 ns per period off.
    EXPECT_NEAR(check.measured_rate_hz(), rate_hz, 0.5e-9 * rate_hz * rate_hz);
  }
}

TEST(HalRateCheck, TheToleranceIsRelativeBothWays) {
  for (const double rate_hz : {1015.0, 985.0}) {
    HalRateCheck inside(1000.0, 100, 0.02);
    EXPECT_EQ(feed_lockstep(inside, rate_hz, 0, 201), HalRateStatus::kConsistent) << rate_hz;
  }
  for (const double rate_hz : {1025.0, 975.0, 400.0, 2000.0}) {
    HalRateCheck outside(1000.0, 100, 0.02);
    EXPECT_EQ(feed_lockstep(outside, rate_hz, 0, 201), HalRateStatus::kMismatch) << rate_hz;
    EXPECT_NEAR(outside.measured_rate_hz(), rate_hz, 1e-6 * rate_hz);
  }
}

TEST(HalRateCheck, LostSamplesSpanSeveralTicks) {
  HalRateCheck check(800.0);
  std::uint64_t k = 0;
  for (int i = 0; i < 101; ++i, k += 1 + static_cast<std::uint64_t>(i % 4)) check.observe(k, lockstep_stamp_ns(k, 800.0));
  EXPECT_EQ(check.status(), HalRateStatus::kConsistent);
  EXPECT_DOUBLE_EQ(check.measured_rate_hz(), 800.0);
}

// A real-time bridge (apps/groove-bridge/main.cpp): stamps are wall times of deadline + wake-up
// latency (up to 10 % of a period), and an overrun of `overrun_periods` re-anchors the deadlines
// (the bridge never bursts to catch up). `overruns(k)` says whether tick k overruns. Returns the
// windows of 100 periods that end with the status kMismatch.
template <class Overruns>
int realtime_mismatches(HalRateCheck& check, double rate_hz, std::uint64_t ticks, Overruns overruns,
                        std::uniform_real_distribution<double> overrun_periods, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> latency_ns(0.0, 0.1e9 / rate_hz);
  const double period_ns = 1e9 / rate_hz;
  double deadline_ns = 1e12;
  int mismatches = 0;
  for (std::uint64_t k = 0; k < ticks; ++k) {
    const HalRateStatus status = check.observe(k, static_cast<std::int64_t>(deadline_ns + latency_ns(random)));
    if (k > 0 && k % 100 == 0 && status == HalRateStatus::kMismatch) ++mismatches;  // no sample is lost
    deadline_ns += overruns(k, random) ? period_ns * overrun_periods(random) : period_ns;
  }
  return mismatches;
}

// Each tick overruns with probability `fraction`.
auto at_random(double fraction) {
  return [fraction](std::uint64_t, std::mt19937& random) { return std::uniform_real_distribution<double>()(random) < fraction; };
}

TEST(HalRateCheck, RealTimeJitterAndStallsDoNotFoolIt) {
  // 10 % of the ticks stall for 3 to 50 periods: the mean rate is less than a third of the
  // nominal one. 20 runs of 10 windows, every one consistent.
  for (unsigned seed = 1; seed <= 20; ++seed) {
    HalRateCheck check(1000.0);
    EXPECT_EQ(realtime_mismatches(check, 1000.0, 1001, at_random(0.1), std::uniform_real_distribution<double>(3.0, 50.0), seed), 0)
        << "seed " << seed;
    EXPECT_EQ(check.status(), HalRateStatus::kConsistent) << "seed " << seed;
  }
  // The issue's case in real time: a mismatch from the second window on.
  HalRateCheck slow(1000.0);
  EXPECT_EQ(realtime_mismatches(slow, 800.0, 1001, at_random(0.1), std::uniform_real_distribution<double>(3.0, 50.0), 7), 9);
  EXPECT_NEAR(slow.measured_rate_hz(), 800.0, 25.0);
}

TEST(HalRateCheck, AnOverloadedRealTimeBridgeIsNotASlowerOne) {
  // 90 % of the ticks take 1.2 to 2 periods (a starved bridge): the median period is long, but
  // the on-time ticks keep the shortest at the configured rate.
  for (unsigned seed = 1; seed <= 20; ++seed) {
    HalRateCheck check(1000.0);
    EXPECT_EQ(realtime_mismatches(check, 1000.0, 1001, at_random(0.9), std::uniform_real_distribution<double>(1.2, 2.0), seed), 0)
        << "seed " << seed;
  }
  // ... while an 800 Hz bridge so loaded still is one.
  HalRateCheck slow(1000.0);
  EXPECT_EQ(realtime_mismatches(slow, 800.0, 1001, at_random(0.9), std::uniform_real_distribution<double>(1.2, 2.0), 3), 9);
}

TEST(HalRateCheck, OneStalledWindowIsNoVerdictTwoAre) {
  const auto stalled_window = [](std::uint64_t first_stalled) {
    return [first_stalled](std::uint64_t k, std::mt19937&) { return k >= first_stalled && k < first_stalled + 100; };
  };
  HalRateCheck start_up(1000.0);
  EXPECT_EQ(realtime_mismatches(start_up, 1000.0, 1001, stalled_window(0), std::uniform_real_distribution<double>(2.0, 3.0), 1), 0);
  EXPECT_EQ(start_up.status(), HalRateStatus::kConsistent);
  // Such a bridge does not hold its rate (header comment).
  const auto two_stalled_windows = [](std::uint64_t k, std::mt19937&) { return k >= 300 && k < 500; };
  HalRateCheck starved(1000.0);
  EXPECT_EQ(realtime_mismatches(starved, 1000.0, 501, two_stalled_windows, std::uniform_real_distribution<double>(2.0, 3.0), 1), 1);
}

TEST(HalRateCheck, ARestartedBridgeStartsANewTimeBaseAndIsJudgedAgain) {
  HalRateCheck check(1000.0);
  EXPECT_EQ(feed_lockstep(check, 1000.0, 0, 161), HalRateStatus::kConsistent);
  // The bridge restarts at 500 Hz: its tick 0 takes no period across the restart. The window
  // under way then holds 60 periods at 1 kHz and 40 at 500 Hz (its shortest at 1 kHz); the next
  // two are all at 500 Hz.
  EXPECT_EQ(feed_lockstep(check, 500.0, 0, 41), HalRateStatus::kConsistent);
  EXPECT_EQ(feed_lockstep(check, 500.0, 41, 100), HalRateStatus::kConsistent);
  EXPECT_EQ(feed_lockstep(check, 500.0, 141, 100), HalRateStatus::kMismatch);
  EXPECT_DOUBLE_EQ(check.measured_rate_hz(), 500.0);
}

TEST(HalRateCheck, ResetForgetsEverything) {
  HalRateCheck check(1000.0);
  feed_lockstep(check, 800.0, 0, 201);
  ASSERT_EQ(check.status(), HalRateStatus::kMismatch);
  check.reset();
  EXPECT_EQ(check.status(), HalRateStatus::kMeasuring);
  EXPECT_EQ(check.measured_rate_hz(), 0.0);
  EXPECT_EQ(feed_lockstep(check, 800.0, 0, 101), HalRateStatus::kMeasuring);  // one window again
  EXPECT_EQ(feed_lockstep(check, 1000.0, 0, 101), HalRateStatus::kConsistent);
}

TEST(HalRateCheck, ObserveDoesNotAllocate) {
  HalRateCheck check(1000.0, HalRateCheck::kMaxWindowPeriods);
  testing::AllocationCounter allocations;
  feed_lockstep(check, 800.0, 0, 3 * HalRateCheck::kMaxWindowPeriods);
  EXPECT_EQ(allocations.count(), 0U);
  EXPECT_EQ(check.status(), HalRateStatus::kMismatch);
}

TEST(HalRateCheck, RejectsABadConfiguration) {
  EXPECT_THROW(HalRateCheck(0.0), std::invalid_argument);
  EXPECT_THROW(HalRateCheck(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(HalRateCheck(1000.0, 0), std::invalid_argument);
  EXPECT_THROW(HalRateCheck(1000.0, HalRateCheck::kMaxWindowPeriods + 1), std::invalid_argument);
  EXPECT_THROW(HalRateCheck(1000.0, 100, 0.0), std::invalid_argument);
  EXPECT_THROW(HalRateCheck(1000.0, 100, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace groove::runtime
