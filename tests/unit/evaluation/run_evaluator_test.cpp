// RunEvaluator on synthetic streams whose figures are known in closed form: a foot sliding at a
// constant slip velocity for a known stance phase, a rolling foot, lift-offs, falls by tilt and by
// drop, GRF pyramid margins, reference/estimate/command pairing in any arrival order, the feedback
// ratio of a hand-made command, nearest-rank percentiles, estimator offsets and drift, and the JSON
// text of identical streams.
#include "groove/evaluation/run_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace groove::evaluation {
namespace {

constexpr double kRate = 1000.0;
constexpr double kDeg = std::numbers::pi / 180.0;
const Eigen::Vector3d kStartCoM{0.0, 0.0, 0.60};

EvaluationConfig config(double settle_s = 0.5) {
  EvaluationConfig c;
  c.rate_hz = kRate;
  c.settle_s = settle_s;
  return c;
}

// The evaluator holds rings of a few hundred samples per stream: keep it off the test's stack.
std::unique_ptr<RunEvaluator> evaluator(double settle_s = 0.5) { return std::make_unique<RunEvaluator>(config(settle_s)); }

// A robot standing still at kStartCoM, level, all feet in contact, nothing sliding.
GroundTruth standing(std::uint64_t tick) {
  GroundTruth truth;
  truth.tick = tick;
  truth.p_WC = kStartCoM;
  truth.p_WB = kStartCoM + Eigen::Vector3d(0.0, 0.0, 0.02);
  truth.foot_contact = {true, true, true, true};
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    truth.p_WF[i] = Eigen::Vector3d((i < 2 ? 0.37 : -0.37), (i % 2 == 0 ? 0.32 : -0.32), 0.02);
    truth.f_W[i] = Eigen::Vector3d(0.0, 0.0, 75.0 * 9.81 / 4.0);
  }
  return truth;
}

PlannerReference stand_reference(std::uint64_t tick) {
  PlannerReference reference;
  reference.tick = tick;
  reference.mode = PlannerMode::kStand;
  reference.p_WC = kStartCoM;
  reference.stance = {true, true, true, true};
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    reference.n_W[i] = Eigen::Vector3d::UnitZ();
    reference.mu[i] = 0.5;
  }
  return reference;
}

GrfReport solved_grf(std::uint64_t tick, double margin_N = 10.0) {
  GrfReport grf;
  grf.tick = tick;
  grf.stance = {true, true, true, true};
  grf.qp_status = QpStatus::kOptimal;
  grf.qp_solve_time_us = 20.0;
  grf.friction_margin_N = {margin_N, margin_N, margin_N, margin_N};
  return grf;
}

// ---------------------------------------------------------------- stance-foot slip

TEST(RunEvaluatorSlip, SlidingFootGivesItsSlipVelocityTimesThePhaseDuration) {
  // LF lifts off at 0.6 s, touches down at 0.7 s, slides at 3 mm/s diagonally for 0.4 s, lifts off
  // at 1.1 s and stays in the air: a finished phase of 400 ticks, net slip 1.2 mm.
  const Eigen::Vector3d v_slip(0.0024, -0.0018, 0.0);  // |v| = 3 mm/s
  auto run = evaluator();
  for (std::uint64_t k = 0; k < 1500; ++k) {
    GroundTruth truth = standing(k);
    truth.foot_contact[0] = (k < 600) || (k >= 700 && k < 1100);
    if (k >= 700 && k < 1100) truth.v_slip_W[0] = v_slip;
    run->add_truth(truth);
  }
  const Summary s = run->summary();
  EXPECT_NEAR(s.max_stance_slip_m, 0.003 * 0.4, 1e-12);
  EXPECT_NEAR(s.max_stance_slip_path_m, 0.003 * 0.4, 1e-12);
  EXPECT_EQ(s.max_slip_foot, "LF");
  EXPECT_NEAR(s.max_slip_at_s, 1.1, 1e-12);  // judged at lift-off
  // LF's two phases (the first judged from settle_s on, without slip) and the unfinished phases
  // of RF, LH and RH.
  EXPECT_EQ(s.stance_phases, 5u);
  EXPECT_EQ(s.steps, 0u);  // no planner reference was given
}

TEST(RunEvaluatorSlip, OnlySlipAfterTheSettleTimeCounts) {
  // RF slides at 2 mm/s from t = 0 to its lift-off at 1.0 s; settle_s = 0.5: 1 mm counts.
  auto run = evaluator(0.5);
  for (std::uint64_t k = 0; k < 1200; ++k) {
    GroundTruth truth = standing(k);
    truth.foot_contact[1] = k < 1000;
    truth.v_slip_W[1] = Eigen::Vector3d(0.0, 0.002, 0.0);
    run->add_truth(truth);
  }
  const Summary s = run->summary();
  EXPECT_NEAR(s.max_stance_slip_m, 0.001, 1e-12);
  EXPECT_NEAR(s.max_stance_slip_path_m, 0.001, 1e-12);
  EXPECT_EQ(s.max_slip_foot, "RF");
  EXPECT_NEAR(s.max_slip_at_s, 1.0, 1e-12);
}

TEST(RunEvaluatorSlip, RollingFootWithZeroSlipVelocityHasNoSlipWhateverItsCentreDoes) {
  // The foot sphere rolls 5 cm forward and comes back (its centre travels) while its contact
  // point does not slide: no slip, neither net nor path.
  auto run = evaluator(0.0);
  for (std::uint64_t k = 0; k < 1000; ++k) {
    GroundTruth truth = standing(k);
    truth.p_WF[1].x() += 0.05 * std::sin(2.0 * std::numbers::pi * static_cast<double>(k) / 1000.0);
    truth.p_WF[1].z() += 0.01 * static_cast<double>(k) / 1000.0;
    run->add_truth(truth);
  }
  const Summary s = run->summary();
  EXPECT_EQ(s.max_stance_slip_m, 0.0);
  EXPECT_EQ(s.max_stance_slip_path_m, 0.0);
  EXPECT_EQ(s.max_slip_foot, "none");
  EXPECT_EQ(s.stance_phases, 4u);  // four unfinished phases, all judged (settle_s = 0)
}

