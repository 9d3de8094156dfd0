// The estimator on synthetic data: HyQ's kinematics driven along a known base trajectory with
// the feet on the ground (rolling as the legs turn over them, or sliding when a test says so) or
// in the air, joint angles from the closed-form leg IK, joint torques of the weight the stance feet
// carry, and sensors with the bias and noise of deploy/config/bridge.yaml's recommended values.
// The figures are those of Step 7 (velocity RMSE ≤ 0.02 m/s, height error ≤ 1 cm, roll/pitch error
// ≤ 0.5°, horizontal drift ≤ 2 % of the distance), computed as components/evaluation does: from the
// first converged tick, positions after removing the error of that tick.
#include "groove/estimation/base_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "groove/model/kinematics.hpp"
#include "groove/model/leg_ik.hpp"
#include "groove/model/rnea.hpp"
#include "groove/model/urdf.hpp"
#include "groove/testing/allocation_counter.hpp"

namespace groove::estimation {
namespace {

const std::string kUrdf = std::string(GROOVE_SOURCE_DIR) + "/hal/hyq/hyq.urdf";
const std::string kJointMap = std::string(GROOVE_SOURCE_DIR) + "/hal/hyq/hyq_joint_map.yaml";
constexpr double kDt = 1e-3;
constexpr double kFootRadius = 0.02175;  // hal/hyq/hyq.urdf
constexpr double kStandHeight = 0.58;
const double kDeg = M_PI / 180.0;

Eigen::Matrix3d rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d exp_rotation(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  return angle < 1e-15 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
}

// Sensor errors: y = x + bias + σ n (hal/sim/include/groove/sim/sensor_model.hpp), σ per sample at
// 1 kHz. The defaults are the values recommended for deploy/config/bridge.yaml (README of
// components/estimation explains them).
struct SensorNoise {
  double q_rad = 3e-5;
  double qd_rad_s = 0.02;
  double tau_Nm = 0.5;
  double tau_bias_Nm = 0.3;
  Eigen::Vector3d orientation_bias_rad{-0.0015, -0.002, 0.005};
  double orientation_rad = 5e-4;
  Eigen::Vector3d gyro_bias_rad_s{5e-4, -4e-4, 3e-4};
  double gyro_rad_s = 1.1e-4;
  Eigen::Vector3d accel_bias_m_s2{0.02, -0.015, 0.03};
  double accel_m_s2 = 0.04;

