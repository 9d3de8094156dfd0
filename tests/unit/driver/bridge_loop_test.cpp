// BridgeLoop without DDS: a MockDriver (or a scripted SimulatedDriver) and a fake BridgeIo on a
// scripted clock. The lockstep gate (waits for the tick's command, filters a stale one, times
// out into the safety layer's watchdog), the mode-request queue, the real-time pacer's overrun
// and re-anchoring, ground truth and disturbances for simulated drivers only, the start-up
// handshake, driver faults, and the allocation-free tick.
#include "groove/driver/bridge_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "groove/driver/mock_driver.hpp"
#include "groove/testing/allocation_counter.hpp"

namespace groove::driver {
namespace {

constexpr double kRateHz = 1000.0;
constexpr std::int64_t kPeriodNs = 1'000'000;
constexpr double kTimeoutS = 0.02;
constexpr std::uint32_t kWatchdogTicks = 5;

// HyQ's URDF limits (shared/reference/hyq/FACTS.md §3.2) with test gains, as in safety_layer_test.
SafetyConfig safety_config() {
  SafetyConfig c;
  c.tau_max_Nm.setConstant(150.0);
  c.qd_max_rad_s.setConstant(12.0);
  for (Leg leg : kLegs) {
    const bool front = is_front(leg);
    c.q_min_rad[joint_index(leg, LegJoint::HAA)] = -1.2217304764;
    c.q_max_rad[joint_index(leg, LegJoint::HAA)] = 0.436332312999;
    c.q_min_rad[joint_index(leg, LegJoint::HFE)] = front ? -0.872664625997 : -1.2217304764;
    c.q_max_rad[joint_index(leg, LegJoint::HFE)] = front ? 1.2217304764 : 0.872664625997;
    c.q_min_rad[joint_index(leg, LegJoint::KFE)] = front ? -2.44346095279 : 0.349065850399;
    c.q_max_rad[joint_index(leg, LegJoint::KFE)] = front ? -0.349065850399 : 2.44346095279;
  }
  c.soft_limit_margin_rad = 0.05;
  c.soft_limit_stiffness_Nm_rad = 400.0;
  c.soft_limit_damping_Nm_s_rad = 4.0;
  c.kp_max_Nm_rad = 1000.0;
  c.kd_max_Nm_s_rad = 40.0;
  c.damping_Nm_s_rad = 8.0;
  c.watchdog_ticks = kWatchdogTicks;
  c.command_window_ticks = 20;
  c.min_commands_in_window = 1;
  c.period_s = 1.0 / kRateHz;
  for (Leg leg : kLegs) {
    const double sign = is_front(leg) ? 1.0 : -1.0;
    c.lowering_fold_rad[joint_index(leg, LegJoint::HAA)] = 0.0;
    c.lowering_fold_rad[joint_index(leg, LegJoint::HFE)] = 0.3 * sign;
    c.lowering_fold_rad[joint_index(leg, LegJoint::KFE)] = -0.6 * sign;
  }
  c.lowering_kp_Nm_rad.setConstant(500.0);
  c.lowering_kd_Nm_s_rad.setConstant(12.0);
  c.lowering_ticks = 100;
  c.reading_margin_rad = 0.1;
  c.activation_blend_ticks = 1;
  return c;
}

BridgeLoopConfig loop_config(ClockMode clock = ClockMode::kLockstep) {
  BridgeLoopConfig c;
  c.rate_hz = kRateHz;
  c.clock = clock;
  c.lockstep_timeout_s = kTimeoutS;
  c.status_rate_hz = 100.0;
  c.safety = safety_config();
  return c;
}

// HyQ standing (FACTS §5.1), at rest, well inside every soft band.
HalState standing() {
  HalState s;
  for (Leg leg : kLegs) {
    const double sign = is_front(leg) ? 1.0 : -1.0;
    s.q_rad[joint_index(leg, LegJoint::HAA)] = -0.2;
    s.q_rad[joint_index(leg, LegJoint::HFE)] = 0.75 * sign;
    s.q_rad[joint_index(leg, LegJoint::KFE)] = -1.5 * sign;
  }
  return s;
}

// A pure torque command answering `tick` whose torque names the tick: 1 + tick / 1000 N m.
JointCommand command_for(std::uint64_t tick) {
  JointCommand c;
  c.tick = tick;
  c.tau_ff_Nm.setConstant(1.0 + 1e-3 * static_cast<double>(tick));
  return c;
}
double tick_of_torque(const TorqueCommand& t) { return std::round((t.tau_Nm[0] - 1.0) * 1e3); }

struct FakeClock final : LoopClock {
  std::int64_t t_ns = 5'000'000'000;
  std::vector<std::int64_t> sleeps;  // the deadlines slept to
  std::int64_t now_ns() override { return t_ns; }
  void sleep_until_ns(std::int64_t target) override {
    sleeps.push_back(target);
    t_ns = std::max(t_ns, target);
  }
};

// The topics, scripted. A command "arrives" when deliver() puts it in the inbox (the transport
// has it: newest_command_tick_received() moves); the controller, if any, answers hal/state when
// the loop waits. A wait nobody answers passes its whole timeout on the clock.
struct FakeIo final : BridgeIo {
  explicit FakeIo(FakeClock& clock) : clock(clock) {
    states.reserve(10000);
    statuses.reserve(10000);
    truths.reserve(10000);
    inbox.reserve(10000);
  }