TEST(RunEvaluatorSlip, NetSlipIsTheDisplacementAndThePathIsTheDistanceSlid) {
  // RH slides 2 mm forward then 2 mm back within one stance phase: net 0, path 4 mm.
  auto run = evaluator(0.0);
  for (std::uint64_t k = 0; k < 800; ++k) {
    GroundTruth truth = standing(k);
    truth.v_slip_W[3] = Eigen::Vector3d(k < 400 ? 0.005 : -0.005, 0.0, 0.0);
    run->add_truth(truth);
  }
  const Summary s = run->summary();
  EXPECT_NEAR(s.max_stance_slip_m, 0.0, 1e-12);
  EXPECT_NEAR(s.max_stance_slip_path_m, 0.004, 1e-12);
}

TEST(RunEvaluatorSlip, StancePhasesSplitAtLiftOff) {
  // LH slides 1 mm along +x, lifts off for 50 ticks, then slides 1 mm along −x. Counted as one
  // phase the net slip would be 0; split at the lift-off each phase slid 1 mm.
  auto run = evaluator(0.0);
  for (std::uint64_t k = 0; k < 1000; ++k) {
    GroundTruth truth = standing(k);
    truth.foot_contact[2] = k < 400 || k >= 450;
    if (k < 400) truth.v_slip_W[2] = Eigen::Vector3d(0.0025, 0.0, 0.0);
    if (k >= 450 && k < 850) truth.v_slip_W[2] = Eigen::Vector3d(-0.0025, 0.0, 0.0);
    run->add_truth(truth);
  }
  const Summary s = run->summary();
  EXPECT_NEAR(s.max_stance_slip_m, 0.001, 1e-12);
  EXPECT_EQ(s.max_slip_foot, "LH");
  EXPECT_NEAR(s.max_slip_at_s, 0.4, 1e-12);   // the first phase reached 1 mm first
  EXPECT_EQ(s.stance_phases, 5u);             // LH's finished one + LH, LF, RF, RH unfinished
}

TEST(RunEvaluatorSlip, UnfinishedPhaseCountsAtTheEnd) {
  auto run = evaluator(0.0);
  for (std::uint64_t k = 0; k < 500; ++k) {
    GroundTruth truth = standing(k);
    truth.v_slip_W[1] = Eigen::Vector3d(0.0, 0.004, 0.0);
    run->add_truth(truth);
  }
  const Summary s = run->summary();
  EXPECT_NEAR(s.max_stance_slip_m, 0.002, 1e-12);
  EXPECT_EQ(s.max_slip_foot, "RF");
  EXPECT_NEAR(s.max_slip_at_s, 0.499, 1e-12);  // the last sample's time
}

// ---------------------------------------------------------------- falls

struct FallCase {
  const char* name;
  std::function<void(GroundTruth&)> pose;  // applied from tick 1200 on
  bool falls;
};

TEST(RunEvaluatorFall, TiltAndDropAboveTheirLimitsAreFallsOnlyThen) {
  const FallCase cases[] = {
      {"pitch 31 deg", [](GroundTruth& t) { t.q_WB = Eigen::AngleAxisd(31.0 * kDeg, Eigen::Vector3d::UnitY()); }, true},
      {"roll 29 deg", [](GroundTruth& t) { t.q_WB = Eigen::AngleAxisd(29.0 * kDeg, Eigen::Vector3d::UnitX()); }, false},
      {"yaw 170 deg (no tilt)",
       [](GroundTruth& t) { t.q_WB = Eigen::AngleAxisd(170.0 * kDeg, Eigen::Vector3d::UnitZ()); }, false},
      {"upside down", [](GroundTruth& t) { t.q_WB = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()); }, true},
      {"CoM 16 cm lower", [](GroundTruth& t) { t.p_WC.z() -= 0.16; }, true},
      {"CoM 14 cm lower", [](GroundTruth& t) { t.p_WC.z() -= 0.14; }, false},
      {"CoM 30 cm higher", [](GroundTruth& t) { t.p_WC.z() += 0.30; }, false},
  };
  for (const FallCase& c : cases) {
    SCOPED_TRACE(c.name);
    auto run = evaluator();
    for (std::uint64_t k = 100; k < 2000; ++k) {  // the first tick need not be 0
      GroundTruth truth = standing(k);
      if (k >= 1200 && k < 1300) c.pose(truth);  // the robot "recovers": a fall is sticky
      run->add_truth(truth);
    }
    EXPECT_EQ(run->fell(), c.falls);
    const Summary s = run->summary();
    EXPECT_EQ(s.fell, c.falls);
    EXPECT_NEAR(s.fell_at_s, c.falls ? 1.1 : 0.0, 1e-12);
    EXPECT_NEAR(s.sim_time_s, 1.899, 1e-12);
    EXPECT_EQ(s.ticks, 1900u);
  }
}

TEST(RunEvaluatorFall, ADropThePlannerAskedForIsNoFallOneBelowItIs) {
  // The planner lowers the CoM 25 cm (a sit-down) from 0.5 s to 1.5 s and the robot follows it:
  // no fall. The same drop with the reference staying up is one, at the tick it passes 15 cm.
  for (const bool reference_follows : {true, false}) {
    SCOPED_TRACE(reference_follows ? "sit-down" : "collapse");
    auto run = evaluator();
    for (std::uint64_t k = 0; k < 2000; ++k) {
      const double lowered = 0.25 * std::clamp((static_cast<double>(k) - 500.0) / 1000.0, 0.0, 1.0);
      GroundTruth truth = standing(k);
      truth.p_WC.z() -= lowered;
      PlannerReference reference = stand_reference(k);
      if (reference_follows) reference.p_WC.z() -= lowered;
      run->add_reference(reference);
      run->add_truth(truth);
    }
    const Summary s = run->summary();
    EXPECT_EQ(s.fell, !reference_follows);
    if (!reference_follows) {
      EXPECT_NEAR(s.fell_at_s, 1.1, 1.5e-3);
    }
  }
}