  static SensorNoise none() {
    SensorNoise noise;
    noise.q_rad = noise.qd_rad_s = noise.tau_Nm = noise.tau_bias_Nm = 0.0;
    noise.orientation_rad = noise.gyro_rad_s = noise.accel_m_s2 = 0.0;
    noise.orientation_bias_rad.setZero();
    noise.gyro_bias_rad_s.setZero();
    noise.accel_bias_m_s2.setZero();
    return noise;
  }
};

struct BasePose {
  Eigen::Vector3d p{0.0, 0.0, kStandHeight};
  Eigen::Matrix3d R{Eigen::Matrix3d::Identity()};
};

// What a test prescribes.
struct Scenario {
  double duration_s = 5.0;
  std::function<BasePose(double)> base = [](double) { return BasePose{}; };
  std::function<bool(Leg, double)> stance = [](Leg, double) { return true; };
  // A foot that slides (or swings) moves by this on top of rolling, world [m], as a function of t.
  std::function<Eigen::Vector3d(Leg, double)> foot_offset = [](Leg, double) { return Eigen::Vector3d::Zero(); };
  // Swing feet: the foothold of each swing (world), from the lift-off position.
  std::function<Eigen::Vector3d(Leg, double, const Eigen::Vector3d&)> swing = nullptr;
  FootPositions n_W{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(),
                    Eigen::Vector3d::UnitZ()};
  SensorNoise noise{};
};

// The robot's motion tick by tick: base along the scenario's trajectory, stance feet rolling
// without slip (the centre moves with ω_lower_leg × r n) plus the scenario's offsets, then the
// sensor readings of every tick.
class SyntheticRun {
 public:
  SyntheticRun(const model::Model& model, const model::JointMap& map, Scenario scenario)
      : model_(model), map_(map), ik_(model, map), data_(model), q_(model.nq()), J_(model::Matrix3Xd::Zero(3, model.nv())),
        scenario_(std::move(scenario)) {
    const int ticks = static_cast<int>(std::lround(scenario_.duration_s / kDt)) + 2;
    FootPositions p_WF{};
    std::array<Eigen::Matrix3d, kNumLegs> R_lower_prev{};
    std::array<Eigen::Vector3d, kNumLegs> lift_off{};
    std::array<bool, kNumLegs> was_stance{};
    const BasePose start = scenario_.base(0.0);
    for (const Leg leg : kLegs) {
      const auto i = static_cast<std::size_t>(index(leg));
      // Nominal stance (FACTS §5.1), the foot centre one radius above the ground.
      p_WF[i] = start.p + start.R * Eigen::Vector3d(is_front(leg) ? 0.3674 : -0.3674, is_left(leg) ? 0.3233 : -0.3233,
                                                    -(kStandHeight - kFootRadius));
      was_stance[i] = true;
    }
    for (int k = 0; k < ticks; ++k) {
      const double t = k * kDt;
      const BasePose base = scenario_.base(t);
      for (const Leg leg : kLegs) {
        const auto i = static_cast<std::size_t>(index(leg));
        const bool stance = scenario_.stance(leg, t);
        if (k > 0 && stance && was_stance[i]) {
          const Eigen::Vector3d w_lower_W = rotation_vector(R_lower_[k - 1][i] * R_lower_prev[i].transpose()) / kDt;
          p_WF[i] += w_lower_W.cross(kFootRadius * scenario_.n_W[i]) * kDt;
        }
        if (!stance && was_stance[i]) lift_off[i] = p_WF[i];
        if (!stance && scenario_.swing) p_WF[i] = scenario_.swing(leg, t, lift_off[i]);
        if (k > 0) p_WF[i] += scenario_.foot_offset(leg, t) - scenario_.foot_offset(leg, t - kDt);
        was_stance[i] = stance;
        if (k > 0) R_lower_prev[i] = R_lower_[k - 1][i];
      }
      JointVector q;
      for (const Leg leg : kLegs) {
        const auto i = static_cast<std::size_t>(index(leg));
        const auto result = ik_.solve(leg, base.R.transpose() * (p_WF[i] - base.p), model::kInwardKnees[i]);
        EXPECT_EQ(result.status, model::IkStatus::kOk) << "leg " << i << " at t " << t;
        q.segment<3>(index(leg) * kJointsPerLeg) = result.q;
      }
      q_rad_.push_back(q);
      base_.push_back(base);
      set_configuration(base, q);
      model::forward_kinematics(model_, data_, q_);
      std::array<Eigen::Matrix3d, kNumLegs> R_lower{};
      for (const Leg leg : kLegs) {
        R_lower[static_cast<std::size_t>(index(leg))] = model::frame_pose(model_, data_, map_.foot_frame(leg)).R;
      }
      R_lower_.push_back(R_lower);
      if (k == 0) R_lower_prev = R_lower;
    }
  }

  int ticks() const { return static_cast<int>(q_rad_.size()) - 2; }
  double time(int k) const { return k * kDt; }
  const BasePose& base(int k) const { return base_[static_cast<std::size_t>(k)]; }

  Eigen::Vector3d base_velocity(int k) const {
    return (scenario_.base(time(k) + 1e-5).p - scenario_.base(time(k) - 1e-5).p) / 2e-5;
  }

  ContactSchedule schedule(int k) const {
    ContactSchedule schedule;
    for (const Leg leg : kLegs) schedule.stance[static_cast<std::size_t>(index(leg))] = scenario_.stance(leg, time(k));
    schedule.n_W = scenario_.n_W;
    return schedule;
  }

