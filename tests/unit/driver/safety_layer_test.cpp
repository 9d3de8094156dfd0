// SafetyLayer: every mode transition, command validation, torque resolution and clamping, the
// watchdog to the tick, soft limits, the controlled lowering and its fallbacks, the activation
// blend, and the allocation-free tick.
#include "groove/driver/safety_layer.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "groove/driver/mock_driver.hpp"
#include "groove/testing/allocation_counter.hpp"

namespace groove::driver {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kWatchdogTicks = 5;
// The command rate: at least 5 accepted commands in any 20 ticks of kActive, so that one command
// every kWatchdogTicks ticks (4 in 20) is too few although never too old.
constexpr std::uint32_t kCommandWindowTicks = 20;
constexpr std::uint32_t kMinCommandsInWindow = 5;
constexpr double kDamping = 8.0;
constexpr double kMargin = 0.05;
constexpr double kSoftK = 400.0;
constexpr double kSoftD = 4.0;
constexpr double kPeriod = 0.001;
constexpr std::uint32_t kLoweringTicks = 100;
constexpr double kReadingMargin = 0.1;

// HyQ's URDF limits (shared/reference/hyq/FACTS.md §3.2) with test gains.
SafetyConfig hyq_config() {
  SafetyConfig c;
  c.tau_max_Nm.setConstant(150.0);
  c.qd_max_rad_s.setConstant(12.0);
  for (Leg leg : kLegs) {
    const bool front = is_front(leg);
    const int haa = joint_index(leg, LegJoint::HAA);
    const int hfe = joint_index(leg, LegJoint::HFE);
    const int kfe = joint_index(leg, LegJoint::KFE);
    c.q_min_rad[haa] = -1.2217304764;
    c.q_max_rad[haa] = 0.436332312999;
    c.q_min_rad[hfe] = front ? -0.872664625997 : -1.2217304764;
    c.q_max_rad[hfe] = front ? 1.2217304764 : 0.872664625997;
    c.q_min_rad[kfe] = front ? -2.44346095279 : 0.349065850399;
    c.q_max_rad[kfe] = front ? -0.349065850399 : 2.44346095279;
  }
  c.soft_limit_margin_rad = kMargin;
  c.soft_limit_stiffness_Nm_rad = kSoftK;
  c.soft_limit_damping_Nm_s_rad = kSoftD;
  c.kp_max_Nm_rad = 1000.0;
  c.kd_max_Nm_s_rad = 40.0;
  c.damping_Nm_s_rad = kDamping;
  c.watchdog_ticks = kWatchdogTicks;
  c.command_window_ticks = kCommandWindowTicks;
  c.min_commands_in_window = kMinCommandsInWindow;
  c.period_s = kPeriod;
  // The fold of hal/hyq/safety.yaml (knees flexed by 0.6 rad, hips by half of that the other way),
  // with a small HAA fold and gains different per joint, so that a mixed-up index shows.
  for (Leg leg : kLegs) {
    const double sign = is_front(leg) ? 1.0 : -1.0;
    c.lowering_fold_rad[joint_index(leg, LegJoint::HAA)] = -0.02;
    c.lowering_fold_rad[joint_index(leg, LegJoint::HFE)] = 0.3 * sign;
    c.lowering_fold_rad[joint_index(leg, LegJoint::KFE)] = -0.6 * sign;
  }
  for (int j = 0; j < kNumJoints; ++j) {
    c.lowering_kp_Nm_rad[j] = 500.0 + 10.0 * j;
    c.lowering_kd_Nm_s_rad[j] = 12.0 + 0.5 * j;
  }
  c.lowering_ticks = kLoweringTicks;
  c.reading_margin_rad = kReadingMargin;
  c.activation_blend_ticks = 1;  // the command at once; the blend has its own tests
  return c;
}

// HyQ's standing pose (FACTS §5.1), well inside every soft band, with a non-zero velocity.
HalState standing(std::uint64_t tick) {
  HalState s;
  s.tick = tick;
  for (Leg leg : kLegs) {
    const double sign = is_front(leg) ? 1.0 : -1.0;
    s.q_rad[joint_index(leg, LegJoint::HAA)] = -0.2;
    s.q_rad[joint_index(leg, LegJoint::HFE)] = 0.75 * sign;
    s.q_rad[joint_index(leg, LegJoint::KFE)] = -1.5 * sign;
  }
  for (int j = 0; j < kNumJoints; ++j) s.qd_rad_s[j] = 0.1 * (j - 5);
  return s;
}

// A PD command around the standing pose answering `tick`.
JointCommand pd_command(std::uint64_t tick) {
  JointCommand c;
  c.tick = tick;
  const HalState ref = standing(tick);
  for (int j = 0; j < kNumJoints; ++j) {
    c.tau_ff_Nm[j] = 2.0 * j - 10.0;
    c.q_des_rad[j] = ref.q_rad[j] + 0.01 * (j % 3 - 1);
    c.qd_des_rad_s[j] = 0.05 * j;
    c.kp_Nm_rad[j] = 300.0 + j;
    c.kd_Nm_s_rad[j] = 5.0 + 0.1 * j;
  }
  return c;
}

// Joint by joint, independently of the Eigen expression in the implementation.
JointVector expected_pd_torque(const JointCommand& c, const HalState& s) {
  JointVector tau;
  for (int j = 0; j < kNumJoints; ++j) {
    tau[j] = c.tau_ff_Nm[j] + c.kp_Nm_rad[j] * (c.q_des_rad[j] - s.q_rad[j]) +
             c.kd_Nm_s_rad[j] * (c.qd_des_rad_s[j] - s.qd_rad_s[j]);
  }
  return tau;
}

JointVector damping_torque(const HalState& s) { return -kDamping * s.qd_rad_s; }

// The lowering's target of a joint that starts at q0: the fold, kept out of the soft bands.
double lowered_target(int joint, double q0) {
  const SafetyConfig c = hyq_config();
  return std::clamp(q0 + c.lowering_fold_rad[joint], c.q_min_rad[joint] + kMargin, c.q_max_rad[joint] - kMargin);
}

// The lowering's law joint by joint (header comment), for a state outside every soft band: k0,
// q0 and tau0 are the tick it started, the joints then and the torque written the tick before.
JointVector expected_lowering_torque(std::uint64_t k0, const JointVector& q0, const JointVector& tau0,
                                     const HalState& s) {
  const SafetyConfig c = hyq_config();
  const double progress = static_cast<double>(s.tick - k0) / c.lowering_ticks;
  JointVector tau;
  for (int j = 0; j < kNumJoints; ++j) {
    const double kp = c.lowering_kp_Nm_rad[j];
    const double kd = c.lowering_kd_Nm_s_rad[j];
    const double target = lowered_target(j, q0[j]);
    if (progress < 1.0) {
      const double q_ref = q0[j] + (target - q0[j]) * progress;
      const double qd_ref = (target - q0[j]) / (c.lowering_ticks * c.period_s);
      tau[j] = tau0[j] + kp * (q_ref - s.q_rad[j]) + kd * (qd_ref - s.qd_rad_s[j]);
    } else {
      tau[j] = tau0[j] + kp * (target - s.q_rad[j]) - kd * s.qd_rad_s[j];
    }
  }
  return tau;
}

// Drives the layer tick by tick like the bridge does.
class SafetyLayerTest : public ::testing::Test {
 protected:
  const SafetyOutput& tick(std::uint64_t k, const JointCommand* cmd = nullptr,
                           std::initializer_list<ModeRequest> requests = {},
                           bool driver_fault = false) {
    state_ = standing(k);
    requests_.assign(requests.begin(), requests.end());
    return layer_.step(state_, SafetyInputs{.command = cmd,
                                            .mode_requests = requests_,
                                            .driver_fault = driver_fault});
  }
  const SafetyOutput& tick_state(const HalState& s, const JointCommand* cmd = nullptr,
                                 std::initializer_list<ModeRequest> requests = {}) {
    state_ = s;
    requests_.assign(requests.begin(), requests.end());
    return layer_.step(state_, SafetyInputs{.command = cmd, .mode_requests = requests_});
  }
  // Activates at tick k with a fresh command for k.
  void activate_at(std::uint64_t k) {
    const JointCommand cmd = pd_command(k);
    ASSERT_EQ(tick(k, &cmd, {ModeRequest::kActivate}).status.mode, HalMode::kActive);
  }