// ---------------------------------------------------------------- GRFs

TEST(RunEvaluatorGrf, InsidePercentageAndSmallestMarginOverJudgedSolvedTicksAndStanceFeet) {
  auto run = evaluator();
  run->add_truth(standing(0));  // t = 0 at tick 0
  for (std::uint64_t k = 0; k < 1500; ++k) {
    GrfReport grf = solved_grf(k);
    if (k < 500) grf.friction_margin_N = {-50.0, -50.0, -50.0, -50.0};  // before settle_s: not judged
    if (k >= 500 && k < 600) grf.qp_status = QpStatus::kNotSolved;     // no QP: not counted
    if (k >= 600 && k < 700) {                                          // a swing foot outside: ignored
      grf.stance[3] = false;
      grf.friction_margin_N[3] = -20.0;
    }
    if (k >= 1000 && k < 1250) grf.friction_margin_N[1] = -0.25 - 0.001 * static_cast<double>(k - 1000);
    if (k >= 1250 && k < 1300) grf.friction_margin_N[2] = -5e-7;        // on the face, within tolerance
    if (k >= 1300 && k < 1310) grf.qp_status = QpStatus::kIterationLimit;
    grf.friction_margin_N[0] = k >= 1400 ? 2.5 : 10.0;
    run->add_grf(grf);
  }
  const Summary s = run->summary();
  EXPECT_EQ(s.grf_ticks, 900u);  // 600..1499
  EXPECT_NEAR(s.grf_inside_percent, 100.0 * 650.0 / 900.0, 1e-12);
  EXPECT_NEAR(s.min_friction_margin_N, -0.25 - 0.249, 1e-12);
  EXPECT_EQ(s.qp_failures, 10u);
  EXPECT_EQ(s.qp_solve_time_us.samples, 900u);
}

TEST(RunEvaluatorGrf, EveryForceInsideGivesHundredPercentAndTheSmallestPositiveMargin) {
  auto run = evaluator();
  run->add_truth(standing(0));
  for (std::uint64_t k = 0; k < 1000; ++k) run->add_grf(solved_grf(k, 30.0 + static_cast<double>(k % 10)));
  const Summary s = run->summary();
  EXPECT_EQ(s.grf_inside_percent, 100.0);
  EXPECT_EQ(s.min_friction_margin_N, 30.0);
  EXPECT_EQ(s.qp_failures, 0u);
}

// ---------------------------------------------------------------- pairing by tick

// CoM reference error that differs per tick, so a tick paired twice or not at all changes the figures.
double com_offset(std::uint64_t k) { return 0.001 * static_cast<double>(k % 7); }

PlannerReference offset_reference(std::uint64_t k) {
  PlannerReference reference = stand_reference(k);
  reference.p_WC.y() += com_offset(k);
  reference.q_WB = Eigen::AngleAxisd(0.01 * static_cast<double>(k % 5) * kDeg, Eigen::Vector3d::UnitX());
  return reference;
}

enum class Order { kReferenceFirst, kTruthFirst, kAlternating, kReferencesLate };

Summary paired_run(Order order) {
  auto run = evaluator();
  constexpr std::uint64_t kTicks = 2000;
  for (std::uint64_t k = 0; k < kTicks; ++k) {
    const bool reference_first = order == Order::kReferenceFirst || (order == Order::kAlternating && k % 2 == 0);
    if (reference_first) run->add_reference(offset_reference(k));
    run->add_truth(standing(k));
    if (order == Order::kTruthFirst || (order == Order::kAlternating && k % 2 == 1)) run->add_reference(offset_reference(k));
    // References 100 ticks behind the truth (well inside the pairing window).
    if (order == Order::kReferencesLate && k >= 100) run->add_reference(offset_reference(k - 100));
  }
  if (order == Order::kReferencesLate) {
    for (std::uint64_t k = kTicks - 100; k < kTicks; ++k) run->add_reference(offset_reference(k));
  }
  return run->summary();
}

TEST(RunEvaluatorPairing, ReferenceAndTruthPairByTickWhateverTheArrivalOrder) {
  // Independent expectation: judged ticks 500..1999, error = com_offset(k).
  double sum_sq = 0.0;
  std::uint64_t n = 0;
  for (std::uint64_t k = 500; k < 2000; ++k, ++n) sum_sq += com_offset(k) * com_offset(k);
  const double rms = std::sqrt(sum_sq / static_cast<double>(n));
  for (Order order : {Order::kReferenceFirst, Order::kTruthFirst, Order::kAlternating, Order::kReferencesLate}) {
    SCOPED_TRACE(static_cast<int>(order));
    const Summary s = paired_run(order);
    EXPECT_NEAR(s.max_com_error_m, 0.006, 1e-12);
    EXPECT_NEAR(s.rms_com_error_m, rms, 1e-12);
    EXPECT_NEAR(s.max_orientation_error_deg, 0.04, 1e-9);
    EXPECT_EQ(to_json(s), to_json(paired_run(Order::kReferenceFirst)));
  }
}

TEST(RunEvaluatorPairing, IdleReferencesAndUnpairedTicksAreNotTracked) {
  auto run = evaluator(0.0);
  for (std::uint64_t k = 0; k < 100; ++k) {
    PlannerReference reference = offset_reference(k);
    reference.p_WC.y() += 1.0;                              // far off, but idle: not tracked
    reference.mode = PlannerMode::kIdle;
    run->add_reference(reference);
    run->add_truth(standing(k));
  }
  for (std::uint64_t k = 100; k < 200; ++k) run->add_truth(standing(k));
  PlannerReference beyond = stand_reference(5000);        // no truth of that tick ever arrives
  beyond.p_WC.y() += 1.0;
  run->add_reference(beyond);
  PlannerReference paired = stand_reference(150);
  paired.p_WC.x() += 0.003;
  run->add_reference(paired);
  const Summary s = run->summary();
  EXPECT_NEAR(s.max_com_error_m, 0.003, 1e-12);
  EXPECT_NEAR(s.rms_com_error_m, 0.003, 1e-12);  // one tracked tick
  EXPECT_EQ(s.final_planner_mode, "stand");
}