  FakeClock& clock;
  bool peers = true;
  bool writer_matched = true;
  bool stop = false;
  // The controller: called on every wait_for_command; returns true when it delivered something.
  std::function<bool(FakeIo&)> controller;
  std::int64_t work_ns = 0;  // wall time each publish_state costs (real-time tests)
  std::vector<HalState> states;
  std::vector<std::pair<HalStatus, std::int64_t>> statuses;
  std::vector<std::pair<GroundTruth, std::int64_t>> truths;
  std::vector<JointCommand> inbox;
  std::size_t next_command = 0;
  std::optional<std::uint64_t> newest_received;
  std::vector<ModeRequest> requests;
  std::size_t next_request = 0;
  std::vector<Disturbance> disturbances;
  std::size_t next_disturbance = 0;
  int command_waits = 0, mode_waits = 0, disturbance_takes = 0;
  std::vector<std::string> lines;
  ProcessState process_state = ProcessState::kStarting;

  void deliver(const JointCommand& c) {
    inbox.push_back(c);
    if (!newest_received || c.tick > *newest_received) newest_received = c.tick;
  }
  std::uint64_t newest_state_tick() const { return states.back().tick; }
  bool logged(const std::string& part) const {
    return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(part) != l.npos; });
  }

  bool wait_for_peers(int, std::int64_t) override { return peers; }
  void wait_for_mode_request(std::int64_t timeout_ns) override {
    ++mode_waits;
    clock.t_ns += timeout_ns;
  }
  void publish_state(const HalState& s) override {
    states.push_back(s);
    clock.t_ns += work_ns;
  }
  void publish_truth(const GroundTruth& g, std::int64_t stamp) override { truths.emplace_back(g, stamp); }
  void publish_status(const HalStatus& s, std::int64_t stamp) override { statuses.emplace_back(s, stamp); }
  void heartbeat_state(ProcessState s) override { process_state = s; }
  void heartbeat_tick(std::uint64_t) override {}
  Take take_command(JointCommand& c, CommandReject&) override {
    if (next_command == inbox.size()) return Take::kNone;
    c = inbox[next_command++];
    return Take::kTaken;
  }
  std::optional<std::uint64_t> newest_command_tick_received() const override { return newest_received; }
  std::optional<std::uint64_t> newest_state_tick_sent() const override {
    if (states.empty()) return std::nullopt;
    return states.back().tick;
  }
  bool command_writer_matched() const override { return writer_matched; }
  void wait_for_command(std::int64_t timeout_ns) override {
    ++command_waits;
    if (!controller || !controller(*this)) clock.t_ns += timeout_ns;
  }
  bool take_mode_request(ModeRequestSample& r) override {
    if (next_request == requests.size()) return false;
    r.request = requests[next_request++];
    r.requester = "test";
    r.reason = "unit test";
    return true;
  }
  bool take_disturbance(Disturbance& d) override {
    ++disturbance_takes;
    if (next_disturbance == disturbances.size()) return false;
    d = disturbances[next_disturbance++];
    return true;
  }
  bool stop_requested() const override { return stop; }
  void log(LogLevel, const char* text) override { lines.emplace_back(text); }
};

