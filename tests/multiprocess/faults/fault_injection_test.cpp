// Unit tests of runtime::FaultInjector, the GROOVE_FAULTS syntax, and the rejection of every kind
// of bad input on every component input topic: a corrupted sample never passes from_msg, a stale
// one is refused by the TickSynchronizer, and drain() counts both.
#include "groove/runtime/fault_injection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <vector>

#include "groove/runtime/conversions.hpp"
#include "groove/runtime/reject_counter.hpp"
#include "groove/runtime/tick_sync.hpp"
#include "groove/testing/allocation_counter.hpp"

namespace groove::runtime {
namespace {

msg::HalState state_of_tick(std::uint64_t tick) {
  msg::HalState m;
  m.header().tick(tick);
  m.imu_orientation().w(1.0);
  return m;
}

// Pushes ticks 0..n-1 through the injector and returns the ticks that come out, in order.
std::vector<std::uint64_t> pass(FaultInjector<msg::HalState>& injector, std::uint64_t n) {
  std::vector<std::uint64_t> out;
  msg::HalState m;
  for (std::uint64_t k = 0; k < n; ++k) {
    injector.push(state_of_tick(k));
    while (injector.pop(m)) out.push_back(m.header().tick());
  }
  return out;
}

TEST(FaultPlan, ParsesEntriesAndNamesTheBadOnes) {
  const auto plan = parse_fault_plan("in:wbc/command:drop=0.2,delay=2,seed=7 ; out:hal/state:reorder=0.1,nan=0.01");
  ASSERT_EQ(plan.size(), 2U);
  EXPECT_EQ(plan[0].direction, FaultDirection::kIn);
  EXPECT_EQ(plan[0].topic, "wbc/command");
  EXPECT_EQ(plan[0].spec.drop, 0.2);
  EXPECT_EQ(plan[0].spec.delay, 2U);
  EXPECT_EQ(plan[0].spec.seed, 7U);
  EXPECT_EQ(plan[1].direction, FaultDirection::kOut);
  EXPECT_EQ(plan[1].spec.reorder, 0.1);
  EXPECT_EQ(plan[1].spec.nan, 0.01);
  EXPECT_TRUE(parse_fault_plan("").empty());
  const auto message = [](const char* text) {
    try {
      parse_fault_plan(text);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("in:hal/state:drop=1.5"),
            "GROOVE_FAULTS entry 'in:hal/state:drop=1.5': key 'drop': value '1.5' is not a fraction in [0, 1]");
  EXPECT_EQ(message("in:hal/state:delay=17"),
            "GROOVE_FAULTS entry 'in:hal/state:delay=17': key 'delay': value '17' is not an integer in [0, 16]");
  EXPECT_EQ(message("sideways:hal/state:drop=0.1"),
            "GROOVE_FAULTS entry 'sideways:hal/state:drop=0.1': direction 'sideways' is not 'in' or 'out'");
  EXPECT_NE(message("in:hal/state:lose=0.1").find("unknown key 'lose'"), std::string::npos);
  EXPECT_NE(message("in:hal/state:drop=0.1;in:hal/state:delay=1").find("topic named twice"), std::string::npos);
}

TEST(FaultInjector, DropsTheGivenFractionTheSameWayEveryRun) {
  FaultSpec spec;
  spec.drop = 0.2;
  FaultInjector<msg::HalState> a(spec), b(spec);
  const auto out_a = pass(a, 10000);
  EXPECT_EQ(out_a, pass(b, 10000));  // deterministic
  EXPECT_EQ(a.counts().dropped, 10000U - out_a.size());
  EXPECT_NEAR(static_cast<double>(a.counts().dropped) / 10000.0, 0.2, 0.02);
  for (std::size_t i = 1; i < out_a.size(); ++i) EXPECT_LT(out_a[i - 1], out_a[i]);  // order kept
  spec.seed = 2;
  FaultInjector<msg::HalState> c(spec);
  EXPECT_NE(out_a, pass(c, 10000));  // another seed, other samples lost
}

TEST(FaultInjector, DelayHandsEachSampleOnAfterNNewerOnes) {
  FaultSpec spec;
  spec.delay = 3;
  FaultInjector<msg::HalState> injector(spec);
  const auto out = pass(injector, 10);
  ASSERT_EQ(out.size(), 7U);  // the last 3 are still on their way
  for (std::uint64_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], i);
}

TEST(FaultInjector, ReorderSwapsNeighboursAndLosesNothing) {
  FaultSpec spec;
  spec.reorder = 0.3;
  spec.delay = 1;
  FaultInjector<msg::HalState> injector(spec);
  auto out = pass(injector, 1000);
  const std::size_t in_flight = 1000 - out.size();
  EXPECT_LE(in_flight, 2U);
  std::size_t inversions = 0;
  for (std::size_t i = 1; i < out.size(); ++i) {
    if (out[i] < out[i - 1]) {
      ++inversions;
      EXPECT_EQ(out[i] + 1, out[i - 1]);  // only neighbours swap
    }
  }
  EXPECT_GT(inversions, 150U);
  EXPECT_LE(inversions, injector.counts().reordered);
  std::sort(out.begin(), out.end());
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], i);  // every sample once
}