  // The sensor readings of tick k (k ≥ 1).
  HalState reading(int k) {
    const auto at = [&](int j) { return static_cast<std::size_t>(j); };
    const double t = time(k), h = 1e-5;
    const BasePose base = base_[at(k)];
    const Eigen::Vector3d a_W =
        (scenario_.base(t + h).p - 2.0 * base.p + scenario_.base(t - h).p) / (h * h);
    const Eigen::Vector3d w_B = rotation_vector(scenario_.base(t - h).R.transpose() * scenario_.base(t + h).R) / (2 * h);
    const SensorNoise& noise = scenario_.noise;
    HalState hal;
    hal.tick = static_cast<std::uint64_t>(k);
    hal.stamp_ns = static_cast<std::int64_t>(k) * 1000000;
    const JointVector& q = q_rad_[at(k)];
    const JointVector qd = (q_rad_[at(k + 1)] - q_rad_[at(k - 1)]) / (2 * kDt);
    for (int j = 0; j < kNumJoints; ++j) {
      hal.q_rad[j] = q[j] + noise.q_rad * normal_(rng_);
      hal.qd_rad_s[j] = qd[j] + noise.qd_rad_s * normal_(rng_);
    }
    hal.imu.q_WI =
        Eigen::Quaterniond(base.R * exp_rotation(noise.orientation_bias_rad + noise.orientation_rad * gaussian()));
    hal.imu.w_I = w_B + noise.gyro_bias_rad_s + noise.gyro_rad_s * gaussian();
    hal.imu.specific_force_I =
        base.R.transpose() * (a_W + Eigen::Vector3d(0, 0, 9.81)) + noise.accel_bias_m_s2 + noise.accel_m_s2 * gaussian();
    // The stance feet share the weight, straight up: τ = g(q) − Jᵀ f.
    set_configuration(base, q);
    const JointVector g = map_.velocities(model::generalized_gravity(model_, data_, q_));
    model::forward_kinematics(model_, data_, q_);
    int stance_feet = 0;
    for (const Leg leg : kLegs) stance_feet += scenario_.stance(leg, t) ? 1 : 0;
    for (const Leg leg : kLegs) {
      const bool stance = scenario_.stance(leg, t);
      const Eigen::Vector3d f(0.0, 0.0, stance ? model_.total_mass() * 9.81 / stance_feet : 0.0);
      const int frame = map_.foot_frame(leg);
      const Eigen::Vector3d p = model::frame_pose(model_, data_, frame).p;
      model::point_jacobian(model_, data_, model_.frames()[static_cast<std::size_t>(frame)].body, p, J_);
      for (int j = 0; j < kJointsPerLeg; ++j) {
        const int slot = index(leg) * kJointsPerLeg + j;
        hal.tau_measured_Nm[slot] =
            g[slot] - J_.col(map_.idx_v(slot)).dot(f) + noise.tau_bias_Nm + noise.tau_Nm * normal_(rng_);
      }
    }
    return hal;
  }

 private:
  void set_configuration(const BasePose& base, const JointVector& q) {
    q_.head<3>() = base.p;
    const Eigen::Quaterniond quat(base.R);
    q_.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
    map_.set_positions(q, q_);
  }
  Eigen::Vector3d gaussian() { return {normal_(rng_), normal_(rng_), normal_(rng_)}; }

  const model::Model& model_;
  const model::JointMap& map_;
  model::LegIk ik_;
  model::Data data_;
  Eigen::VectorXd q_;
  model::Matrix3Xd J_;
  Scenario scenario_;
  std::vector<JointVector> q_rad_;
  std::vector<BasePose> base_;
  std::vector<std::array<Eigen::Matrix3d, kNumLegs>> R_lower_;
  std::mt19937_64 rng_{42};
  std::normal_distribution<double> normal_{0.0, 1.0};
};

// The Step 7 figures of a run, as components/evaluation computes them.
struct Figures {
  double velocity_rmse_m_s = 0.0;
  double max_height_error_m = 0.0;
  double max_roll_pitch_error_rad = 0.0;
  double horizontal_drift_m = 0.0;
  double max_position_error_m = 0.0;
  double distance_m = 0.0;
  int slipping_ticks[kNumLegs] = {0, 0, 0, 0};
  bool finite = true;
};

class BaseEstimatorTest : public ::testing::Test {
 protected:
  BaseEstimatorTest() : model_(model::load_urdf(kUrdf)), spec_(model::load_joint_map(kJointMap)), map_(model_, spec_) {}