// A controller that answers the newest hal/state at once.
bool answer_at_once(FakeIo& io) {
  io.deliver(command_for(io.newest_state_tick()));
  return true;
}

struct Rig {
  explicit Rig(BridgeLoopConfig config = loop_config()) : io(clock) {
    driver.push_state(standing());
    EXPECT_EQ(driver.configure({1.0 / kRateHz, ""}), DriverStatus::kOk);
    EXPECT_EQ(driver.activate(), DriverStatus::kOk);
    loop = std::make_unique<BridgeLoop>(config, driver, io, clock);
  }
  void activate_at_start() { io.requests.push_back(ModeRequest::kActivate); }

  FakeClock clock;
  FakeIo io;
  MockDriver driver{20000};
  std::unique_ptr<BridgeLoop> loop;
};

TEST(BridgeLoop, LockstepAdvancesOnlyWhenTheTicksCommandArrives) {
  Rig rig;
  // The controller needs three waits for each tick, and answers the tick before first (a late
  // answer to an older state): neither the older answer nor the passing time end the wait.
  int calls = 0;
  rig.io.controller = [&](FakeIo& io) {
    const std::uint64_t k = io.newest_state_tick();
    ++calls;
    if (calls % 3 == 1 && k > 0) io.deliver(command_for(k - 1));
    if (calls % 3 != 0) {
      io.clock.t_ns += 1'000'000;  // 1 ms of waiting
      EXPECT_EQ(rig.driver.read_count(), k + 1) << "the loop read a new state before tick " << k << " was answered";
      return true;
    }
    io.deliver(command_for(k));
    return true;
  };
  rig.activate_at_start();
  rig.loop->start();
  for (int i = 0; i < 50; ++i) rig.loop->tick();

  EXPECT_EQ(rig.loop->ticks(), 50u);
  EXPECT_EQ(rig.loop->counters().lockstep_timeouts, 0u);
  EXPECT_EQ(rig.io.command_waits, 150);
  ASSERT_EQ(rig.driver.write_count(), 50u);
  for (std::size_t k = 0; k < 50; ++k) {
    EXPECT_EQ(rig.driver.write_log()[k].tick, k);
    EXPECT_EQ(tick_of_torque(rig.driver.write_log()[k]), static_cast<double>(k)) << "tick " << k << " applied another tick's command";
    EXPECT_EQ(rig.io.states[k].tick, k);
    EXPECT_EQ(rig.io.states[k].stamp_ns, static_cast<std::int64_t>(k) * kPeriodNs) << "lockstep stamps are k periods";
  }
  EXPECT_EQ(rig.loop->safety().mode(), HalMode::kActive);
  EXPECT_EQ(rig.io.process_state, ProcessState::kRunning);
}