TEST(RunEvaluatorPairing, ModesStepsDistanceAndSpeedFromReferencesAndTruth) {
  // Stand 0.5 s, crawl 2 s at 0.1 m/s with one lift-off/touch-down of each foot, stopping 0.5 s.
  auto run = evaluator();
  for (std::uint64_t k = 0; k < 3000; ++k) {
    PlannerReference reference = stand_reference(k);
    const double t = static_cast<double>(k) / kRate;
    reference.mode = t < 0.5 ? PlannerMode::kStand : (t < 2.5 ? PlannerMode::kCrawl : PlannerMode::kStopping);
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      const std::uint64_t lift = 600 + 400 * i;
      reference.stance[i] = !(k >= lift && k < lift + 200);
    }
    GroundTruth truth = standing(k);
    const double travelled = std::clamp(t - 0.5, 0.0, 2.0) * 0.1;
    truth.p_WC += Eigen::Vector3d(0.6, 0.8, 0.0) * travelled;  // 0.2 m diagonally, and the base too
    reference.p_WC = truth.p_WC;
    run->add_reference(reference);
    run->add_truth(truth);
  }
  const Summary s = run->summary();
  EXPECT_EQ(s.steps, 4u);
  EXPECT_NEAR(s.distance_m, 0.2, 1e-12);
  EXPECT_NEAR(s.crawl_time_s, 2.5, 1e-12);  // crawl and stopping
  EXPECT_NEAR(s.average_speed_m_s, 0.2 / 2.5, 1e-12);
  EXPECT_EQ(s.final_planner_mode, "stopping");
  EXPECT_NEAR(s.max_com_error_m, 0.0, 1e-15);
}

// ---------------------------------------------------------------- torques and latency

HalState hal_state(std::uint64_t tick) {
  HalState hal;
  hal.tick = tick;
  for (int j = 0; j < kNumJoints; ++j) {
    hal.q_rad[j] = 0.1 * j;
    hal.qd_rad_s[j] = -0.05 * j;
  }
  return hal;
}

// Feed-forward ±10 N m on every joint; feedback kp (q_des − q) = +1 N m on every joint and
// kd (qd_des − qd) = +1 N m on joints 0..5, −1 N m on 6..11: |τ_fb| is 2 N m on half the joints
// and 0 on the others, so Σ|τ_fb| / Σ(|τ_ff| + |τ_fb|) = (6·2) / (12·10 + 6·2) = 1/11.
JointCommand impedance_command(const HalState& hal) {
  JointCommand command;
  command.tick = hal.tick;
  for (int j = 0; j < kNumJoints; ++j) {
    command.tau_ff_Nm[j] = j % 2 == 0 ? 10.0 : -10.0;
    command.kp_Nm_rad[j] = 100.0;
    command.kd_Nm_s_rad[j] = 4.0;
    command.q_des_rad[j] = hal.q_rad[j] + 0.01;
    command.qd_des_rad_s[j] = hal.qd_rad_s[j] + (j < 6 ? 0.25 : -0.25);
  }
  return command;
}

TEST(RunEvaluatorTorque, FeedbackRatioOfAHandMadeCommandWhateverTheArrivalOrder) {
  for (bool command_first : {false, true}) {
    SCOPED_TRACE(command_first ? "command before hal/state" : "hal/state before command");
    auto run = evaluator();
    run->add_truth(standing(0));
    for (std::uint64_t k = 0; k < 1000; ++k) {
      const HalState hal = hal_state(k);
      JointCommand command = impedance_command(hal);
      if (k < 500) command.kp_Nm_rad *= 50.0;  // before settle_s: not judged
      if (command_first) run->add_command(command);
      if (k % 3 == 0) run->add_grf(solved_grf(k));  // the third stream of the tick, before or after
      run->add_hal(hal);
      if (k % 3 == 1) run->add_grf(solved_grf(k));
      if (!command_first) run->add_command(command);
      if (k % 3 == 2) run->add_grf(solved_grf(k));
    }
    const Summary s = run->summary();
    EXPECT_EQ(s.feedback_ticks, 500u);
    EXPECT_NEAR(s.feedback_ratio, 1.0 / 11.0, 1e-12);
    EXPECT_NEAR(s.joint_feedback_ratio, 1.0 / 11.0, 1e-12);
    EXPECT_EQ(s.swing_feedback_ratio, 0.0);
    // LF and RF (joints 0..5) carry all the feedback, 2 N m per joint: 6 / (30 + 6) per leg.
    for (std::size_t leg = 0; leg < kNumLegs; ++leg) EXPECT_NEAR(s.feedback_ratio_per_leg[leg], leg < 2 ? 1.0 / 6.0 : 0.0, 1e-12);
  }
}

TEST(RunEvaluatorTorque, PureTorqueCommandsHaveNoFeedback) {
  auto run = evaluator(0.0);
  run->add_truth(standing(0));
  for (std::uint64_t k = 0; k < 100; ++k) {
    HalState hal = hal_state(k);
    JointCommand command;
    command.tick = k;
    command.tau_ff_Nm.setConstant(5.0);
    run->add_hal(hal);
    run->add_command(command);
    run->add_grf(solved_grf(k));
  }
  EXPECT_EQ(run->summary().feedback_ratio, 0.0);
  EXPECT_EQ(run->summary().feedback_ticks, 100u);
}

