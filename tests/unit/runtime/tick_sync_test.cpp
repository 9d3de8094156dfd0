#include "groove/runtime/tick_sync.hpp"

#include <gtest/gtest.h>

#include "groove/testing/allocation_counter.hpp"

namespace groove::runtime {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// Slots: 0 = state of tick k (lag 0), 1 = estimate of tick k (lag 0), 2 = schedule of tick k-1 (lag 1).
using Sync = TickSynchronizer<int, double, char>;

TEST(TickSynchronizer, ReadyOnlyWhenEveryInputOfTickKIsThere) {
  Sync sync({0, 0, 1}, 10ms);
  const auto t0 = Clock::time_point{};
  sync.offer<0>(5, 50);
  EXPECT_EQ(sync.poll(5, t0), SyncStatus::kWaiting);
  EXPECT_EQ(sync.first_missing(5), 1U);
  sync.offer<1>(4, 4.0);  // an older estimate does not satisfy tick 5
  EXPECT_EQ(sync.poll(5, t0), SyncStatus::kWaiting);
  sync.offer<1>(5, 5.0);
  // The lagged input has never been seen: waived, so start-up does not deadlock.
  EXPECT_EQ(sync.poll(5, t0), SyncStatus::kReady);
  EXPECT_EQ(sync.get<0>(), 50);
  EXPECT_EQ(sync.get<1>(), 5.0);
}

TEST(TickSynchronizer, LaggedInputIsWaitedForOnceSeen) {
  Sync sync({0, 0, 1}, 10ms);
  const auto t0 = Clock::time_point{};
  sync.offer<2>(3, 'a');
  sync.offer<0>(5, 50);
  sync.offer<1>(5, 5.0);
  EXPECT_EQ(sync.poll(5, t0), SyncStatus::kWaiting);  // needs the schedule of tick 4
  EXPECT_EQ(sync.first_missing(5), 2U);
  sync.offer<2>(4, 'b');
  EXPECT_EQ(sync.poll(5, t0), SyncStatus::kReady);
  EXPECT_EQ(sync.get<2>(), 'b');
}

TEST(TickSynchronizer, TimesOutFromTheFirstPollAfterTheLastAnswer) {
  Sync sync({0, 0, 1}, 10ms);
  const auto t0 = Clock::time_point{} + 1s;
  sync.offer<0>(7, 70);
  EXPECT_EQ(sync.poll(7, t0), SyncStatus::kWaiting);
  // A real-time clock moves on while the estimate is missing: the wait keeps running.
  sync.offer<0>(8, 80);
  EXPECT_EQ(sync.poll(8, t0 + 9ms), SyncStatus::kWaiting);
  EXPECT_EQ(sync.poll(8, t0 + 10ms), SyncStatus::kTimedOut);
  // Answering restarts it.
  sync.answered(8);
  sync.offer<0>(9, 90);
  EXPECT_EQ(sync.poll(9, t0 + 11ms), SyncStatus::kWaiting);
  EXPECT_EQ(sync.poll(9, t0 + 20ms), SyncStatus::kWaiting);
  EXPECT_EQ(sync.poll(9, t0 + 21ms), SyncStatus::kTimedOut);
}

TEST(TickSynchronizer, SlackAcceptsUpstreamDataThatFewTicksOld) {
  Sync sync({0, 0, 1}, 10ms, 2);
  const auto t0 = Clock::time_point{};
  sync.offer<2>(1, 'a');
  sync.offer<1>(3, 3.0);
  sync.offer<0>(5, 50);
  // Estimate of tick 3 and schedule of tick 1: within 2 ticks of what tick 5 needs (5 and 4)...
  EXPECT_EQ(sync.poll(5, t0), SyncStatus::kWaiting);
  EXPECT_EQ(sync.first_missing(5), 2U);  // ...the schedule is not: 1 + 1 + 2 < 5
  sync.offer<2>(2, 'b');
  EXPECT_EQ(sync.poll(5, t0), SyncStatus::kReady);
  EXPECT_EQ(sync.get<1>(), 3.0);
  // The clock slot itself has no slack: tick 6 is pending only once it arrived.
  sync.answered(5);
  EXPECT_FALSE(sync.pending().has_value());
}

TEST(TickSynchronizer, IgnoresOlderSamplesArrivingLate) {
  Sync sync({0, 0, 1}, 10ms);
  sync.offer<0>(9, 90);
  sync.offer<0>(8, 80);  // reordered: must not replace the newer one
  EXPECT_EQ(sync.get<0>(), 90);
  EXPECT_EQ(sync.tick<0>(), 9U);
}

TEST(TickSynchronizer, DoesNotAllocate) {
  Sync sync({0, 0, 1}, 10ms);
  const auto t0 = Clock::time_point{};
  testing::AllocationCounter allocations;
  for (std::uint64_t k = 0; k < 1000; ++k) {
    sync.offer<0>(k, 1);
    sync.offer<1>(k, 1.0);
    sync.offer<2>(k, 'x');
    ASSERT_EQ(sync.poll(k, t0), SyncStatus::kReady);
  }
  EXPECT_EQ(allocations.count(), 0U);
}

}  // namespace
}  // namespace groove::runtime