TEST(BridgeLoop, AStaleCommandTakenAfterANewerOneIsFilteredAndCounted) {
  Rig rig;
  rig.io.controller = [](FakeIo& io) {
    const std::uint64_t k = io.newest_state_tick();
    io.deliver(command_for(k));
    if (k >= 2 && k % 10 == 2) io.deliver(command_for(k - 2));  // reordered: an older one after it
    return true;
  };
  rig.activate_at_start();
  rig.loop->start();
  for (int i = 0; i < 30; ++i) rig.loop->tick();

  EXPECT_EQ(rig.loop->counters().stale_commands, 3u);  // ticks 2, 12, 22
  EXPECT_EQ(rig.loop->counters().command_rejects, 3u);
  EXPECT_TRUE(rig.io.logged("wbc/command tick 0 rejected: stale tick (1 rejected so far, 1 of them stale)"));
  for (std::size_t k = 0; k < 30; ++k) EXPECT_EQ(tick_of_torque(rig.driver.write_log()[k]), static_cast<double>(k));
  EXPECT_EQ(rig.loop->safety().output().status.rejected_commands, 0u) << "the stale ones never reach the safety layer";
}

TEST(BridgeLoop, ALockstepTimeoutPerSilentTickTripsTheWatchdogAsToday) {
  Rig rig;
  bool alive = true;
  rig.io.controller = [&](FakeIo& io) { return alive && answer_at_once(io); };
  rig.activate_at_start();
  rig.loop->start();
  for (int i = 0; i < 20; ++i) rig.loop->tick();
  ASSERT_EQ(rig.loop->safety().mode(), HalMode::kActive);
  alive = false;  // the controller dies after answering tick 19
  const std::int64_t before = rig.clock.t_ns;
  std::uint64_t trip_tick = 0;
  for (int i = 0; i < 20 && rig.loop->safety().mode() == HalMode::kActive; ++i) {
    trip_tick = rig.loop->ticks();
    rig.loop->tick();
  }
  EXPECT_EQ(rig.loop->safety().mode(), HalMode::kDamping);
  EXPECT_EQ(trip_tick, 19u + kWatchdogTicks + 1) << "the watchdog trips one tick after its limit";
  const std::uint64_t silent = trip_tick - 19;
  EXPECT_EQ(rig.loop->counters().lockstep_timeouts, silent);
  EXPECT_EQ(rig.clock.t_ns - before, static_cast<std::int64_t>(silent) * static_cast<std::int64_t>(kTimeoutS * 1e9))
      << "each silent tick waits one lockstep timeout";
  EXPECT_TRUE(rig.io.logged("tick 20: no wbc/command within 0.020 s (1 lockstep timeouts)"));
  EXPECT_TRUE(rig.io.logged("active -> damping: watchdog at tick 25, last command tick 19, limit 5"));
  EXPECT_EQ(rig.loop->safety().output().status.watchdog_trips, 1u);
}

TEST(BridgeLoop, NoMatchedCommandWriterMeansNoWait) {
  Rig rig;
  rig.io.writer_matched = false;
  rig.loop->start();
  for (int i = 0; i < 10; ++i) rig.loop->tick();
  EXPECT_EQ(rig.io.command_waits, 0);
  EXPECT_EQ(rig.loop->counters().lockstep_timeouts, 0u);
  EXPECT_EQ(rig.loop->ticks(), 10u);
}

TEST(BridgeLoop, ModeRequestsAreAppliedInOrderAndTheQueueIsBounded) {
  Rig rig;
  rig.io.controller = answer_at_once;
  rig.loop->start();
  rig.loop->tick();
  EXPECT_EQ(rig.loop->safety().mode(), HalMode::kIdle);
  rig.io.requests = {ModeRequest::kActivate, ModeRequest::kDamping, ModeRequest::kEStop};
  rig.loop->tick();
  EXPECT_EQ(rig.loop->safety().mode(), HalMode::kEStop) << "activate, damping, estop in this order";
  rig.io.requests.insert(rig.io.requests.end(), {ModeRequest::kEStop, ModeRequest::kReset, ModeRequest::kActivate});
  rig.loop->tick();
  EXPECT_EQ(rig.loop->safety().mode(), HalMode::kActive) << "estop, reset, activate in this order";
  EXPECT_TRUE(rig.io.logged("tick 1: activate requested by test (unit test)"));
  EXPECT_TRUE(rig.io.logged("tick 2: reset requested by test (unit test)"));

  // 17 in one tick: the 17th (an estop) is dropped with a warning.
  for (int i = 0; i < 16; ++i) rig.io.requests.push_back(ModeRequest::kActivate);
  rig.io.requests.push_back(ModeRequest::kEStop);
  rig.loop->tick();
  EXPECT_EQ(rig.loop->counters().mode_requests_dropped, 1u);
  EXPECT_EQ(rig.loop->safety().mode(), HalMode::kActive);
  EXPECT_TRUE(rig.io.logged("tick 3: more than 16 system/mode requests, estop dropped"));
}