// A swing leg's Cartesian impedance is feedback although it travels in the feed-forward torque:
// LF swings with τ_ff = 30 N m per joint of which 20 N m impedance; the other legs stand on 10 N m
// of pure feed-forward. Over all legs: 3·20 / (3·10 + 3·20 + 9·10) = 60 / 180.
TEST(RunEvaluatorTorque, SwingLegImpedanceCountsAsFeedbackAndPerLeg) {
  auto run = evaluator(0.0);
  run->add_truth(standing(0));
  for (std::uint64_t k = 0; k < 200; ++k) {
    const HalState hal = hal_state(k);
    JointCommand command;
    command.tick = k;
    command.tau_ff_Nm.setConstant(10.0);
    command.tau_ff_Nm.head<3>().setConstant(30.0);
    GrfReport grf = solved_grf(k);
    grf.stance[0] = false;
    grf.feedback_torque_Nm.head<3>().setConstant(20.0);
    run->add_grf(grf);
    run->add_command(command);
    run->add_hal(hal);
  }
  const Summary s = run->summary();
  EXPECT_EQ(s.feedback_ticks, 200u);
  EXPECT_NEAR(s.feedback_ratio, 60.0 / 180.0, 1e-12);
  EXPECT_EQ(s.joint_feedback_ratio, 0.0);
  EXPECT_NEAR(s.swing_feedback_ratio, 60.0 / 180.0, 1e-12);
  EXPECT_NEAR(s.feedback_ratio_per_leg[0], 60.0 / 90.0, 1e-12);  // 20 / (10 + 20) per joint
  EXPECT_EQ(s.feedback_ratio_per_leg[1], 0.0);
}

TEST(RunEvaluatorTorque, ACommandWithoutItsGrfReportIsNotCounted) {
  auto run = evaluator(0.0);
  run->add_truth(standing(0));
  for (std::uint64_t k = 0; k < 100; ++k) {
    const HalState hal = hal_state(k);
    run->add_hal(hal);
    run->add_command(impedance_command(hal));
    if (k >= 40) run->add_grf(solved_grf(k));
  }
  EXPECT_EQ(run->summary().feedback_ticks, 60u);
}

// ---------------------------------------------------------------- actual forces in the cones

// A 50° wall: its unit normal and a unit tangent, for forces built on the cone's edge.
const Eigen::Vector3d kWallNormal{0.0, std::sin(50.0 * kDeg), std::cos(50.0 * kDeg)};
const Eigen::Vector3d kWallTangent = kWallNormal.cross(Eigen::Vector3d::UnitX()).normalized();

// Every foot on the wall, pressing with f_n = 200 N and |f_t| = ratio · f_n (true μ 0.7).
GroundTruth on_wall(std::uint64_t tick, double ratio, double f_n = 200.0) {
  GroundTruth truth = standing(tick);
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    truth.n_contact_W[i] = kWallNormal;
    truth.mu_contact[i] = 0.7;
    truth.f_W[i] = f_n * kWallNormal + ratio * f_n * kWallTangent;
  }
  return truth;
}

TEST(RunEvaluatorCone, AForceOnTheControllersConeEdgeIsInsideJustBeyondItIsOutside) {
  struct Case {
    double ratio, in_controller, in_true;
  };
  for (const Case c : {Case{0.5, 100.0, 100.0}, Case{0.5 + 1e-6, 0.0, 100.0}, Case{0.7, 0.0, 100.0},
                       Case{0.72, 0.0, 0.0}}) {
    SCOPED_TRACE(c.ratio);
    auto run = evaluator();
    for (std::uint64_t k = 0; k < 1000; ++k) {
      run->add_reference(stand_reference(k));
      run->add_truth(on_wall(k, c.ratio));
    }
    const Summary s = run->summary();
    EXPECT_EQ(s.actual_grf.contacts, 4u * 500u);  // judged ticks 500..999, four feet
    EXPECT_NEAR(s.actual_grf.in_controller_cone_percent, c.in_controller, 1e-12);
    EXPECT_NEAR(s.actual_grf.in_true_cone_percent, c.in_true, 1e-12);
    EXPECT_NEAR(s.actual_grf.max_friction_ratio, c.ratio, 1e-9);
    EXPECT_EQ(s.mu_controller_min, 0.5);
    EXPECT_EQ(s.mu_true_max, 0.7);
  }
}

TEST(RunEvaluatorCone, OnlyLoadedJudgedNonIdleContactsCountAndTheWorstIsNamed) {
  auto run = evaluator();
  for (std::uint64_t k = 0; k < 1000; ++k) {
    PlannerReference reference = stand_reference(k);
    if (k >= 900) reference.mode = PlannerMode::kIdle;  // the controller is not running: not counted
    GroundTruth truth = on_wall(k, 0.3);
    truth.f_W[3] = 15.0 * kWallNormal + 15.0 * kWallTangent;  // 15 N < loaded_force_N: not counted
    truth.foot_contact[2] = k % 2 == 0;                           // in the air every other tick
    if (k == 700) truth.f_W[1] = 100.0 * kWallNormal + 60.0 * kWallTangent;  // the worst: 0.6
    if (k == 100) truth.f_W[0] = 100.0 * kWallNormal + 90.0 * kWallTangent;  // before settle_s
    run->add_truth(truth);
    run->add_reference(reference);
  }
  const Summary s = run->summary();
  EXPECT_EQ(s.actual_grf.contacts, 400u * 2u + 200u);  // LF, RF on 500..899, LH on half of them
  EXPECT_NEAR(s.actual_grf.in_controller_cone_percent, 100.0 * 999.0 / 1000.0, 1e-12);
  EXPECT_NEAR(s.actual_grf.max_friction_ratio, 0.6, 1e-9);
  EXPECT_EQ(s.actual_grf.max_friction_ratio_foot, "RF");
  EXPECT_NEAR(s.actual_grf.max_friction_ratio_at_s, 0.7, 1e-12);
}

