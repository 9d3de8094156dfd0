// The estimator on synthetic data: a base trajectory with the feet fixed on the ground, joint
// angles from the closed-form leg IK, an IMU with bias and noise, joint torques of the weight
// carried by the feet.
#include "groove/estimation/base_estimator.hpp"

#include <cmath>
#include <random>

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

struct BasePose {
  Eigen::Vector3d p, v, a;     // world
  Eigen::Matrix3d R;
  Eigen::Vector3d w_B;         // base axes
};

using Trajectory = BasePose (*)(double t);

BasePose still(double) {
  return {Eigen::Vector3d(0.0, 0.0, 0.58), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
          Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()};
}

// Still for 1 s (the bias window), then a sway in x and z with a pitch oscillation.
BasePose sway(double t) {
  BasePose pose = still(t);
  if (t < 1.0) return pose;
  const double s = t - 1.0, w = 2.0 * M_PI * 0.5;
  const double ramp = std::min(1.0, s);  // smooth enough start: amplitude ramps over 1 s
  pose.p += Eigen::Vector3d(0.04 * ramp * std::sin(w * s), 0.0, 0.02 * ramp * std::sin(2 * w * s));
  // Velocity and acceleration by differentiating numerically the closed form (ramp included).
  auto position = [&](double tt) {
    const double ss = tt - 1.0, r = std::min(1.0, std::max(0.0, ss));
    return Eigen::Vector3d(0.04 * r * std::sin(w * ss), 0.0, 0.58 + 0.02 * r * std::sin(2 * w * ss));
  };
  const double h = 1e-5;
  pose.v = (position(t + h) - position(t - h)) / (2 * h);
  pose.a = (position(t + h) - 2 * position(t) + position(t - h)) / (h * h);
  const double pitch = 0.05 * ramp * std::sin(w * s);
  pose.R = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const double pitch_rate = ((s + h < 1.0 ? (s + h) : 1.0) * 0.05 * std::sin(w * (s + h)) -
                             (s - h < 1.0 ? std::max(0.0, s - h) : 1.0) * 0.05 * std::sin(w * (s - h))) / (2 * h);
  pose.w_B = Eigen::Vector3d(0.0, pitch_rate, 0.0);
  return pose;
}

class Synthetic {
 public:
  Synthetic()
      : model_(model::load_urdf(kUrdf)),
        spec_(model::load_joint_map(kJointMap)),
        map_(model_, spec_),
        ik_(model_, map_),
        data_(model_),
        q_(model_.nq()),
        J_(model::Matrix3Xd::Zero(3, model_.nv())) {
    // Feet on flat ground under the nominal stance (FACTS §5.1), sphere centres 0.02175 m up.
    for (const Leg leg : kLegs) {
      p_WF_[static_cast<std::size_t>(index(leg))] =
          Eigen::Vector3d(is_front(leg) ? 0.3674 : -0.3674, is_left(leg) ? 0.3233 : -0.3233, 0.02175 - 0.0);
    }
  }

  // The sensor readings at time t, with IMU bias and seeded noise.
  HalState reading(Trajectory trajectory, double t, std::uint64_t tick) {
    const BasePose pose = trajectory(t);
    HalState hal;
    hal.tick = tick;
    hal.q_rad = joints(trajectory, t);
    hal.qd_rad_s = (joints(trajectory, t + 0.5 * kDt) - joints(trajectory, t - 0.5 * kDt)) / kDt;
    hal.imu.q_WI = Eigen::Quaterniond(pose.R);
    hal.imu.w_I = pose.w_B + gyro_bias_ + gyro_noise_ * gaussian();
    hal.imu.specific_force_I = pose.R.transpose() * (pose.a + Eigen::Vector3d(0, 0, 9.81)) + accel_bias_ + accel_noise_ * gaussian();
    // Each foot carries a quarter of the weight, straight up: τ = g − Jᵀ f.
    q_.head<3>() = pose.p;
    const Eigen::Quaterniond quat(pose.R);
    q_.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
    map_.set_positions(hal.q_rad, q_);
    const JointVector g = map_.velocities(model::generalized_gravity(model_, data_, q_));
    model::forward_kinematics(model_, data_, q_);
    const Eigen::Vector3d f(0.0, 0.0, model_.total_mass() * 9.81 / 4);
    for (const Leg leg : kLegs) {
      const int frame = map_.foot_frame(leg);
      const Eigen::Vector3d p = model::frame_pose(model_, data_, frame).p;
      model::point_jacobian(model_, data_, model_.frames()[static_cast<std::size_t>(frame)].body, p, J_);
      for (int j = 0; j < kJointsPerLeg; ++j) {
        const int slot = index(leg) * kJointsPerLeg + j;
        hal.tau_measured_Nm[slot] = g[slot] - J_.col(map_.idx_v(slot)).dot(f);
      }
    }
    return hal;
  }

  const model::Model& model() const { return model_; }
  const model::JointMapSpec& spec() const { return spec_; }
  Eigen::Vector3d gyro_bias_{0.01, -0.02, 0.005};
  Eigen::Vector3d accel_bias_{0.05, -0.08, 0.1};
  double gyro_noise_ = 1e-3;
  double accel_noise_ = 0.02;