TEST(BridgeLoop, StartOnActivationHandlesTheActivationAtTickZero) {
  BridgeLoopConfig config = loop_config();
  config.start_wait_s = 1.0;
  config.start_on_activation = true;
  Rig rig(config);
  rig.io.controller = answer_at_once;
  rig.activate_at_start();
  rig.loop->start();
  EXPECT_TRUE(rig.io.logged("lockstep: controller and 1 hal/state reader(s) matched"));
  EXPECT_TRUE(rig.io.logged("lockstep: activation received, starting at tick 0"));
  EXPECT_EQ(rig.io.mode_waits, 1);
  rig.loop->tick();
  EXPECT_EQ(rig.loop->safety().mode(), HalMode::kActive) << "the activation taken before tick 0 applies at tick 0";
  EXPECT_TRUE(rig.io.logged("tick 0: activate requested by test (unit test)"));
}

TEST(BridgeLoop, WithoutPeersOrActivationTheStartGivesUpAfterTheWait) {
  BridgeLoopConfig config = loop_config();
  config.start_wait_s = 0.5;
  config.start_on_activation = true;
  Rig rig(config);
  rig.io.peers = false;
  rig.loop->start();
  EXPECT_TRUE(rig.io.logged("lockstep: no controller and 1 hal/state reader(s) within 0.5 s: running on without"));
  EXPECT_TRUE(rig.io.logged("lockstep: no activation within 0.5 s: starting in damping"));
  EXPECT_EQ(rig.io.mode_waits, 10) << "50 ms waits for 0.5 s";
}

TEST(BridgeLoop, ARealTimeOverrunReAnchorsInsteadOfBursting) {
  Rig rig(loop_config(ClockMode::kRealtime));
  rig.io.controller = answer_at_once;
  rig.io.work_ns = 200'000;
  rig.loop->start();
  const std::int64_t t0 = rig.clock.t_ns;
  std::vector<std::int64_t> starts;
  for (int i = 0; i < 10; ++i) {
    // Tick 3's work takes 3.5 periods.
    rig.io.work_ns = i == 3 ? 3'500'000 : 200'000;
    rig.io.inbox.clear();
    rig.io.next_command = 0;
    rig.io.deliver(command_for(rig.loop->ticks()));
    starts.push_back(rig.clock.t_ns);
    rig.loop->tick();
  }
  EXPECT_EQ(rig.loop->reporter().overruns(), 1u) << "one overrun, not a burst of late ticks after it";
  EXPECT_EQ(rig.io.command_waits, 0) << "real time takes the freshest command without waiting";
  for (int k = 0; k <= 3; ++k) EXPECT_EQ(starts[static_cast<std::size_t>(k)], t0 + k * kPeriodNs) << k;
  const std::int64_t end3 = t0 + 3 * kPeriodNs + 3'500'000;
  EXPECT_EQ(starts[4], end3) << "the tick after the overrun starts at once";
  for (int k = 5; k < 10; ++k) {
    EXPECT_EQ(starts[static_cast<std::size_t>(k)], end3 + (k - 4) * kPeriodNs) << "re-anchored at the overrun's end";
  }
  for (std::size_t k = 0; k < 10; ++k) EXPECT_EQ(rig.io.states[k].stamp_ns, starts[k]) << "real-time stamps: the clock";
  rig.loop->finish();
  EXPECT_EQ(rig.io.statuses.back().first.overruns, 1u);
}