TEST(RunEvaluatorCone, DesiredForcesAreJudgedInTheTrueConeWhateverTheArrivalOrder) {
  for (int order = 0; order < 3; ++order) {
    SCOPED_TRACE(order);
    auto run = evaluator();
    for (std::uint64_t k = 0; k < 1000; ++k) {
      GrfReport grf = solved_grf(k);
      for (std::size_t i = 0; i < kNumLegs; ++i) grf.f_W[i] = 200.0 * kWallNormal + 120.0 * kWallTangent;  // 0.6
      grf.stance[3] = false;  // not a stance foot of the QP: not counted
      const auto add = [&](int which) {
        if (which == 0) run->add_grf(grf);
        if (which == 1) run->add_truth(on_wall(k, 0.2));
        if (which == 2) run->add_reference(stand_reference(k));
      };
      for (int i = 0; i < 3; ++i) add((i + order) % 3);
    }
    const Summary s = run->summary();
    EXPECT_EQ(s.desired_grf.contacts, 3u * 500u);
    EXPECT_EQ(s.desired_grf.in_controller_cone_percent, 0.0);
    EXPECT_EQ(s.desired_grf.in_true_cone_percent, 100.0);
    EXPECT_NEAR(s.desired_grf.max_friction_ratio, 0.6, 1e-9);
    EXPECT_EQ(s.actual_grf.in_controller_cone_percent, 100.0);
  }
}

// ---------------------------------------------------------------- force tracking

TEST(RunEvaluatorForceTracking, ActualOfTheNextTickMinusDesiredPerFootAndAxis) {
  auto run = evaluator();
  for (std::uint64_t k = 0; k < 1000; ++k) {
    GroundTruth truth = standing(k);
    // The plant answers the command of tick k-1: its desired force plus an error of ±3 N in x
    // (alternating) on LF, and 5 N in z on RF from tick 800 on.
    const double e_x = (k % 2 == 0 ? 3.0 : -3.0);
    truth.f_W[0] = Eigen::Vector3d(10.0 + e_x, 0.0, 180.0);
    truth.f_W[1] = Eigen::Vector3d(0.0, 0.0, 180.0 + (k >= 801 ? 5.0 : 0.0));
    truth.foot_contact[3] = false;  // RH in the air: actual 0
    run->add_truth(truth);
    GrfReport grf = solved_grf(k);
    for (std::size_t i = 0; i < kNumLegs; ++i) grf.f_W[i] = Eigen::Vector3d(0.0, 0.0, 180.0);
    grf.f_W[0].x() = 10.0;
    grf.stance[2] = false;
    run->add_grf(grf);
  }
  const Summary s = run->summary();
  EXPECT_EQ(s.force_tracking_samples, 3u * 499u);  // judged ticks 500..998 have their tick k+1
  EXPECT_NEAR(s.force_error_rms_N[0].x(), 3.0, 1e-12);
  EXPECT_NEAR(s.force_error_max_N[0].x(), 3.0, 1e-12);
  EXPECT_NEAR(s.force_error_rms_N[1].z(), 5.0 * std::sqrt(199.0 / 499.0), 1e-9);  // grf ticks 800..998 of 500..998
  EXPECT_NEAR(s.force_error_max_N[1].z(), 5.0, 1e-12);
  EXPECT_EQ(s.force_error_rms_N[2].norm(), 0.0);  // not a stance foot of the QP
  EXPECT_NEAR(s.force_error_max_N[3].z(), 180.0, 1e-12);
}

// ---------------------------------------------------------------- slip from the first touch-down

TEST(RunEvaluatorSlip, TheStartUpSlideIsReportedOnItsOwnAndCountsFromTouchDown) {
  auto run = evaluator(1.0);
  for (std::uint64_t k = 0; k < 2000; ++k) {
    GroundTruth truth = standing(k);
    if (k < 400) truth.v_slip_W[2] = Eigen::Vector3d(0.0, -0.1, 0.0);  // LH slides 40 mm at the start
    run->add_truth(truth);
  }
  const Summary s = run->summary();
  EXPECT_NEAR(s.settle_slip_m, 0.04, 1e-12);
  EXPECT_EQ(s.settle_slip_foot, "LH");
  EXPECT_EQ(s.max_stance_slip_m, 0.0);  // judged only after settle_s, as before
  EXPECT_NEAR(s.max_stance_slip_from_touchdown_m, 0.04, 1e-12);
  EXPECT_NEAR(s.max_stance_drift_path_m, 0.04, 1e-12);
}

TEST(RunEvaluatorSlip, BackAndForthCreepCancelsInTheNetSlipButNotInTheDriftPath) {
  auto run = evaluator(0.0);
  for (std::uint64_t k = 0; k < 1000; ++k) {
    GroundTruth truth = standing(k);
    truth.v_slip_W[1] = Eigen::Vector3d((k / 100) % 2 == 0 ? 0.01 : -0.01, 0.0, 0.0);  // ±1 mm per 100 ticks
    run->add_truth(truth);
  }
  const Summary s = run->summary();
  EXPECT_NEAR(s.max_stance_slip_m, 0.0, 1e-12);
  EXPECT_NEAR(s.max_stance_slip_from_touchdown_m, 0.0, 1e-12);
  EXPECT_NEAR(s.max_stance_drift_path_m, 0.01, 1e-12);
  EXPECT_EQ(s.max_drift_foot, "RF");
}

TEST(RunEvaluatorTorque, LatencyIsCommandReceiveMinusStateReceiveOfTheSameTick) {
  auto run = evaluator(0.0);
  run->add_truth(standing(0));
  for (std::uint64_t k = 0; k < 100; ++k) {
    const std::int64_t state_ns = 1'000'000 * static_cast<std::int64_t>(k);
    run->add_hal(hal_state(k), state_ns);
    JointCommand command = impedance_command(hal_state(k));
    run->add_command(command, state_ns + 1000 * static_cast<std::int64_t>(k + 1));  // k+1 µs
  }
  run->add_command(impedance_command(hal_state(7000)), 5);  // no hal/state of that tick: no latency
  JointCommand untimed = impedance_command(hal_state(100));
  run->add_hal(hal_state(100));                              // no receive time: no latency
  run->add_command(untimed, 123);
  const Percentiles latency = run->summary().latency_us;
  EXPECT_EQ(latency.samples, 100u);
  EXPECT_NEAR(latency.median, 50.0, 1e-9);
  EXPECT_NEAR(latency.p99, 99.0, 1e-9);
  EXPECT_NEAR(latency.max, 100.0, 1e-9);
  EXPECT_EQ(run->summary().deadline_misses, 0u) << "every command came within the 1 ms period";
}