TEST(FaultInjector, DoesNotAllocate) {
  FaultSpec spec;
  spec.drop = 0.1;
  spec.delay = 4;
  spec.reorder = 0.1;
  spec.nan = 0.1;
  FaultInjector<msg::HalState> injector(spec);
  const msg::HalState sample = state_of_tick(1);
  msg::HalState out;
  testing::AllocationCounter allocations;
  for (int i = 0; i < 1000; ++i) {
    injector.push(sample);
    while (injector.pop(out)) {
    }
  }
  EXPECT_EQ(allocations.count(), 0U);
}

// Every input topic of every component, with a valid sample as its publisher sends it: each
// corruption must make from_msg reject it with the matching status.
template <class Message, class Plain>
void expect_rejected(Message valid, const char* topic) {
  Plain plain{};
  ASSERT_TRUE(from_msg(valid, plain).ok()) << topic;
  const std::pair<Corruption, ConversionStatus> cases[] = {{Corruption::kNaN, ConversionStatus::kNonFinite},
                                                            {Corruption::kInf, ConversionStatus::kNonFinite},
                                                            {Corruption::kOutOfRange, ConversionStatus::kOutOfRange}};
  for (const auto& [kind, status] : cases) {
    Message bad = valid;
    corrupt(bad, kind);
    const ConversionResult result = from_msg(bad, plain);
    EXPECT_FALSE(result.ok()) << topic << " corruption " << static_cast<int>(kind);
    if (!std::is_same_v<Message, msg::ModeRequest>) {
      EXPECT_EQ(result.status, status) << topic;
    }
  }
}

TEST(Corruption, EveryInputTopicRejectsNaNInfAndOutOfRange) {
  {
    JointCommand c;
    c.kp_Nm_rad.setConstant(150.0);
    msg::WbcCommand m;
    to_msg(c, m);
    expect_rejected<msg::WbcCommand, JointCommand>(m, "wbc/command (bridge)");
  }
  {
    msg::HalState m = state_of_tick(3);
    expect_rejected<msg::HalState, HalState>(m, "hal/state (estimator, planner, wbc)");
  }
  {
    BaseState b;
    b.status = EstimatorStatus::kOk;
    msg::EstimatorState m;
    to_msg(b, m);
    expect_rejected<msg::EstimatorState, BaseState>(m, "estimator/state (planner, wbc)");
  }
  {
    PlannerReference r;
    r.mode = PlannerMode::kStand;
    for (auto& n : r.n_W) n = Eigen::Vector3d::UnitZ();
    r.mu.fill(0.5);
    msg::PlannerReference m;
    to_msg(r, m);
    expect_rejected<msg::PlannerReference, PlannerReference>(m, "planner/reference (estimator, wbc)");
  }
  {
    OperatorCommand c;
    c.step_length_m = 0.1;
    msg::OperatorCommand m;
    to_msg(c, m);
    expect_rejected<msg::OperatorCommand, OperatorCommand>(m, "operator/command (planner)");
  }
  {
    msg::ModeRequest m;
    to_msg(ModeRequest::kActivate, m);
    expect_rejected<msg::ModeRequest, ModeRequest>(m, "system/mode (bridge)");
  }
  {
    GroundTruth t;
    msg::GroundTruth m;
    to_msg(t, m);
    expect_rejected<msg::GroundTruth, GroundTruth>(m, "sim/ground_truth (planner, wbc with --state-source ground-truth)");
  }
  {
    Disturbance d;
    std::snprintf(d.body.data(), d.body.size(), "trunk");
    d.duration_s = 0.1;
    msg::Disturbance m;
    to_msg(d, m);
    expect_rejected<msg::Disturbance, Disturbance>(m, "sim/disturbance (bridge)");
  }
}