// A simulated driver with scripted ground truth, recording the disturbances it is given.
class ScriptedSimDriver final : public SimulatedDriver {
 public:
  const GroundTruth& ground_truth() const noexcept override { return truth_; }
  double time_s() const noexcept override { return static_cast<double>(ticks_) * 1e-3; }
  DisturbanceStatus insert(const Disturbance& d, double start_s) noexcept override {
    if (d.body[0] == '\0') return DisturbanceStatus::kUnknownBody;
    inserted.emplace_back(d, start_s);
    return DisturbanceStatus::kOk;
  }
  std::vector<std::pair<Disturbance, double>> inserted;

 private:
  DriverStatus on_configure(const DriverConfig&) override { return DriverStatus::kOk; }
  DriverStatus on_activate() override { return DriverStatus::kOk; }
  DriverStatus on_deactivate() override { return DriverStatus::kOk; }
  DriverStatus on_read(HalState& state) noexcept override {
    state = standing();
    truth_.p_WB = Eigen::Vector3d(static_cast<double>(ticks_), 0.0, 0.6);
    return DriverStatus::kOk;
  }
  DriverStatus on_write(const TorqueCommand&) noexcept override {
    ++ticks_;
    return DriverStatus::kOk;
  }
  GroundTruth truth_;
  std::uint64_t ticks_ = 0;
};

Disturbance push_on(const char* body) {
  Disturbance d;
  std::snprintf(d.body.data(), d.body.size(), "%s", body);
  d.force_W = Eigen::Vector3d(0.0, 100.0, 0.0);
  d.duration_s = 0.1;
  return d;
}

TEST(BridgeLoop, GroundTruthAndDisturbancesReachASimulatedDriver) {
  ScriptedSimDriver sim;
  ASSERT_EQ(sim.configure({1e-3, ""}), DriverStatus::kOk);
  ASSERT_EQ(sim.activate(), DriverStatus::kOk);
  FakeClock clock;
  FakeIo io(clock);
  io.controller = answer_at_once;
  BridgeLoop loop(loop_config(), sim, io, clock);
  EXPECT_EQ(loop.simulated(), &sim);
  loop.start();
  for (int i = 0; i < 5; ++i) loop.tick();
  io.disturbances = {push_on("trunk"), push_on("")};
  for (int i = 0; i < 5; ++i) loop.tick();

  ASSERT_EQ(io.truths.size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) {
    EXPECT_EQ(io.truths[k].first.tick, k);
    EXPECT_EQ(io.truths[k].first.p_WB.x(), static_cast<double>(k));
    EXPECT_EQ(io.truths[k].second, io.states[k].stamp_ns) << "ground truth carries hal/state's stamp";
  }
  ASSERT_EQ(sim.inserted.size(), 1u);
  EXPECT_STREQ(sim.inserted[0].first.body.data(), "trunk");
  EXPECT_DOUBLE_EQ(sim.inserted[0].second, 5e-3) << "from the tick it was taken on";
  EXPECT_EQ(loop.counters().disturbances_applied, 1u);
  EXPECT_EQ(loop.counters().disturbances_refused, 1u);
  EXPECT_TRUE(io.logged("tick 5: disturbance on trunk for 0.100 s"));
  EXPECT_TRUE(io.logged("sim/disturbance on '' refused: no link of that name"));
  loop.finish();
  EXPECT_TRUE(io.logged("stopping after 10 ticks (0.010 s simulated"));
}