 private:
  JointVector joints(Trajectory trajectory, double t) const {
    const BasePose pose = trajectory(t);
    JointVector q;
    for (const Leg leg : kLegs) {
      const auto i = static_cast<std::size_t>(index(leg));
      const auto result = ik_.solve(leg, pose.R.transpose() * (p_WF_[i] - pose.p), model::kInwardKnees[i]);
      q.segment<3>(index(leg) * kJointsPerLeg) = result.q;
    }
    return q;
  }
  Eigen::Vector3d gaussian() { return {normal_(rng_), normal_(rng_), normal_(rng_)}; }

  model::Model model_;
  model::JointMapSpec spec_;
  model::JointMap map_;
  model::LegIk ik_;
  model::Data data_;
  Eigen::VectorXd q_;
  model::Matrix3Xd J_;
  FootPositions p_WF_{};
  std::mt19937_64 rng_{42};
  std::normal_distribution<double> normal_{0.0, 1.0};
};

EstimatorConfig config_at(const Eigen::Vector3d& start) {
  EstimatorConfig config;
  config.initial_base_position_W = start;
  return config;
}

TEST(BaseEstimator, StationaryRobotWithBiasedImuConvergesToZeroVelocity) {
  Synthetic sim;
  BaseEstimator estimator(sim.model(), sim.spec(), config_at(still(0).p));
  const FootFlags all{true, true, true, true};
  std::uint64_t tick = 0;
  for (; tick < 400; ++tick) {
    EXPECT_EQ(estimator.step(sim.reading(still, tick * kDt, tick), &all).status, EstimatorStatus::kNotConverged);
  }
  for (; tick < 3000; ++tick) estimator.step(sim.reading(still, tick * kDt, tick), &all);
  const BaseState& state = estimator.state();
  ASSERT_EQ(state.status, EstimatorStatus::kOk);
  EXPECT_LT(state.v_WB.norm(), 5e-3);
  EXPECT_LT((state.p_WB - still(0).p).norm(), 5e-3);
  EXPECT_LT((estimator.gyro_bias() - sim.gyro_bias_).norm(), 5e-4);
  EXPECT_LT((estimator.accel_bias() - sim.accel_bias_).norm(), 5e-3);
  for (const double p : state.contact_probability) EXPECT_EQ(p, 1.0);
}

TEST(BaseEstimator, TracksAKnownSwayWithinTheStep7Figures) {
  Synthetic sim;
  BaseEstimator estimator(sim.model(), sim.spec(), config_at(sway(0).p));
  const FootFlags all{true, true, true, true};
  double velocity_sq = 0.0, worst_height = 0.0, worst_pitch = 0.0;
  int samples = 0;
  for (std::uint64_t tick = 0; tick < 6000; ++tick) {
    const double t = tick * kDt;
    const BaseState& state = estimator.step(sim.reading(sway, t, tick), &all);
    if (t < 1.5) continue;
    ASSERT_NE(state.status, EstimatorStatus::kNotConverged);
    const BasePose truth = sway(t);
    velocity_sq += (state.v_WB - truth.v).squaredNorm();
    worst_height = std::max(worst_height, std::abs(state.p_WB.z() - truth.p.z()));
    worst_pitch = std::max(worst_pitch, Eigen::AngleAxisd(state.q_WB.toRotationMatrix() * truth.R.transpose()).angle());
    ++samples;
  }
  EXPECT_LT(std::sqrt(velocity_sq / samples), 0.02);
  EXPECT_LT(worst_height, 0.01);
  EXPECT_LT(worst_pitch, 0.5 * M_PI / 180.0);
}

TEST(BaseEstimator, UnloadedFootIsNotInContactAndNeverYieldsNaN) {
  Synthetic sim;
  BaseEstimator estimator(sim.model(), sim.spec(), config_at(still(0).p));
  const FootFlags schedule{true, true, true, false};  // RH scheduled for swing
  for (std::uint64_t tick = 0; tick < 1000; ++tick) estimator.step(sim.reading(still, tick * kDt, tick), &schedule);
  EXPECT_TRUE(estimator.in_contact()[0]);
  EXPECT_FALSE(estimator.in_contact()[3]);
  EXPECT_DOUBLE_EQ(estimator.state().contact_probability[3], 0.5);  // loaded but not scheduled
  // The force its joint torques imply is the quarter weight each foot carries.
  for (const auto& f : estimator.foot_force_estimate()) {
    EXPECT_NEAR(f.z(), sim.model().total_mass() * 9.81 / 4, 1e-6);
  }
  // A corrupt reading (NaN joint velocity) must not poison the outputs.
  HalState bad = sim.reading(still, 1.0, 1000);
  bad.qd_rad_s[4] = std::nan("");
  const BaseState& state = estimator.step(bad, &schedule);
  EXPECT_TRUE(state.p_WB.allFinite());
  EXPECT_TRUE(state.v_WB.allFinite());
  EXPECT_TRUE(state.covariance.allFinite());
}

TEST(BaseEstimator, StepDoesNotAllocate) {
  Synthetic sim;
  BaseEstimator estimator(sim.model(), sim.spec(), config_at(still(0).p));
  const FootFlags all{true, true, true, true};
  std::vector<HalState> readings;
  for (std::uint64_t tick = 0; tick < 700; ++tick) readings.push_back(sim.reading(still, tick * kDt, tick));
  testing::AllocationCounter allocations;
  for (const auto& reading : readings) estimator.step(reading, &all);
  EXPECT_EQ(allocations.count(), 0U);
}

}  // namespace
}  // namespace groove::estimation