// A reader stand-in for drain(): hands out queued messages.
struct QueueReader {
  std::deque<msg::HalState> queue;
  bool take(msg::HalState& out) {
    if (queue.empty()) return false;
    out = queue.front();
    queue.pop_front();
    return true;
  }
};

TEST(Corruption, StaleAndInvalidSamplesAreCountedAndNeverReachTheComponent) {
  using namespace std::chrono_literals;
  TickSynchronizer<HalState> sync({0}, 10ms);
  QueueReader reader;
  for (std::uint64_t k = 1000; k < 1010; ++k) reader.queue.push_back(state_of_tick(k));
  reader.queue[3].header().tick(1003 - FaultSpec::kStaleTicks);  // stale (the clock is at 1002)
  corrupt(reader.queue[5], Corruption::kNaN);
  corrupt(reader.queue[7], Corruption::kStaleTick);
  msg::HalState scratch;
  HalState plain;
  RejectCounter rejects("hal/state");
  std::vector<std::uint64_t> delivered;
  drain(reader, scratch, plain, rejects, [&](const HalState& s) {
    const bool stored = sync.offer<0>(s.tick, s);
    if (stored) delivered.push_back(s.tick);
    return stored;
  });
  EXPECT_EQ(rejects.count(), 3U);
  EXPECT_EQ(rejects.stale(), 2U);
  EXPECT_EQ(delivered, (std::vector<std::uint64_t>{1000, 1001, 1002, 1004, 1006, 1008, 1009}));
  EXPECT_TRUE(sync.get<0>().qd_rad_s.allFinite());  // what the component would compute with
}

TEST(TickSynchronizer, ClockAnswersTheNewestTickAndStartsOverAfterReset) {
  using namespace std::chrono_literals;
  TickSynchronizer<int, double> sync({0, 0}, 10ms);
  const auto t0 = std::chrono::steady_clock::time_point{};
  EXPECT_FALSE(sync.pending());
  EXPECT_TRUE(sync.offer<0>(500, 5));
  ASSERT_TRUE(sync.pending());
  EXPECT_EQ(*sync.pending(), 500U);
  sync.answered(500);
  EXPECT_FALSE(sync.pending());
  // hal/state 501 lost: tick 502 is answered with the inputs of 502, never with those of 501.
  EXPECT_TRUE(sync.offer<1>(501, 5.01));
  EXPECT_TRUE(sync.offer<0>(502, 7));
  EXPECT_EQ(*sync.pending(), 502U);
  EXPECT_EQ(sync.poll(502, t0), SyncStatus::kWaiting);
  EXPECT_TRUE(sync.offer<1>(502, 5.02));
  EXPECT_EQ(sync.poll(502, t0), SyncStatus::kReady);
  sync.answered(502);
  // A lagged input (lag 1) after a lost clock tick: the sample of the last answered tick will do.
  TickSynchronizer<int, char> lagged({0, 1}, 10ms);
  lagged.offer<1>(600, 'a');
  lagged.offer<0>(601, 1);
  EXPECT_EQ(lagged.poll(601, t0), SyncStatus::kReady);
  lagged.answered(601);
  lagged.offer<0>(603, 3);  // 602 lost; the schedule of 601 did not come yet
  EXPECT_EQ(lagged.poll(603, t0), SyncStatus::kWaiting);
  lagged.offer<1>(601, 'b');
  EXPECT_EQ(lagged.poll(603, t0), SyncStatus::kReady);
  EXPECT_FALSE(sync.offer<0>(3, 7));  // a restarted bridge's tick is stale until reset()
  sync.reset();
  EXPECT_FALSE(sync.has<0>());
  EXPECT_TRUE(sync.offer<0>(3, 7));
  EXPECT_EQ(*sync.pending(), 3U);
}

}  // namespace
}  // namespace groove::runtime