  SafetyLayer layer_{hyq_config()};
  HalState state_;
  std::vector<ModeRequest> requests_ = std::vector<ModeRequest>(8);
};

void expect_torque(const SafetyOutput& out, const JointVector& expected) {
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR(out.torque.tau_Nm[j], expected[j], 1e-12) << "joint " << j;
  }
}

// ---------------------------------------------------------------------------------------------
// Configuration

TEST(SafetyConfig, DefaultIsRejectedNamingTheFirstUnsetField) {
  try {
    SafetyConfig{}.validate();
    FAIL() << "a default SafetyConfig must not validate";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tau_max_Nm[0]"), std::string::npos) << e.what();
  }
}

TEST(SafetyConfig, RejectsEachBadFieldByName) {
  const auto expect_rejected = [](SafetyConfig c, const std::string& field) {
    try {
      c.validate();
      FAIL() << field << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  EXPECT_NO_THROW(hyq_config().validate());
  SafetyConfig c = hyq_config();
  c.tau_max_Nm[7] = -1.0;
  expect_rejected(c, "tau_max_Nm[7]");
  c = hyq_config();
  c.q_max_rad[4] = c.q_min_rad[4];
  expect_rejected(c, "q_max_rad[4]");
  c = hyq_config();
  c.soft_limit_margin_rad = 0.9;  // more than half of HAA's 1.66 rad range
  expect_rejected(c, "soft_limit_margin_rad[0]");
  c = hyq_config();
  c.damping_Nm_s_rad = 0.0;
  expect_rejected(c, "damping_Nm_s_rad");
  c = hyq_config();
  c.kd_max_Nm_s_rad = kInf;
  expect_rejected(c, "kd_max_Nm_s_rad");
  c = hyq_config();
  c.watchdog_ticks = 0;
  expect_rejected(c, "watchdog_ticks");
  c = hyq_config();
  c.command_window_ticks = SafetyConfig::kMaxCommandWindowTicks + 1;
  expect_rejected(c, "command_window_ticks");
  c = hyq_config();
  c.min_commands_in_window = kCommandWindowTicks + 1;
  expect_rejected(c, "min_commands_in_window");
  c = hyq_config();
  c.min_commands_in_window = 0;
  expect_rejected(c, "min_commands_in_window");
  c = hyq_config();
  c.period_s = 0.0;
  expect_rejected(c, "period_s");
  c = hyq_config();
  c.lowering_ticks = 0;
  expect_rejected(c, "lowering_ticks");
  c = hyq_config();
  c.reading_margin_rad = -0.1;
  expect_rejected(c, "reading_margin_rad");
  c = hyq_config();
  c.activation_blend_ticks = 0;
  expect_rejected(c, "activation_blend_ticks");
  c = hyq_config();
  c.lowering_kp_Nm_rad[5] = 0.0;
  expect_rejected(c, "lowering_kp_Nm_rad[5] (RF KFE)");
  c = hyq_config();
  c.lowering_kp_Nm_rad[3] = c.kp_max_Nm_rad + 1.0;
  expect_rejected(c, "lowering_kp_Nm_rad[3] (RF HAA)");
  c = hyq_config();
  c.lowering_kd_Nm_s_rad[10] = c.kd_max_Nm_s_rad * 2.0;
  expect_rejected(c, "lowering_kd_Nm_s_rad[10] (RH HFE)");
  c = hyq_config();
  c.lowering_fold_rad[2] = kNaN;
  expect_rejected(c, "lowering_fold_rad[2] (LF KFE)");
  c = hyq_config();
  c.lowering_fold_rad[8] = 2.5;  // the LH knee's range is 2.09 rad
  expect_rejected(c, "lowering_fold_rad[8] (LH KFE)");
  EXPECT_THROW(SafetyLayer{SafetyConfig{}}, std::invalid_argument);
}

TEST(SafetyConfig, TicksFromSeconds) {
  EXPECT_EQ(ticks_for("watchdog", 0.005, 0.001), 5u);
  EXPECT_EQ(ticks_for("watchdog", 0.0049, 0.001), 5u);
  EXPECT_EQ(ticks_for("watchdog", 0.02, 1.0 / 800.0), 16u);
  EXPECT_EQ(ticks_for("lowering", 1.5, 0.001), 1500u);
  EXPECT_THROW(ticks_for("watchdog", 0.01, 0.0), std::invalid_argument);
  EXPECT_THROW(ticks_for("watchdog", kNaN, 0.001), std::invalid_argument);
  try {
    ticks_for("safety.activation_blend_s", 0.0004, 0.001);
    FAIL() << "less than one tick must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("safety.activation_blend_s 0.000400 s"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// Modes

TEST_F(SafetyLayerTest, StartsIdleAndDamps) {
  EXPECT_EQ(layer_.mode(), HalMode::kIdle);
  const SafetyOutput& out = tick(0);
  EXPECT_EQ(out.status.mode, HalMode::kIdle);
  EXPECT_FALSE(out.command_applied);
  expect_torque(out, damping_torque(state_));
  EXPECT_EQ(out.torque.tick, 0u);
  EXPECT_EQ(out.status.tick, 0u);
}

TEST_F(SafetyLayerTest, IdleIgnoresAValidCommandThatActivationThenApplies) {
  const JointCommand cmd = pd_command(10);
  const SafetyOutput& idle = tick(10, &cmd);
  EXPECT_EQ(idle.status.mode, HalMode::kIdle);
  EXPECT_FALSE(idle.command_applied);
  expect_torque(idle, damping_torque(state_));
  EXPECT_EQ(idle.status.rejected_commands, 0u);

  const SafetyOutput& active = tick(11, nullptr, {ModeRequest::kActivate});
  EXPECT_EQ(active.status.mode, HalMode::kActive);
  EXPECT_TRUE(active.command_applied) << "the command for tick 10 is 1 tick old: still fresh";
  expect_torque(active, expected_pd_torque(cmd, state_));
}

TEST_F(SafetyLayerTest, ActiveWithoutACommandYetDamps) {
  const SafetyOutput& out = tick(3, nullptr, {ModeRequest::kActivate});
  EXPECT_EQ(out.status.mode, HalMode::kActive);
  EXPECT_FALSE(out.command_applied);
  expect_torque(out, damping_torque(state_));
}

TEST_F(SafetyLayerTest, ActiveResolvesTheJointPdLaw) {
  activate_at(20);
  for (std::uint64_t k = 21; k < 30; ++k) {
    const JointCommand cmd = pd_command(k - 1);  // answers the previous state, as in lockstep
    const SafetyOutput& out = tick(k, &cmd);
    ASSERT_TRUE(out.command_applied);
    EXPECT_FALSE(out.clamped.any());
    expect_torque(out, expected_pd_torque(cmd, state_));
  }
  EXPECT_EQ(layer_.output().status.clamped_commands, 0u);
}

TEST_F(SafetyLayerTest, DampingRequestLatchesUntilActivate) {
  activate_at(0);
  const JointVector held = layer_.output().torque.tau_Nm;
  const JointCommand cmd1 = pd_command(1);
  EXPECT_EQ(tick(1, &cmd1, {ModeRequest::kDamping}).status.mode, HalMode::kDamping);
  EXPECT_EQ(layer_.output().safe_torque, SafeTorque::kLowering);
  const JointVector q0 = state_.q_rad;
  expect_torque(layer_.output(), expected_lowering_torque(1, q0, held, state_));
  const JointCommand cmd2 = pd_command(2);
  EXPECT_FALSE(tick(2, &cmd2).command_applied) << "fresh commands do not leave damping";
  expect_torque(layer_.output(), expected_lowering_torque(1, q0, held, state_));
  EXPECT_EQ(layer_.mode(), HalMode::kDamping);
  const SafetyOutput& out = tick(3, nullptr, {ModeRequest::kActivate});
  EXPECT_EQ(out.status.mode, HalMode::kActive);
  EXPECT_TRUE(out.command_applied);
  expect_torque(out, expected_pd_torque(cmd2, state_));
  EXPECT_EQ(out.status.watchdog_trips, 0u);
}

TEST_F(SafetyLayerTest, EStopLatchesUntilResetAndHasZeroStiffness) {
  activate_at(0);
  EXPECT_EQ(tick(1, nullptr, {ModeRequest::kEStop}).status.mode, HalMode::kEStop);
  expect_torque(layer_.output(), damping_torque(state_));
  for (const ModeRequest r : {ModeRequest::kActivate, ModeRequest::kDamping}) {
    const JointCommand cmd = pd_command(2);
    EXPECT_EQ(tick(2, &cmd, {r}).status.mode, HalMode::kEStop);
    EXPECT_FALSE(layer_.output().command_applied);
  }
  // A joint deep in its soft band gets no restoring torque in e-stop: pure damping.
  HalState s = standing(3);
  s.q_rad[2] = hyq_config().q_max_rad[2] - 0.01;
  expect_torque(tick_state(s), damping_torque(s));
  EXPECT_FALSE(layer_.output().in_soft_band.any());
  EXPECT_EQ(tick(4, nullptr, {ModeRequest::kReset}).status.mode, HalMode::kIdle);
  EXPECT_EQ(tick(5, nullptr, {ModeRequest::kActivate}).status.mode, HalMode::kActive);
}

TEST_F(SafetyLayerTest, ResetFromEveryModeGoesIdle) {
  activate_at(0);
  EXPECT_EQ(tick(1, nullptr, {ModeRequest::kReset}).status.mode, HalMode::kIdle);
  EXPECT_EQ(tick(2, nullptr, {ModeRequest::kDamping}).status.mode, HalMode::kDamping);
  EXPECT_EQ(tick(3, nullptr, {ModeRequest::kReset}).status.mode, HalMode::kIdle);
  EXPECT_EQ(tick(4, nullptr, {ModeRequest::kReset}).status.mode, HalMode::kIdle);
}

TEST_F(SafetyLayerTest, RequestsOfOneTickApplyInOrder) {
  EXPECT_EQ(tick(0, nullptr, {ModeRequest::kEStop, ModeRequest::kReset, ModeRequest::kActivate})
                .status.mode,
            HalMode::kActive);
  EXPECT_EQ(tick(1, nullptr, {ModeRequest::kActivate, ModeRequest::kEStop}).status.mode,
            HalMode::kEStop);
}

TEST_F(SafetyLayerTest, DriverFaultGivesZeroTorqueLatchedUntilAHealthyReset) {
  activate_at(0);
  const SafetyOutput& out = tick(1, nullptr, {}, /*driver_fault=*/true);
  EXPECT_EQ(out.status.mode, HalMode::kFault);
  EXPECT_TRUE(out.torque.tau_Nm.isZero(0.0));
  EXPECT_EQ(tick(2, nullptr, {ModeRequest::kActivate}).status.mode, HalMode::kFault);
  EXPECT_EQ(tick(3, nullptr, {ModeRequest::kEStop}).status.mode, HalMode::kFault);
  EXPECT_EQ(tick(4, nullptr, {ModeRequest::kReset}, /*driver_fault=*/true).status.mode,
            HalMode::kFault) << "the cause persists";
  EXPECT_EQ(tick(5, nullptr, {ModeRequest::kReset}).status.mode, HalMode::kIdle);
}

TEST_F(SafetyLayerTest, NonFiniteStateIsAFault) {
  activate_at(0);
  HalState s = standing(1);
  s.qd_rad_s[9] = kNaN;
  const SafetyOutput& out = tick_state(s);
  EXPECT_EQ(out.status.mode, HalMode::kFault);
  EXPECT_TRUE(out.torque.tau_Nm.allFinite());
  EXPECT_TRUE(out.torque.tau_Nm.isZero(0.0));
}

TEST_F(SafetyLayerTest, StateTickGoingBackwardsIsAFault) {
  activate_at(10);
  EXPECT_EQ(tick(9).status.mode, HalMode::kFault);
}

// ---------------------------------------------------------------------------------------------
// Command validation

TEST_F(SafetyLayerTest, NonFiniteCommandsAreRejectedCountedAndTheLastGoodOneKept) {
  activate_at(0);
  const JointCommand good = pd_command(0);
  int expected_rejections = 0;
  for (int field = 0; field < 5; ++field) {
    JointCommand bad = pd_command(1);
    const double value = field % 2 == 0 ? kNaN : -kInf;
    JointVector* fields[] = {&bad.tau_ff_Nm, &bad.q_des_rad, &bad.qd_des_rad_s, &bad.kp_Nm_rad,
                             &bad.kd_Nm_s_rad};
    (*fields[field])[field + 3] = value;
    const SafetyOutput& out = tick(1, &bad);
    ++expected_rejections;
    EXPECT_EQ(out.status.rejected_commands, static_cast<std::uint32_t>(expected_rejections));
    EXPECT_EQ(out.last_rejection, RejectReason::kNonFinite);
    EXPECT_EQ(out.status.mode, HalMode::kActive);
    ASSERT_TRUE(out.command_applied);
    EXPECT_TRUE(out.torque.tau_Nm.allFinite());
    expect_torque(out, expected_pd_torque(good, state_));
  }
}

TEST_F(SafetyLayerTest, OutOfRangeGainsAndTargetsAreRejected) {
  activate_at(0);
  const SafetyConfig cfg = hyq_config();
  struct Case {
    const char* what;
    void (*mutate)(JointCommand&, const SafetyConfig&);
    RejectReason reason;
  };
  const Case cases[] = {
      {"negative kp", [](JointCommand& c, const SafetyConfig&) { c.kp_Nm_rad[1] = -1.0; },
       RejectReason::kGainOutOfRange},
      {"kp above max",
       [](JointCommand& c, const SafetyConfig& k) { c.kp_Nm_rad[4] = k.kp_max_Nm_rad * 1.01; },
       RejectReason::kGainOutOfRange},
      {"negative kd", [](JointCommand& c, const SafetyConfig&) { c.kd_Nm_s_rad[0] = -0.1; },
       RejectReason::kGainOutOfRange},
      {"kd above max",
       [](JointCommand& c, const SafetyConfig& k) { c.kd_Nm_s_rad[11] = k.kd_max_Nm_s_rad + 1.0; },
       RejectReason::kGainOutOfRange},
      {"q_des above the hard limit",
       [](JointCommand& c, const SafetyConfig& k) { c.q_des_rad[2] = k.q_max_rad[2] + 1e-3; },
       RejectReason::kTargetOutOfRange},
      {"q_des below the hard limit",
       [](JointCommand& c, const SafetyConfig& k) { c.q_des_rad[6] = k.q_min_rad[6] - 1e-3; },
       RejectReason::kTargetOutOfRange},
      {"qd_des too fast",
       [](JointCommand& c, const SafetyConfig& k) { c.qd_des_rad_s[7] = -k.qd_max_rad_s[7] - 0.1; },
       RejectReason::kTargetOutOfRange},
  };
  std::uint32_t rejections = 0;
  for (const Case& c : cases) {
    JointCommand cmd = pd_command(1);
    c.mutate(cmd, cfg);
    const SafetyOutput& out = tick(1, &cmd);
    EXPECT_EQ(out.status.rejected_commands, ++rejections) << c.what;
    EXPECT_EQ(out.last_rejection, c.reason) << c.what;
  }
  // Targets of joints whose gain is zero are unused, so they are not checked.
  JointCommand torque_only = pd_command(1);
  torque_only.kp_Nm_rad[2] = 0.0;
  torque_only.q_des_rad[2] = 100.0;
  torque_only.kd_Nm_s_rad[7] = 0.0;
  torque_only.qd_des_rad_s[7] = -100.0;
  const SafetyOutput& out = tick(1, &torque_only);
  EXPECT_EQ(out.status.rejected_commands, rejections);
  expect_torque(out, expected_pd_torque(torque_only, state_));
}

TEST_F(SafetyLayerTest, CommandTicksAreChecked) {
  activate_at(10);
  const JointCommand future = pd_command(12);
  EXPECT_EQ(tick(11, &future).last_rejection, RejectReason::kFutureTick);
  const JointCommand newest = pd_command(11);
  EXPECT_TRUE(tick(11, &newest).command_applied);
  EXPECT_EQ(layer_.output().status.rejected_commands, 1u);
  const JointCommand older = pd_command(10);
  EXPECT_EQ(tick(12, &older).last_rejection, RejectReason::kOutOfOrder);
  JointCommand same_tick = pd_command(11);
  same_tick.tau_ff_Nm.setConstant(1.0);
  const SafetyOutput& replaced = tick(12, &same_tick);
  EXPECT_EQ(replaced.status.rejected_commands, 2u) << "a second command for the same tick replaces";
  expect_torque(replaced, expected_pd_torque(same_tick, state_));
}

TEST_F(SafetyLayerTest, ACommandOlderThanTheWatchdogIsRejectedOnArrival) {
  const JointCommand cmd = pd_command(100);
  EXPECT_EQ(tick(100 + kWatchdogTicks, &cmd).status.rejected_commands, 0u);
  const JointCommand old = pd_command(101);
  EXPECT_EQ(tick(102 + kWatchdogTicks, &old).last_rejection, RejectReason::kTooOld);
}

// ---------------------------------------------------------------------------------------------
// Clamping

TEST_F(SafetyLayerTest, TorquesAreClampedToTheirLimitsAndCounted) {
  activate_at(0);
  JointCommand cmd = pd_command(1);
  cmd.tau_ff_Nm[3] = 400.0;
  cmd.tau_ff_Nm[8] = -1e6;
  const SafetyOutput& out = tick(1, &cmd);
  ASSERT_TRUE(out.command_applied);
  EXPECT_DOUBLE_EQ(out.torque.tau_Nm[3], 150.0);
  EXPECT_DOUBLE_EQ(out.torque.tau_Nm[8], -150.0);
  EXPECT_TRUE(out.clamped[3]);
  EXPECT_TRUE(out.clamped[8]);
  EXPECT_EQ(out.clamped.count(), 2u);
  EXPECT_EQ(out.status.clamped_commands, 1u) << "one command, however many joints";
  JointVector expected = expected_pd_torque(cmd, state_);
  expected[3] = 150.0;
  expected[8] = -150.0;
  expect_torque(out, expected);
  EXPECT_EQ(out.status.rejected_commands, 0u);
  EXPECT_EQ(tick(2).status.clamped_commands, 2u) << "the command stays in force";
}

TEST_F(SafetyLayerTest, DampingTorqueIsClampedToo) {
  HalState s = standing(0);
  s.qd_rad_s[5] = 50.0;  // −D q̇ = −400 N m
  const SafetyOutput& out = tick_state(s);
  EXPECT_DOUBLE_EQ(out.torque.tau_Nm[5], -150.0);
  EXPECT_TRUE(out.clamped[5]);
  EXPECT_EQ(out.status.clamped_commands, 0u) << "only controller commands count";
}

// ---------------------------------------------------------------------------------------------
// Watchdog

TEST_F(SafetyLayerTest, WatchdogTripsExactlyOneTickAfterItsLimit) {
  activate_at(0);
  const JointCommand cmd = pd_command(10);
  for (std::uint64_t k = 10; k <= 10 + kWatchdogTicks; ++k) {
    const SafetyOutput& out = tick(k, k == 10 ? &cmd : nullptr);
    ASSERT_EQ(out.status.mode, HalMode::kActive) << "tick " << k;
    ASSERT_TRUE(out.command_applied) << "tick " << k;
    expect_torque(out, expected_pd_torque(cmd, state_));
  }
  const JointVector held = layer_.output().torque.tau_Nm;
  const SafetyOutput& tripped = tick(11 + kWatchdogTicks);
  EXPECT_EQ(tripped.status.mode, HalMode::kDamping);
  EXPECT_EQ(tripped.status.watchdog_trips, 1u);
  EXPECT_FALSE(tripped.command_applied);
  EXPECT_EQ(tripped.safe_torque, SafeTorque::kLowering);
  expect_torque(tripped, expected_lowering_torque(11 + kWatchdogTicks, state_.q_rad, held, state_));

  // Latched: a fresh command does not bring the controller back, a request does.
  const JointCommand fresh = pd_command(12 + kWatchdogTicks);
  EXPECT_EQ(tick(12 + kWatchdogTicks, &fresh).status.mode, HalMode::kDamping);
  const SafetyOutput& back = tick(13 + kWatchdogTicks, nullptr, {ModeRequest::kActivate});
  EXPECT_EQ(back.status.mode, HalMode::kActive);
  EXPECT_TRUE(back.command_applied);
  EXPECT_EQ(back.status.watchdog_trips, 1u);
}

TEST_F(SafetyLayerTest, WatchdogCountsFromActivationWhenNoCommandComes) {
  EXPECT_EQ(tick(100, nullptr, {ModeRequest::kActivate}).status.mode, HalMode::kActive);
  for (std::uint64_t k = 101; k <= 100 + kWatchdogTicks; ++k) {
    ASSERT_EQ(tick(k).status.mode, HalMode::kActive) << "tick " << k;
  }
  EXPECT_EQ(tick(101 + kWatchdogTicks).status.mode, HalMode::kDamping);
  EXPECT_EQ(layer_.output().status.watchdog_trips, 1u);
  // Re-activation re-arms it from the new activation tick.
  EXPECT_EQ(tick(200, nullptr, {ModeRequest::kActivate}).status.mode, HalMode::kActive);
  EXPECT_EQ(tick(200 + kWatchdogTicks).status.mode, HalMode::kActive);
  EXPECT_EQ(tick(201 + kWatchdogTicks).status.watchdog_trips, 2u);
}

TEST_F(SafetyLayerTest, RejectedCommandsDoNotFeedTheWatchdog) {
  activate_at(0);
  for (std::uint64_t k = 1; k <= kWatchdogTicks; ++k) {
    JointCommand bad = pd_command(k);
    bad.kp_Nm_rad[0] = kNaN;
    ASSERT_EQ(tick(k, &bad).status.mode, HalMode::kActive);
  }
  JointCommand bad = pd_command(kWatchdogTicks + 1);
  bad.kp_Nm_rad[0] = kNaN;
  const SafetyOutput& out = tick(kWatchdogTicks + 1, &bad);
  EXPECT_EQ(out.status.mode, HalMode::kDamping);
  EXPECT_EQ(out.status.rejected_commands, kWatchdogTicks + 1);
}

TEST_F(SafetyLayerTest, ACommandEveryWatchdogLimitIsTooFewAndTripsWhenTheWindowIsFull) {
  // Commands at 0, 5, 10, 15: none ever older than the limit, 4 in the first 20 ticks.
  activate_at(0);
  for (std::uint64_t k = 1; k + 1 < kCommandWindowTicks; ++k) {
    const JointCommand cmd = pd_command(k);
    const SafetyOutput& out = tick(k, k % kWatchdogTicks == 0 ? &cmd : nullptr);
    ASSERT_EQ(out.status.mode, HalMode::kActive) << "tick " << k;
    ASSERT_TRUE(out.command_applied) << "tick " << k;
  }
  const JointVector held = layer_.output().torque.tau_Nm;
  const SafetyOutput& tripped = tick(kCommandWindowTicks - 1);
  EXPECT_EQ(tripped.status.mode, HalMode::kDamping);
  EXPECT_EQ(tripped.trip, WatchdogTrip::kCommandRate);
  EXPECT_EQ(tripped.commands_in_window, 4u);
  EXPECT_EQ(tripped.status.watchdog_trips, 1u);
  EXPECT_EQ(tripped.safe_torque, SafeTorque::kLowering) << "the same controlled lowering as a silent controller's";
  expect_torque(tripped, expected_lowering_torque(kCommandWindowTicks - 1, state_.q_rad, held, state_));
  EXPECT_EQ(tick(kCommandWindowTicks).trip, WatchdogTrip::kNone) << "reported in the tick of the trip only";
}

TEST_F(SafetyLayerTest, EnoughCommandsInEveryWindowKeepItActive) {
  activate_at(0);
  for (std::uint64_t k = 1; k <= 10 * kCommandWindowTicks; ++k) {
    const JointCommand cmd = pd_command(k);
    const SafetyOutput& out = tick(k, k % 4 == 0 ? &cmd : nullptr);  // 5 in every 20 ticks
    ASSERT_EQ(out.status.mode, HalMode::kActive) << "tick " << k;
  }
  EXPECT_EQ(layer_.output().commands_in_window, kMinCommandsInWindow);
}

TEST_F(SafetyLayerTest, TheCommandWindowStartsAgainAtEachActivation) {
  activate_at(0);
  std::uint64_t k = 1;
  while (layer_.mode() == HalMode::kActive && k < 100) tick(k++);  // silent: the watchdog trips
  ASSERT_EQ(layer_.output().trip, WatchdogTrip::kSilence);
  // Activated again with a command every tick: the ticks before the trip are forgotten.
  const std::uint64_t again = k;
  for (; k < again + 3 * kCommandWindowTicks; ++k) {
    const JointCommand cmd = pd_command(k);
    const SafetyOutput& out = tick(k, &cmd, k == again ? std::initializer_list<ModeRequest>{ModeRequest::kActivate}
                                                        : std::initializer_list<ModeRequest>{});
    ASSERT_EQ(out.status.mode, HalMode::kActive) << "tick " << k;
    ASSERT_EQ(out.commands_in_window, std::min<std::uint64_t>(k - again + 1, kCommandWindowTicks)) << "tick " << k;
  }
}

TEST_F(SafetyLayerTest, AStaleCommandIsNotAppliedAfterActivation) {
  const JointCommand cmd = pd_command(0);
  tick(0, &cmd);
  const SafetyOutput& out = tick(50, nullptr, {ModeRequest::kActivate});
  EXPECT_EQ(out.status.mode, HalMode::kActive);
  EXPECT_FALSE(out.command_applied) << "50 ticks old";
  expect_torque(out, damping_torque(state_));
}

// ---------------------------------------------------------------------------------------------
// Soft limits

TEST_F(SafetyLayerTest, SoftLimitsAddAContinuousRestoringSpringDamper) {
  const SafetyConfig cfg = hyq_config();
  activate_at(0);
  JointCommand cmd = pd_command(0);
  cmd.kp_Nm_rad.setZero();
  cmd.kd_Nm_s_rad.setZero();
  const int kfe = joint_index(Leg::LF, LegJoint::KFE);
  const int haa = joint_index(Leg::RH, LegJoint::HAA);
  const double upper_edge = cfg.q_max_rad[kfe] - kMargin;
  const double lower_edge = cfg.q_min_rad[haa] + kMargin;

  // At the band's edge: nothing added (continuity).
  HalState s = standing(1);
  s.q_rad[kfe] = upper_edge;
  s.qd_rad_s[kfe] = 0.3;
  EXPECT_NEAR(tick_state(s, &cmd).torque.tau_Nm[kfe], cmd.tau_ff_Nm[kfe], 1e-12);
  EXPECT_FALSE(layer_.output().in_soft_band[kfe]);

  // Inside, moving outward: spring + damper.
  s = standing(2);
  s.q_rad[kfe] = upper_edge + 0.02;
  s.qd_rad_s[kfe] = 0.3;
  s.q_rad[haa] = lower_edge - 0.01;
  s.qd_rad_s[haa] = -0.2;
  const SafetyOutput& out = tick_state(s, &cmd);
  EXPECT_NEAR(out.torque.tau_Nm[kfe], cmd.tau_ff_Nm[kfe] - kSoftK * 0.02 - kSoftD * 0.3, 1e-9);
  EXPECT_NEAR(out.torque.tau_Nm[haa], cmd.tau_ff_Nm[haa] + kSoftK * 0.01 + kSoftD * 0.2, 1e-9);
  EXPECT_TRUE(out.in_soft_band[kfe]);
  EXPECT_TRUE(out.in_soft_band[haa]);
  EXPECT_EQ(out.in_soft_band.count(), 2u);
  EXPECT_EQ(out.status.soft_limit_events, 2u);

  // Inside, moving back in: the spring only.
  s = standing(3);
  s.q_rad[kfe] = upper_edge + 0.02;
  s.qd_rad_s[kfe] = -0.3;
  s.q_rad[haa] = lower_edge - 0.01;
  s.qd_rad_s[haa] = 0.2;
  const SafetyOutput& back = tick_state(s, &cmd);
  EXPECT_NEAR(back.torque.tau_Nm[kfe], cmd.tau_ff_Nm[kfe] - kSoftK * 0.02, 1e-9);
  EXPECT_NEAR(back.torque.tau_Nm[haa], cmd.tau_ff_Nm[haa] + kSoftK * 0.01, 1e-9);
  EXPECT_EQ(back.status.soft_limit_events, 2u) << "staying in the band is one event";

  // Leave and re-enter: one more event.
  tick(4, &cmd);
  EXPECT_FALSE(layer_.output().in_soft_band.any());
  s = standing(5);
  s.q_rad[kfe] = upper_edge + 0.001;
  EXPECT_EQ(tick_state(s, &cmd).status.soft_limit_events, 3u);
}

TEST_F(SafetyLayerTest, SoftLimitsActInDampingMode) {
  const SafetyConfig cfg = hyq_config();
  HalState s = standing(0);
  const int hfe = joint_index(Leg::LH, LegJoint::HFE);
  s.q_rad[hfe] = cfg.q_max_rad[hfe] - kMargin + 0.03;
  s.qd_rad_s[hfe] = 0.0;
  const SafetyOutput& out = tick_state(s);
  EXPECT_EQ(out.status.mode, HalMode::kIdle);
  EXPECT_NEAR(out.torque.tau_Nm[hfe], -kSoftK * 0.03, 1e-9);
}

// ---------------------------------------------------------------------------------------------
// Controlled lowering

// The targets the lowering of a robot standing at `q0` ends at.
JointVector lowered_targets(const JointVector& q0) {
  JointVector target;
  for (int j = 0; j < kNumJoints; ++j) target[j] = lowered_target(j, q0[j]);
  return target;
}

// A robot that follows the lowering's reference exactly (q = q_ref, q̇ = q̇_ref) needs no PD
// correction: it gets exactly the torque that held it at the trip, while folding and once
// folded — the layer keeps the controller's forces and only moves the posture.
TEST_F(SafetyLayerTest, ARobotOnTheReferenceGetsExactlyTheTorqueThatHeldIt) {
  activate_at(0);
  const JointCommand cmd = pd_command(1);
  tick(1, &cmd);
  const JointVector held = layer_.output().torque.tau_Nm;
  ASSERT_GT(held.cwiseAbs().maxCoeff(), 10.0);
  const std::uint64_t k0 = 2;
  const JointVector q0 = standing(k0).q_rad;
  const JointVector target = lowered_targets(q0);
  const JointVector qd_ref = (target - q0) / (kLoweringTicks * kPeriod);
  for (std::uint64_t n = 0; n <= kLoweringTicks + 20; ++n) {
    const bool moving = n < kLoweringTicks;
    HalState s = standing(k0 + n);
    const double progress = moving ? static_cast<double>(n) / kLoweringTicks : 1.0;
    s.q_rad = q0 + progress * (target - q0);
    s.qd_rad_s = moving ? qd_ref : JointVector::Zero();
    const SafetyOutput& out = tick_state(s, nullptr, n == 0 ? std::initializer_list<ModeRequest>{ModeRequest::kDamping}
                                                             : std::initializer_list<ModeRequest>{});
    ASSERT_EQ(out.status.mode, HalMode::kDamping);
    EXPECT_EQ(out.safe_torque, moving ? SafeTorque::kLowering : SafeTorque::kHolding) << "tick " << n;
    EXPECT_FALSE(out.in_soft_band.any()) << "the lowered posture is outside every soft band";
    for (int j = 0; j < kNumJoints; ++j) ASSERT_NEAR(out.torque.tau_Nm[j], held[j], 1e-9) << "tick " << n << " joint " << j;
  }
}

// The fold is relative to the trip's joints, and a target beyond a soft band's edge stops at it.
TEST_F(SafetyLayerTest, TheTargetsAreTheTripsJointsFoldedAndKeptOutOfTheSoftBands) {
  const SafetyConfig cfg = hyq_config();
  HalState s = standing(0);
  s.qd_rad_s.setZero();
  const int lf_kfe = joint_index(Leg::LF, LegJoint::KFE);
  const int rh_kfe = joint_index(Leg::RH, LegJoint::KFE);
  s.q_rad[lf_kfe] = cfg.q_min_rad[lf_kfe] + 0.3;  // folding 0.6 rad more would pass the band's edge
  const JointVector q0 = s.q_rad;
  tick_state(s, nullptr, {ModeRequest::kDamping});  // the layer's first tick: nothing held the robot
  // The ramp done: LF's knee still at q0, RH's 0.1 rad short of its fold, the rest on target.
  s.tick = kLoweringTicks;
  s.q_rad = q0 + cfg.lowering_fold_rad;
  s.q_rad[lf_kfe] = q0[lf_kfe];
  s.q_rad[rh_kfe] -= 0.1;
  const SafetyOutput& out = tick_state(s);
  ASSERT_EQ(out.safe_torque, SafeTorque::kHolding);
  const JointVector& kp = cfg.lowering_kp_Nm_rad;
  JointVector expected = JointVector::Zero();
  expected[lf_kfe] = kp[lf_kfe] * (cfg.q_min_rad[lf_kfe] + kMargin - q0[lf_kfe]);
  expected[rh_kfe] = kp[rh_kfe] * 0.1;
  expect_torque(out, expected);
}

// At the trip the targets start from the joints as read, so the torque continues from the one
// that held the robot: only the damping of the motion towards the lowered posture is added.
TEST_F(SafetyLayerTest, TheLoweringTorqueIsContinuousAtTheTrip) {
  const SafetyConfig cfg = hyq_config();
  activate_at(0);
  const JointCommand cmd = pd_command(0);
  HalState still = standing(1);
  still.qd_rad_s.setZero();
  for (std::uint64_t k = 1; k <= kWatchdogTicks; ++k) {
    still.tick = k;
    tick_state(still, k == 1 ? &cmd : nullptr);
  }
  const JointVector before = layer_.output().torque.tau_Nm;
  still.tick = kWatchdogTicks + 1;
  const SafetyOutput& tripped = tick_state(still);
  ASSERT_EQ(tripped.status.watchdog_trips, 1u);
  const JointVector step = tripped.torque.tau_Nm - before;
  const JointVector target = lowered_targets(still.q_rad);
  for (int j = 0; j < kNumJoints; ++j) {
    const double qd_ref = (target[j] - still.q_rad[j]) / (kLoweringTicks * kPeriod);
    EXPECT_NEAR(step[j], cfg.lowering_kd_Nm_s_rad[j] * qd_ref, 1e-9) << "joint " << j;
  }
}

// Each joint as a rigid link of inertia I under a load torque (gravity through the leg) that
// grows as the joint folds (the knee's lever arm grows), integrated tick by tick with the layer
// in the loop (zero-order hold, as a driver applies the torque): held by the controller, the
// command stops, the watchdog trips and the layer lowers over 1.5 s. The joints must follow the
// ramp without dropping, the torque must not step by more than the damping of the ramp speed at
// the trip, and they must come to rest where the joint PD carries what the held torque does not:
// target + (load(target) − load(q0)) / kp. Speeds are compared with each joint's ramp speed
// (target − q0) / T: the PD's response to the start of the ramp overshoots it by ~30 % at this
// damping ratio (ζ ≈ 0.4); joint damping alone, the previous law, lets the joints fall at
// load / D = 2-5 rad/s, 5-25 times the ramp speed.
TEST(SafetyLayerPhysics, ALoadedJointIsLoweredAtTheRampSpeedAndRestsWhereThePdCarriesTheExtraLoad) {
  SafetyConfig cfg = hyq_config();
  cfg.lowering_ticks = 1500;
  SafetyLayer layer(cfg);
  constexpr double kInertia = 0.5;       // kg m², a leg loaded by part of the trunk
  constexpr double kLoadGrowth = 20.0;   // N m/rad: more load the more the joint folds
  JointVector load0_Nm;
  for (int j = 0; j < kNumJoints; ++j) load0_Nm[j] = (j % 3 == 2 ? 40.0 : -15.0) * (j < 6 ? 1.0 : -1.0);
  HalState s = standing(0);
  s.qd_rad_s.setZero();
  const JointVector q_stand = s.q_rad;
  const auto load = [&](const JointVector& q) -> JointVector {
    return load0_Nm.array() + kLoadGrowth * (q - q_stand).array().abs() * load0_Nm.array().sign();
  };
  // The controller holds the standing pose: τ = −load + a stiff PD.
  JointCommand hold;
  hold.tau_ff_Nm = -load0_Nm;
  hold.q_des_rad = q_stand;
  hold.kp_Nm_rad.setConstant(800.0);
  hold.kd_Nm_s_rad.setConstant(20.0);
  const std::array<ModeRequest, 1> activate{ModeRequest::kActivate};
  const std::uint64_t last_command = 200;
  const std::uint64_t trip = last_command + kWatchdogTicks + 1;
  const JointVector target = lowered_targets(q_stand);
  const JointVector ramp_speed = (target - q_stand) / (cfg.lowering_ticks * kPeriod);
  const double velocity_step_Nm = (cfg.lowering_kd_Nm_s_rad.array() * ramp_speed.array()).abs().maxCoeff();
  double peak_speed = 0.0, largest_step = 0.0;
  JointVector previous_tau = JointVector::Zero();
  for (std::uint64_t k = 0; k < trip + cfg.lowering_ticks + 1500; ++k) {
    s.tick = k;
    hold.tick = k;
    SafetyInputs in;
    if (k <= last_command) in.command = &hold;
    if (k == 0) in.mode_requests = activate;
    const SafetyOutput& out = layer.step(s, in);
    if (k >= trip) largest_step = std::max(largest_step, (out.torque.tau_Nm - previous_tau).cwiseAbs().maxCoeff());
    previous_tau = out.torque.tau_Nm;
    s.qd_rad_s += kPeriod / kInertia * (out.torque.tau_Nm + load(s.q_rad));
    s.q_rad += kPeriod * s.qd_rad_s;
    if (k >= trip) peak_speed = std::max(peak_speed, (s.qd_rad_s.array() / ramp_speed.array()).maxCoeff());
  }
  EXPECT_EQ(layer.mode(), HalMode::kDamping);
  EXPECT_EQ(layer.output().safe_torque, SafeTorque::kHolding);
  EXPECT_LT(peak_speed, 1.5) << "fastest joint speed / its ramp speed: no drop";
  EXPECT_LT(largest_step, velocity_step_Nm + 0.5) << "the trip adds the ramp's damping term, then the torque is smooth";
  const JointVector extra_load = load(target) - load0_Nm;
  for (int j = 0; j < kNumJoints; ++j) {
    // The rest q = target + e solves kp (target − q) + load(q) − load0 = 0, where moving on by e
    // changes the load by kLoadGrowth e in the load's direction if e continues the fold.
    const double same_way = (load0_Nm[j] > 0.0) == (target[j] > q_stand[j]) ? 1.0 : -1.0;
    const double rest = target[j] + extra_load[j] / (cfg.lowering_kp_Nm_rad[j] - same_way * kLoadGrowth);
    EXPECT_NEAR(s.q_rad[j], rest, 1e-5) << "joint " << j;
    EXPECT_NEAR(s.qd_rad_s[j], 0.0, 1e-4) << "joint " << j;
  }
}

TEST_F(SafetyLayerTest, TheLoweredPostureIsHeldUntilAModeRequest) {
  const SafetyConfig cfg = hyq_config();
  tick(0, nullptr, {ModeRequest::kDamping});
  ASSERT_EQ(layer_.mode(), HalMode::kDamping) << "a damping request lowers from idle too";
  const JointVector target = lowered_targets(standing(0).q_rad);
  HalState s = standing(kLoweringTicks + 50);
  s.q_rad = target;
  s.q_rad[4] -= 0.1;  // RF HFE pushed open by 0.1 rad
  s.qd_rad_s.setZero();
  s.qd_rad_s[7] = 0.5;
  const JointCommand fresh = pd_command(s.tick);
  const SafetyOutput& out = tick_state(s, &fresh);
  EXPECT_EQ(out.safe_torque, SafeTorque::kHolding);
  EXPECT_FALSE(out.command_applied);
  JointVector expected = JointVector::Zero();  // the layer's first tick: nothing held the robot
  expected[4] = cfg.lowering_kp_Nm_rad[4] * 0.1;
  expected[7] = -cfg.lowering_kd_Nm_s_rad[7] * 0.5;
  expect_torque(out, expected);
  EXPECT_EQ(tick(kLoweringTicks + 51, nullptr, {ModeRequest::kDamping}).safe_torque, SafeTorque::kHolding)
      << "a second damping request does not restart the lowering";
  EXPECT_EQ(tick(kLoweringTicks + 52, nullptr, {ModeRequest::kReset}).status.mode, HalMode::kIdle);
  expect_torque(layer_.output(), damping_torque(state_));
}

// A joint read beyond its hard limit by more than the margin is not where the joint can be: the
// PD would push on a wrong error, so the layer damps only, without stiffness, for the rest of that
// damping episode — and lowers again in the next one.
TEST_F(SafetyLayerTest, AnOutOfRangeReadingFallsBackToPureDamping) {
  const SafetyConfig cfg = hyq_config();
  activate_at(0);
  tick(1, nullptr, {ModeRequest::kDamping});
  ASSERT_EQ(layer_.output().safe_torque, SafeTorque::kLowering);
  HalState s = standing(2);
  s.q_rad[5] = cfg.q_max_rad[5] + kReadingMargin * 0.9;  // in its soft band, past the limit: plausible
  EXPECT_EQ(tick_state(s).safe_torque, SafeTorque::kLowering);
  s = standing(3);
  s.q_rad[5] = cfg.q_max_rad[5] + kReadingMargin * 1.1;
  const SafetyOutput& out = tick_state(s);
  EXPECT_EQ(out.status.mode, HalMode::kDamping);
  EXPECT_EQ(out.safe_torque, SafeTorque::kPureDamping);
  expect_torque(out, damping_torque(s));
  EXPECT_FALSE(out.in_soft_band.any()) << "no soft-limit spring on an untrusted reading";
  EXPECT_EQ(tick(4).safe_torque, SafeTorque::kPureDamping) << "latched while the readings look fine again";
  expect_torque(layer_.output(), damping_torque(state_));
  // Below the lower limit counts the same.
  EXPECT_EQ(tick(5, nullptr, {ModeRequest::kActivate}).status.mode, HalMode::kActive);
  tick(6, nullptr, {ModeRequest::kDamping});
  EXPECT_EQ(layer_.output().safe_torque, SafeTorque::kLowering) << "a new damping episode lowers again";
  s = standing(7);
  s.q_rad[0] = cfg.q_min_rad[0] - kReadingMargin * 1.5;
  EXPECT_EQ(tick_state(s).safe_torque, SafeTorque::kPureDamping);
}

// A NaN reading is a fault whatever the mode: zero torque, never the lowering's stiffness on a
// position that does not exist.
TEST_F(SafetyLayerTest, ANaNReadingDuringTheLoweringGivesNoStiffness) {
  activate_at(0);
  tick(1, nullptr, {ModeRequest::kDamping});
  HalState s = standing(2);
  s.q_rad[4] = kNaN;
  const SafetyOutput& out = tick_state(s);
  EXPECT_EQ(out.status.mode, HalMode::kFault);
  EXPECT_EQ(out.safe_torque, SafeTorque::kZero);
  EXPECT_TRUE(out.torque.tau_Nm.isZero(0.0));
}

TEST_F(SafetyLayerTest, EStopDuringTheLoweringIsPureDamping) {
  activate_at(0);
  tick(1, nullptr, {ModeRequest::kDamping});
  const SafetyOutput& out = tick(2, nullptr, {ModeRequest::kEStop});
  EXPECT_EQ(out.status.mode, HalMode::kEStop);
  EXPECT_EQ(out.safe_torque, SafeTorque::kPureDamping);
  expect_torque(out, damping_torque(state_));
}

// ---------------------------------------------------------------------------------------------
// Activation blend

class SafetyLayerBlendTest : public SafetyLayerTest {
 protected:
  static constexpr std::uint32_t kBlendTicks = 20;
  static SafetyConfig blend_config() {
    SafetyConfig c = hyq_config();
    c.activation_blend_ticks = kBlendTicks;
    return c;
  }
  SafetyLayerBlendTest() { layer_ = SafetyLayer(blend_config()); }

  // Lowers from standing(0) and returns a state at the end of the ramp, `sag` off the targets.
  HalState lowered(const JointVector& sag) {
    tick(0, nullptr, {ModeRequest::kDamping});
    HalState s = standing(kLoweringTicks + 10);
    s.q_rad = lowered_targets(standing(0).q_rad) + sag;
    s.qd_rad_s.setZero();
    return s;
  }
};

// Activated from the held lowered posture: the hold keeps running and the command takes over
// linearly, so each tick's torque moves by a 1/kBlendTicks share of the difference, and from the
// last blend tick on the command alone is applied.
TEST_F(SafetyLayerBlendTest, ActivationBlendsLinearlyFromTheHoldToTheCommand) {
  JointVector sag = JointVector::Zero();
  sag[1] = -0.05;  // sagged under the load: the hold pushes back
  HalState s = lowered(sag);
  const JointVector hold = tick_state(s).torque.tau_Nm;
  ASSERT_EQ(layer_.output().safe_torque, SafeTorque::kHolding);
  ASSERT_GT(hold.cwiseAbs().maxCoeff(), 10.0);
  JointVector previous = hold;
  JointVector commanded;
  for (std::uint32_t n = 1; n <= kBlendTicks + 5; ++n) {
    s.tick = kLoweringTicks + 10 + n;
    JointCommand cmd = pd_command(s.tick);
    cmd.q_des_rad = s.q_rad;
    cmd.tau_ff_Nm.setConstant(60.0);  // far from the hold: a big hand-over
    const std::initializer_list<ModeRequest> activate{ModeRequest::kActivate};
    const SafetyOutput& out = tick_state(s, &cmd, n == 1 ? activate : std::initializer_list<ModeRequest>{});
    ASSERT_EQ(out.status.mode, HalMode::kActive);
    ASSERT_TRUE(out.command_applied);
    EXPECT_EQ(out.safe_torque, SafeTorque::kHolding);
    const double w = std::min(1.0, static_cast<double>(n) / kBlendTicks);
    EXPECT_DOUBLE_EQ(out.command_weight, w);
    commanded = expected_pd_torque(cmd, s);
    for (int j = 0; j < kNumJoints; ++j) {
      ASSERT_NEAR(out.torque.tau_Nm[j], (1.0 - w) * hold[j] + w * commanded[j], 1e-9) << "tick " << n;
    }
    // Continuous: the command here changes only with its tick, so a step is the blend's share.
    const double step = (out.torque.tau_Nm - previous).cwiseAbs().maxCoeff();
    if (n <= kBlendTicks) {
      EXPECT_LE(step, (commanded - hold).cwiseAbs().maxCoeff() / kBlendTicks + 0.5) << "tick " << n;
    }
    previous = out.torque.tau_Nm;
  }
  expect_torque(layer_.output(), commanded);
}

// Until the first command of the activation is in force the lowering keeps holding (not joint
// damping, which would drop the robot), and the blend counts from that command.
TEST_F(SafetyLayerBlendTest, TheBlendStartsWithTheFirstCommandAndTheHoldBridgesTheWait) {
  const SafetyConfig cfg = blend_config();
  JointVector sag = JointVector::Zero();
  sag[2] = -0.04;
  HalState s = lowered(sag);
  const SafetyOutput& waiting = tick_state(s, nullptr, {ModeRequest::kActivate});
  EXPECT_EQ(waiting.status.mode, HalMode::kActive);
  EXPECT_FALSE(waiting.command_applied);
  EXPECT_EQ(waiting.safe_torque, SafeTorque::kHolding);
  EXPECT_NEAR(waiting.torque.tau_Nm[2], cfg.lowering_kp_Nm_rad[2] * 0.04, 1e-9);
  s.tick += 3;
  const JointCommand cmd = pd_command(s.tick);
  const SafetyOutput& first = tick_state(s, &cmd);
  EXPECT_DOUBLE_EQ(first.command_weight, 1.0 / kBlendTicks);
}

// From idle (the start) there is no holding torque to hand over from: the command at once.
TEST_F(SafetyLayerBlendTest, ActivationFromIdleAppliesTheCommandAtOnce) {
  const JointCommand cmd = pd_command(0);
  const SafetyOutput& out = tick(0, &cmd, {ModeRequest::kActivate});
  EXPECT_EQ(out.safe_torque, SafeTorque::kDamping);
  EXPECT_DOUBLE_EQ(out.command_weight, 1.0);
  expect_torque(out, expected_pd_torque(cmd, state_));
}

// A watchdog trip during the blend lowers again, from the torque the blend had reached.
TEST_F(SafetyLayerBlendTest, AWatchdogTripDuringTheBlendLowersFromTheBlendedTorque) {
  HalState s = lowered(JointVector::Zero());
  tick_state(s);
  const JointCommand cmd = pd_command(s.tick);
  const std::uint64_t activation = s.tick + 1;
  for (std::uint64_t k = activation; k <= activation + kWatchdogTicks; ++k) {
    s.tick = k;
    tick_state(s, k == activation ? &cmd : nullptr,
               k == activation ? std::initializer_list<ModeRequest>{ModeRequest::kActivate}
                               : std::initializer_list<ModeRequest>{});
  }
  ASSERT_LT(layer_.output().command_weight, 1.0);
  const JointVector blended = layer_.output().torque.tau_Nm;
  s.tick = activation + kWatchdogTicks + 1;
  const SafetyOutput& tripped = tick_state(s);
  ASSERT_EQ(tripped.status.mode, HalMode::kDamping);
  ASSERT_EQ(tripped.status.watchdog_trips, 1u);
  expect_torque(tripped, expected_lowering_torque(s.tick, s.q_rad, blended, s));
}

// ---------------------------------------------------------------------------------------------
// Real-time properties and the bridge loop

TEST_F(SafetyLayerTest, StepDoesNotAllocate) {
  JointCommand good = pd_command(0);
  JointCommand bad = pd_command(0);
  bad.tau_ff_Nm[0] = kNaN;
  const std::array<ModeRequest, 2> requests{ModeRequest::kReset, ModeRequest::kActivate};
  HalState s = standing(0);
  SafetyConfig blend_config = hyq_config();
  blend_config.activation_blend_ticks = 50;
  SafetyLayer blending(blend_config);
  const std::array<ModeRequest, 1> damping{ModeRequest::kDamping};
  const groove::testing::AllocationCounter allocations;
  for (std::uint64_t k = 0; k < 2000; ++k) {
    s.tick = k;
    s.q_rad[2] = (k % 50 < 10) ? hyq_config().q_max_rad[2] - 0.01 : -1.5;
    good.tick = k;
    bad.tick = k;
    SafetyInputs in;
    in.command = (k % 7 == 0) ? &bad : (k % 100 < 80 ? &good : nullptr);
    if (k % 300 == 0) in.mode_requests = requests;
    in.driver_fault = (k == 1500);
    layer_.step(s, in);
    if (k % 300 == 150) in.mode_requests = damping;  // lowering and holding, then a blend
    blending.step(s, in);
  }
  EXPECT_EQ(allocations.count(), 0u);
  EXPECT_GT(blending.output().status.watchdog_trips, 0u);
  EXPECT_GT(layer_.output().status.watchdog_trips, 0u);
  EXPECT_GT(layer_.output().status.rejected_commands, 0u);
}

TEST(SafetyLayerBridge, TheBridgeLoopWritesWhatTheLayerResolves) {
  MockDriver driver;
  for (std::uint64_t k = 0; k < 10; ++k) driver.push_state(standing(k));
  ASSERT_EQ(driver.configure(DriverConfig{.period_s = 0.001, .parameters_file = ""}),
            DriverStatus::kOk);
  ASSERT_EQ(driver.activate(), DriverStatus::kOk);
  SafetyLayer layer(hyq_config());
  const std::array<ModeRequest, 1> activate{ModeRequest::kActivate};
  JointCommand cmd;
  for (std::uint64_t k = 0; k < 10; ++k) {
    HalState s;
    ASSERT_EQ(driver.read(s), DriverStatus::kOk);
    s.tick = k;
    SafetyInputs in;
    if (k > 0) {
      cmd = pd_command(k - 1);
      in.command = &cmd;
    }
    if (k == 2) in.mode_requests = activate;
    const SafetyOutput& out = layer.step(s, in);
    ASSERT_EQ(driver.write(out.torque), DriverStatus::kOk);
    const JointVector expected = k < 2 ? damping_torque(s) : expected_pd_torque(cmd, s);
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_NEAR(driver.last_write().tau_Nm[j], expected[j], 1e-12) << "tick " << k;
    }
    EXPECT_EQ(driver.last_write().tick, k);
  }
  EXPECT_EQ(driver.write_count(), 10u);
}

}  // namespace
}  // namespace groove::driver