  EstimatorConfig config() const {
    EstimatorConfig config;
    config.initial_base_position_W = Eigen::Vector3d(0.0, 0.0, kStandHeight);
    return config;
  }

  // Runs the estimator over the scenario; `observe` sees every tick.
  Figures run(const Scenario& scenario, const std::function<void(int, const BaseEstimator&)>& observe = nullptr) {
    SyntheticRun synthetic(model_, map_, scenario);
    BaseEstimator estimator(model_, spec_, config());
    Figures figures;
    Eigen::Vector3d first_error = Eigen::Vector3d::Zero(), last_error = Eigen::Vector3d::Zero();
    bool converged = false;
    double velocity_sq = 0.0;
    int samples = 0;
    for (int k = 1; k < synthetic.ticks(); ++k) {
      const ContactSchedule schedule = synthetic.schedule(k - 1);
      const BaseState& state = estimator.step(synthetic.reading(k), &schedule);
      if (observe) observe(k, estimator);
      figures.finite = figures.finite && state.p_WB.allFinite() && state.v_WB.allFinite() && state.covariance.allFinite();
      if (state.status == EstimatorStatus::kNotConverged) continue;
      const BasePose& truth = synthetic.base(k);
      const Eigen::Vector3d error = state.p_WB - truth.p;
      if (!converged) first_error = error;
      converged = true;
      for (std::size_t i = 0; i < kNumLegs; ++i) figures.slipping_ticks[i] += estimator.slipping()[i] ? 1 : 0;
      last_error = error - first_error;
      velocity_sq += (state.v_WB - synthetic.base_velocity(k)).squaredNorm();
      figures.max_height_error_m = std::max(figures.max_height_error_m, std::abs(last_error.z()));
      figures.max_position_error_m = std::max(figures.max_position_error_m, last_error.norm());
      const Eigen::Vector3d up_est_B = state.q_WB.conjugate() * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d up_true_B = truth.R.transpose() * Eigen::Vector3d::UnitZ();
      figures.max_roll_pitch_error_rad =
          std::max(figures.max_roll_pitch_error_rad, std::atan2(up_est_B.cross(up_true_B).norm(), up_est_B.dot(up_true_B)));
      ++samples;
    }
    figures.velocity_rmse_m_s = std::sqrt(velocity_sq / std::max(samples, 1));
    figures.horizontal_drift_m = last_error.head<2>().norm();
    figures.distance_m = (synthetic.base(synthetic.ticks() - 1).p - synthetic.base(1).p).head<2>().norm();
    return figures;
  }

  void expect_step7_figures(const Figures& figures) {
    EXPECT_TRUE(figures.finite);
    EXPECT_LT(figures.velocity_rmse_m_s, 0.02);
    EXPECT_LT(figures.max_height_error_m, 0.01);
    EXPECT_LT(figures.max_roll_pitch_error_rad, 0.5 * kDeg);
  }