TEST(RunEvaluatorTorque, CommandsLaterThanOnePeriodAreDeadlineMisses) {
  auto run = evaluator(0.0);  // 1 kHz
  run->add_truth(standing(0));
  for (std::uint64_t k = 0; k < 1000; ++k) {
    const std::int64_t state_ns = 1'000'000 * static_cast<std::int64_t>(k);
    run->add_hal(hal_state(k), state_ns);
    // every 100th command 1.5 ms late, one exactly on the period (not a miss)
    const std::int64_t latency_ns = k % 100 == 7 ? 1'500'000 : (k == 500 ? 1'000'000 : 200'000);
    run->add_command(impedance_command(hal_state(k)), state_ns + latency_ns);
  }
  const Summary s = run->summary();
  EXPECT_EQ(s.deadline_misses, 10u);
  EXPECT_NEAR(s.latency_us.p999, 1500.0, 1e-9);
  EXPECT_NEAR(s.latency_us.p99, 1000.0, 1e-9);
}

// ---------------------------------------------------------------- percentiles

TEST(RunEvaluatorPercentiles, NearestRankMedianAndP99OfQpSolveTimes) {
  struct Case {
    int samples;
    double median, p99;
  };
  // Solve times 1..n µs fed in a scrambled order; nearest rank: the ⌈q n⌉-th smallest.
  for (const Case c : {Case{1, 1, 1}, Case{2, 1, 2}, Case{3, 2, 3}, Case{100, 50, 99}, Case{101, 51, 100},
                       Case{1000, 500, 990}, Case{250, 125, 248}}) {
    SCOPED_TRACE(c.samples);
    auto run = evaluator(0.0);
    run->add_truth(standing(0));
    for (int i = 0; i < c.samples; ++i) {
      GrfReport grf = solved_grf(static_cast<std::uint64_t>(i));
      grf.qp_solve_time_us = static_cast<double>((i * 37) % c.samples + 1);  // 37 is prime to every n above
      run->add_grf(grf);
    }
    const Percentiles p = run->summary().qp_solve_time_us;
    EXPECT_EQ(p.samples, static_cast<std::uint64_t>(c.samples));
    EXPECT_EQ(p.median, c.median);
    EXPECT_EQ(p.p99, c.p99);
    EXPECT_EQ(p.max, static_cast<double>(c.samples));
  }
}

TEST(RunEvaluatorPercentiles, NoSamplesGiveZeros) {
  const Summary s = evaluator()->summary();
  EXPECT_EQ(s.qp_solve_time_us.samples, 0u);
  EXPECT_EQ(s.qp_solve_time_us.median, 0.0);
  EXPECT_EQ(s.latency_us.p99, 0.0);
  EXPECT_EQ(s.grf_inside_percent, 0.0);
  EXPECT_FALSE(s.has_estimator);
  EXPECT_EQ(s.final_planner_mode, "none");
}

// ---------------------------------------------------------------- estimator

struct Walk {
  // The robot walks 1 m along x over 2 s; the estimate is the truth plus what `error` adds.
  std::function<void(std::uint64_t, BaseState&)> error;
};

Summary estimated_run(const Walk& walk, bool estimates_first) {
  auto run = evaluator();
  for (std::uint64_t k = 0; k < 2001; ++k) {
    GroundTruth truth = standing(k);
    const double t = static_cast<double>(k) / kRate;
    truth.p_WC.x() += 0.5 * t;
    truth.p_WB.x() += 0.5 * t;
    truth.v_WB = Eigen::Vector3d(0.5, 0.0, 0.0);
    truth.q_WB = Eigen::AngleAxisd(0.3 * t, Eigen::Vector3d::UnitZ());  // turning: yaw is no roll/pitch error
    BaseState estimate = base_state_from_ground_truth(truth);
    walk.error(k, estimate);
    if (estimates_first) run->add_estimate(estimate);
    run->add_truth(truth);
    if (!estimates_first) run->add_estimate(estimate);
  }
  return run->summary();
}

TEST(RunEvaluatorEstimator, ConstantOffsetsGiveTheirSizeAndNoDrift) {
  const Walk offset{[](std::uint64_t k, BaseState& e) {
    if (k < 100) {  // not converged yet: wildly off, ignored
      e.status = EstimatorStatus::kNotConverged;
      e.p_WB += Eigen::Vector3d(3.0, 3.0, 3.0);
      e.v_WB += Eigen::Vector3d(3.0, 0.0, 0.0);
      return;
    }
    e.p_WB += Eigen::Vector3d(0.01, -0.02, 0.005);
    e.v_WB += Eigen::Vector3d(0.012, 0.0, -0.016);                    // |Δv| = 0.02 m/s
    e.q_WB = e.q_WB * Eigen::AngleAxisd(0.3 * kDeg, Eigen::Vector3d::UnitX()) *
             Eigen::AngleAxisd(5.0 * kDeg, Eigen::Vector3d::UnitZ());  // 0.3° roll, 5° yaw
  }};
  for (bool estimates_first : {false, true}) {
    SCOPED_TRACE(estimates_first);
    const Summary s = estimated_run(offset, estimates_first);
    EXPECT_TRUE(s.has_estimator);
    EXPECT_EQ(s.estimator_ticks, 1901u);
    EXPECT_NEAR(s.velocity_rmse_m_s, 0.02, 1e-12);
    // Positions are compared in the estimator's frame, aligned at its first converged tick: a
    // constant offset is no height error and no drift.
    EXPECT_NEAR(s.max_height_error_m, 0.0, 1e-12);
    EXPECT_NEAR(s.max_roll_pitch_error_deg, 0.3, 1e-9);
    EXPECT_NEAR(s.horizontal_drift_m, 0.0, 1e-12);
    EXPECT_NEAR(s.distance_m, 1.0, 1e-12);
  }
}

TEST(RunEvaluatorEstimator, LinearDriftIsTheChangeOfTheHorizontalErrorSinceConvergence) {
  // From its convergence at tick 200 the estimate drifts 6 mm along x and 8 mm along y by the
  // end (10 mm over 1 m walked: 1 %); its height error grows to 3 mm.
  const Walk drift{[](std::uint64_t k, BaseState& e) {
    e.p_WB += Eigen::Vector3d(0.02, 0.0, 0.0);  // constant part: not drift
    if (k < 200) {
      e.status = EstimatorStatus::kNotConverged;
      return;
    }
    const double s = static_cast<double>(k - 200) / 1800.0;
    e.p_WB += Eigen::Vector3d(0.006, 0.008, -0.003) * s;
    e.status = k % 2 == 0 ? EstimatorStatus::kOk : EstimatorStatus::kDegraded;
  }};
  const Summary s = estimated_run(drift, false);
  EXPECT_NEAR(s.horizontal_drift_m, 0.010, 1e-12);
  EXPECT_NEAR(s.horizontal_drift_percent, 1.0, 1e-9);
  EXPECT_NEAR(s.max_height_error_m, 0.003, 1e-12);
  EXPECT_NEAR(s.velocity_rmse_m_s, 0.0, 1e-12);
  EXPECT_NEAR(s.max_roll_pitch_error_deg, 0.0, 1e-6);
  EXPECT_EQ(s.estimator_ticks, 1801u);
}

TEST(RunEvaluatorEstimator, NeverConvergedMeansEstimatorPresentButNoFigures) {
  const Summary s = estimated_run(
      {[](std::uint64_t, BaseState& e) {
        e.status = EstimatorStatus::kNotConverged;
        e.p_WB.z() += 1.0;
      }},
      false);
  EXPECT_TRUE(s.has_estimator);
  EXPECT_EQ(s.estimator_ticks, 0u);
  EXPECT_EQ(s.max_height_error_m, 0.0);
}

// ---------------------------------------------------------------- JSON and configuration

// One stream touching every figure: truth, references, GRFs, commands, estimates.
std::unique_ptr<RunEvaluator> full_run(double slip_m_s) {
  auto run = evaluator();
  for (std::uint64_t k = 0; k < 1500; ++k) {
    GroundTruth truth = standing(k);
    truth.foot_contact[0] = k < 400 || k >= 500;  // LF's judged phase starts at 0.5 s
    truth.v_slip_W[0] = Eigen::Vector3d(slip_m_s, 0.0, 0.0);
    const HalState hal = hal_state(k);
    run->add_hal(hal, static_cast<std::int64_t>(k) * 1'000'000);
    run->add_reference(offset_reference(k));
    run->add_truth(truth);
    BaseState estimate = base_state_from_ground_truth(truth);
    estimate.p_WB.z() += 0.001 * static_cast<double>(k % 3);
    run->add_estimate(estimate);
    run->add_command(impedance_command(hal), static_cast<std::int64_t>(k) * 1'000'000 + 100'000 + static_cast<std::int64_t>(k % 13) * 1000);
    run->add_grf(solved_grf(k, 5.0 + static_cast<double>(k % 11)));
  }
  return run;
}

TEST(RunEvaluatorJson, IdenticalStreamsGiveIdenticalText) {
  const std::string a = to_json(full_run(0.001)->summary());
  const std::string b = to_json(full_run(0.001)->summary());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, to_json(full_run(0.0011)->summary()));
  // A JSON object, one key per line in the documented order, ending with a newline.
  EXPECT_EQ(a.front(), '{');
  EXPECT_EQ(a.substr(a.size() - 2), "}\n");
  EXPECT_NE(a.find("\"ticks\": 1500,\n"), std::string::npos);
  EXPECT_NE(a.find("\"fell\": false,\n"), std::string::npos);
  EXPECT_NE(a.find("\"max_stance_slip_m\": 0.0010000,\n"), std::string::npos);
  EXPECT_NE(a.find("\"max_slip_foot\": \"LF\",\n"), std::string::npos);
  EXPECT_NE(a.find("\"feedback_ratio\": 0.09091,\n"), std::string::npos);
  EXPECT_NE(a.find("\"grf_inside_percent\": 100.0000,\n"), std::string::npos);
  EXPECT_NE(a.find("\"latency_hal_state_to_wbc_command_us\": {\"samples\": 1500, \"median\": 106.000"),
            std::string::npos);
  EXPECT_LT(a.find("\"ticks\""), a.find("\"sim_time_s\""));
  EXPECT_LT(a.find("\"feedback_ratio\""), a.find("\"qp_solve_time_us\""));
}

TEST(RunEvaluatorJson, NonFiniteFiguresPrintAsNull) {
  Summary s;
  s.min_friction_margin_N = std::numeric_limits<double>::infinity();
  s.distance_m = std::numeric_limits<double>::quiet_NaN();
  const std::string json = to_json(s);
  EXPECT_NE(json.find("\"min_friction_margin_N\": null,"), std::string::npos);
  EXPECT_NE(json.find("\"distance_m\": null,"), std::string::npos);
}

TEST(RunEvaluatorJson, AnInvalidSampleMakesTheRunNotFinite) {
  auto run = full_run(0.0);
  EXPECT_TRUE(run->summary().finite);
  run->add_invalid();
  EXPECT_FALSE(run->summary().finite);
  EXPECT_NE(to_json(run->summary()).find("\"finite\": false,"), std::string::npos);
}

TEST(RunEvaluatorConfig, RejectsNonPositiveRatesAndLimits) {
  for (auto edit : std::initializer_list<std::function<void(EvaluationConfig&)>>{
           [](EvaluationConfig& c) { c.rate_hz = 0.0; }, [](EvaluationConfig& c) { c.settle_s = -1.0; },
           [](EvaluationConfig& c) { c.fall_tilt_deg = std::numeric_limits<double>::quiet_NaN(); },
           [](EvaluationConfig& c) { c.fall_drop_m = -0.1; }}) {
    EvaluationConfig c = config();
    edit(c);
    EXPECT_THROW((void)std::make_unique<RunEvaluator>(c), std::invalid_argument);
  }
}

}  // namespace
}  // namespace groove::evaluation