TEST(BridgeLoop, APlainDriverGetsNeitherGroundTruthNorDisturbances) {
  Rig rig;
  rig.io.controller = answer_at_once;
  rig.io.disturbances = {push_on("trunk")};
  EXPECT_EQ(rig.loop->simulated(), nullptr);
  rig.loop->start();
  for (int i = 0; i < 10; ++i) rig.loop->tick();
  EXPECT_TRUE(rig.io.truths.empty());
  EXPECT_EQ(rig.io.disturbance_takes, 0) << "sim/disturbance is not even taken";
  EXPECT_EQ(rig.io.next_disturbance, 0u);
  rig.loop->finish();
  EXPECT_TRUE(rig.io.logged("stopping after 10 ticks (0.010 s simulated")) << "robot time from the writes";
}

TEST(BridgeLoop, StatusAtItsRateAndOnceAtTheEnd) {
  Rig rig;
  rig.io.controller = answer_at_once;
  rig.loop->start();
  for (int i = 0; i < 25; ++i) rig.loop->tick();
  ASSERT_EQ(rig.io.statuses.size(), 3u);  // ticks 0, 10, 20 at 100 Hz of 1 kHz
  EXPECT_EQ(rig.io.statuses[1].first.tick, 10u);
  EXPECT_EQ(rig.io.statuses[1].second, 10 * kPeriodNs);
  rig.loop->finish();
  ASSERT_EQ(rig.io.statuses.size(), 4u);
  EXPECT_EQ(rig.io.statuses.back().first.tick, 24u);
  EXPECT_EQ(rig.io.statuses.back().second, 20 * kPeriodNs) << "the last periodic status's stamp, as before";
  EXPECT_EQ(rig.io.process_state, ProcessState::kStopping);
}

TEST(BridgeLoop, ADriverFailureIsAFaultAndLogged) {
  Rig rig;
  rig.io.controller = answer_at_once;
  rig.activate_at_start();
  rig.loop->start();
  for (int i = 0; i < 3; ++i) rig.loop->tick();
  rig.driver.fail_next_write(DriverStatus::kCommunicationError, "link lost");
  rig.loop->tick();
  EXPECT_EQ(rig.loop->counters().driver_failures, 1u);
  EXPECT_TRUE(rig.io.logged("driver: link lost"));
  rig.loop->tick();  // the driver is in kError: the read fails too
  EXPECT_EQ(rig.loop->safety().mode(), HalMode::kFault);
  EXPECT_EQ(rig.io.process_state, ProcessState::kFault);
}

TEST(BridgeLoop, RunStopsAfterTheDuration) {
  BridgeLoopConfig config = loop_config();
  config.duration_s = 0.05;
  Rig rig(config);
  rig.io.controller = answer_at_once;
  EXPECT_EQ(rig.loop->run(), 50u);
  EXPECT_TRUE(rig.io.logged("running for a fixed duration"));
  EXPECT_TRUE(rig.io.logged("stopping after 50 ticks"));
}

TEST(BridgeLoop, RejectsABadConfigNamingTheField) {
  MockDriver driver;
  FakeClock clock;
  FakeIo io(clock);
  BridgeLoopConfig config = loop_config();
  config.lockstep_timeout_s = 0.0;
  try {
    BridgeLoop loop(config, driver, io, clock);
    FAIL() << "a zero lockstep timeout must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("BridgeLoopConfig.lockstep_timeout_s"), std::string::npos) << e.what();
  }
}

TEST(BridgeLoop, TicksDoNotAllocate) {
  Rig rig;
  rig.io.controller = answer_at_once;
  rig.activate_at_start();
  rig.loop->start();
  for (int i = 0; i < 10; ++i) rig.loop->tick();  // warm-up
  testing::AllocationCounter allocations;
  for (int i = 0; i < 1000; ++i) rig.loop->tick();
  EXPECT_EQ(allocations.count(), 0u);
  EXPECT_EQ(rig.loop->safety().mode(), HalMode::kActive);
}

}  // namespace
}  // namespace groove::driver