  model::Model model_;
  model::JointMapSpec spec_;
  model::JointMap map_;
};

TEST_F(BaseEstimatorTest, StationaryRobotWithBiasedImuConvergesToZeroVelocity) {
  // Biases far above the recommended ones (a MEMS IMU's turn-on biases); the IMU's attitude has a
  // heading offset only, so the accelerometer bias is what a still robot makes observable.
  Scenario scenario;
  scenario.duration_s = 6.0;
  scenario.noise.gyro_bias_rad_s = Eigen::Vector3d(0.01, -0.02, 0.005);
  scenario.noise.accel_bias_m_s2 = Eigen::Vector3d(0.05, -0.08, 0.1);
  scenario.noise.orientation_bias_rad = Eigen::Vector3d(0.0, 0.0, 0.3);
  SyntheticRun synthetic(model_, map_, scenario);
  BaseEstimator estimator(model_, spec_, config());
  EXPECT_EQ(estimator.state().status, EstimatorStatus::kNotConverged);
  double worst_late_speed = 0.0;
  for (int k = 1; k < synthetic.ticks(); ++k) {
    const ContactSchedule schedule = synthetic.schedule(k - 1);
    const BaseState& state = estimator.step(synthetic.reading(k), &schedule);
    ASSERT_NE(state.status, EstimatorStatus::kNotConverged);  // from the first reading on
    if (synthetic.time(k) > 3.0) worst_late_speed = std::max(worst_late_speed, state.v_WB.norm());
  }
  const BaseState& state = estimator.state();
  EXPECT_EQ(state.status, EstimatorStatus::kOk);
  EXPECT_LT(worst_late_speed, 5e-3);
  EXPECT_LT((state.p_WB - synthetic.base(1).p).norm(), 5e-3);
  EXPECT_LT((estimator.gyro_bias() - scenario.noise.gyro_bias_rad_s).norm(), 1e-3);
  EXPECT_LT((estimator.accel_bias() - scenario.noise.accel_bias_m_s2).norm(), 0.01);
  // The world heading is the robot's at start-up, whatever the IMU's.
  EXPECT_LT(Eigen::AngleAxisd(state.q_WB.toRotationMatrix() * synthetic.base(1).R.transpose()).angle(), 0.5 * kDeg);
  for (const double p : state.contact_probability) EXPECT_EQ(p, 1.0);
}

// HyQ's crawl (LH, LF, RH, RF), as a kinematic trajectory: 1 s standing, then three cycles of 4 s
// at 0.04 m/s, the base swaying ±3 cm sideways and ±8 mm up and down, rolling and pitching ±1.5°
// and turning slowly (±3°); each foot swings 0.6 s of its second, 8 cm high, to 16 cm ahead.
Scenario crawl() {
  constexpr double kStart = 1.0, kCycle = 4.0, kSpeed = 0.04, kSwing = 0.6;
  static constexpr std::array<double, kNumLegs> kSwingStart{1.4, 3.4, 0.4, 2.4};  // LF RF LH RH in a cycle
  Scenario scenario;
  scenario.duration_s = kStart + 3 * kCycle;
  scenario.base = [](double t) {
    BasePose pose;
    const double s = std::max(0.0, t - kStart), w = 2.0 * M_PI / kCycle;
    const double r = std::min(1.0, s), ramp = r * r * (3.0 - 2.0 * r);  // the sway grows in over a second, C¹
    // Forward with a smooth start: x = v (s − (1 − e^{−s/τ}) τ).
    const double tau = 0.5;
    pose.p += Eigen::Vector3d(kSpeed * (s - tau * (1.0 - std::exp(-s / tau))), 0.03 * ramp * std::sin(w * s),
                              0.008 * ramp * std::sin(2.0 * w * s));
    pose.R = rpy(1.5 * kDeg * ramp * std::sin(w * s), 1.5 * kDeg * ramp * std::cos(w * s),
                 3.0 * kDeg * ramp * std::sin(0.5 * w * s));
    return pose;
  };
  scenario.stance = [](Leg leg, double t) {
    if (t < kStart) return true;
    const double phase = std::fmod(t - kStart, kCycle);
    const double start = kSwingStart[static_cast<std::size_t>(index(leg))];
    return !(phase >= start && phase < start + kSwing);
  };
  scenario.swing = [](Leg leg, double t, const Eigen::Vector3d& lift_off) {
    const double phase = std::fmod(t - kStart, kCycle);
    const double s = (phase - kSwingStart[static_cast<std::size_t>(index(leg))]) / kSwing;  // 0 → 1
    const double blend = 0.5 * (1.0 - std::cos(M_PI * s));
    return Eigen::Vector3d(lift_off + Eigen::Vector3d(kSpeed * kCycle * blend, 0.0, 0.08 * std::sin(M_PI * s)));
  };
  return scenario;
}

TEST_F(BaseEstimatorTest, TracksACrawlWithSwayWithinTheStep7Figures) {
  const Scenario scenario = crawl();
  Figures figures = run(scenario);
  expect_step7_figures(figures);
  ASSERT_GT(figures.distance_m, 0.45);
  EXPECT_LT(figures.horizontal_drift_m, 0.02 * figures.distance_m);
}

TEST_F(BaseEstimatorTest, ARollingFootDoesNotBiasTheOdometry) {
  // The foot sphere rolls as the leg turns over it: the centre moves 2–3 % of the distance
  // walked. Without the contact-point velocity the estimate would come short by that much.
  Scenario scenario = crawl();
  scenario.noise = SensorNoise::none();
  Figures figures = run(scenario);
  EXPECT_LT(figures.horizontal_drift_m, 0.003 * figures.distance_m);
}

TEST_F(BaseEstimatorTest, ASlippingStanceFootIsDetectedAndDoesNotDragTheEstimate) {
  // Standing; LF slides 3 cm forward in 0.4 s (peak 0.15 m/s) from t = 2 s while scheduled in
  // stance. Followed blindly it would drag the base estimate by about a quarter of that.
  constexpr double kSlideStart = 2.0, kSlideTime = 0.4, kSlide = 0.03;
  Scenario scenario;
  scenario.duration_s = 4.0;
  scenario.foot_offset = [](Leg leg, double t) {
    if (leg != Leg::LF || t < kSlideStart) return Eigen::Vector3d::Zero().eval();
    const double s = std::min(1.0, (t - kSlideStart) / kSlideTime);
    return Eigen::Vector3d(kSlide * (s - std::sin(2.0 * M_PI * s) / (2.0 * M_PI)), 0.0, 0.0);
  };
  int slipping_during_slide = 0, slide_ticks = 0;
  Figures figures = run(scenario, [&](int k, const BaseEstimator& estimator) {
    const double t = k * kDt;
    if (t > kSlideStart + 0.1 && t < kSlideStart + kSlideTime - 0.1) {
      ++slide_ticks;
      slipping_during_slide += estimator.slipping()[index(Leg::LF)] ? 1 : 0;
    }
  });
  expect_step7_figures(figures);
  EXPECT_GT(slipping_during_slide, 0.9 * slide_ticks);  // detected through the middle of the slide
  for (const Leg leg : {Leg::RF, Leg::LH, Leg::RH}) EXPECT_EQ(figures.slipping_ticks[index(leg)], 0);
  EXPECT_LT(figures.max_position_error_m, 0.002);
}

TEST_F(BaseEstimatorTest, FeetSlidingDownGrooveWallsTogetherLeaveTheEstimateOnTheImu) {
  // As on the 50° walls of the V-groove at the stand-up: every stance foot slides 3 cm down its
  // wall in 0.4 s and the base sinks with them. The feet agree on a base velocity that is wrong
  // by the slide; the accelerometer knows better.
  constexpr double kSlideStart = 2.0, kSlideTime = 0.4, kSlide = 0.03, kWall = 50.0 * M_PI / 180.0;
  const auto profile = [](double t) {
    const double s = std::clamp((t - kSlideStart) / kSlideTime, 0.0, 1.0);
    return s - std::sin(2.0 * M_PI * s) / (2.0 * M_PI);
  };
  Scenario scenario;
  scenario.duration_s = 4.0;
  // Left feet on the wall rising to +y (normal (0, −sin, cos)), right feet mirrored.
  for (const Leg leg : kLegs) {
    scenario.n_W[static_cast<std::size_t>(index(leg))] =
        Eigen::Vector3d(0.0, is_left(leg) ? -std::sin(kWall) : std::sin(kWall), std::cos(kWall));
  }
  scenario.foot_offset = [profile](Leg leg, double t) {
    const Eigen::Vector3d down(0.0, is_left(leg) ? -std::cos(kWall) : std::cos(kWall), -std::sin(kWall));
    return Eigen::Vector3d(kSlide * profile(t) * down);
  };
  scenario.base = [profile](double t) {
    BasePose pose;
    pose.p.z() -= kSlide * std::sin(kWall) * profile(t);
    return pose;
  };
  Figures figures = run(scenario);
  expect_step7_figures(figures);
  EXPECT_LT(figures.max_position_error_m, 0.005);
  for (const int ticks : figures.slipping_ticks) EXPECT_GT(ticks, 100);
}

TEST_F(BaseEstimatorTest, LostReadingsAreBridged) {
  Scenario scenario;
  scenario.duration_s = 3.0;
  SyntheticRun synthetic(model_, map_, scenario);
  BaseEstimator estimator(model_, spec_, config());
  for (int k = 1; k < synthetic.ticks(); ++k) {
    HalState reading = synthetic.reading(k);
    if (k % 500 > 440) continue;  // 59 readings out of every 500 never arrive
    const ContactSchedule schedule = synthetic.schedule(k - 1);
    estimator.step(reading, &schedule);
  }
  EXPECT_LT(estimator.state().v_WB.norm(), 5e-3);
  EXPECT_LT((estimator.state().p_WB - synthetic.base(1).p).norm(), 3e-3);
}

TEST_F(BaseEstimatorTest, UnloadedFootIsNotInContactAndNeverYieldsNaN) {
  Scenario scenario;
  scenario.duration_s = 1.2;
  scenario.stance = [](Leg leg, double) { return leg != Leg::RH; };  // RH scheduled for swing, still on the ground
  scenario.noise = SensorNoise::none();
  SyntheticRun synthetic(model_, map_, scenario);
  BaseEstimator estimator(model_, spec_, config());
  for (int k = 1; k < 1000; ++k) {
    const ContactSchedule schedule = synthetic.schedule(k - 1);
    estimator.step(synthetic.reading(k), &schedule);
  }
  EXPECT_TRUE(estimator.in_contact()[index(Leg::LF)]);
  EXPECT_FALSE(estimator.in_contact()[index(Leg::RH)]);
  // RH carries no weight in this scenario: its joint torques say so.
  EXPECT_DOUBLE_EQ(estimator.state().contact_probability[index(Leg::RH)], 0.0);
  EXPECT_NEAR(estimator.foot_force_estimate()[index(Leg::RH)].norm(), 0.0, 1e-6);
  EXPECT_NEAR(estimator.foot_force_estimate()[index(Leg::LF)].z(), model_.total_mass() * 9.81 / 3, 1e-6);
  // A corrupt reading (NaN joint velocity) is not used, and must not poison the outputs.
  const Eigen::Vector3d before = estimator.state().p_WB;
  const ContactSchedule schedule = synthetic.schedule(999);
  HalState bad = synthetic.reading(1000);
  bad.qd_rad_s[4] = std::nan("");
  const BaseState& state = estimator.step(bad, &schedule);
  EXPECT_EQ(state.status, EstimatorStatus::kDegraded);
  EXPECT_EQ(state.tick, 1000U);
  EXPECT_EQ(state.p_WB, before);
  EXPECT_TRUE(state.v_WB.allFinite());
  EXPECT_TRUE(state.covariance.allFinite());
  // The next good reading goes on from there.
  const ContactSchedule next = synthetic.schedule(1000);
  EXPECT_EQ(estimator.step(synthetic.reading(1001), &next).status, EstimatorStatus::kOk);
  EXPECT_LT((estimator.state().p_WB - synthetic.base(1001).p).norm(), 3e-3);
}

TEST_F(BaseEstimatorTest, StepDoesNotAllocate) {
  Scenario scenario = crawl();
  scenario.duration_s = 3.0;
  SyntheticRun synthetic(model_, map_, scenario);
  BaseEstimator estimator(model_, spec_, config());
  std::vector<HalState> readings;
  std::vector<ContactSchedule> schedules;
  for (int k = 1; k < synthetic.ticks(); ++k) {
    readings.push_back(synthetic.reading(k));
    schedules.push_back(synthetic.schedule(k - 1));
  }
  testing::AllocationCounter allocations;
  for (std::size_t k = 0; k < readings.size(); ++k) estimator.step(readings[k], k == 0 ? nullptr : &schedules[k]);
  EXPECT_EQ(allocations.count(), 0U);
}

TEST_F(BaseEstimatorTest, RejectsAConfigOutOfRange) {
  EstimatorConfig bad = config();
  bad.kinematic_velocity_noise_m_s = 0.0;
  EXPECT_THROW({ BaseEstimator estimator(model_, spec_, bad); }, std::invalid_argument);
  bad = config();
  bad.slip_velocity_m_s = std::nan("");
  EXPECT_THROW({ BaseEstimator estimator(model_, spec_, bad); }, std::invalid_argument);
}

}  // namespace
}  // namespace groove::estimation
