#include "random_grf.hpp"

#include <cmath>
#include <numbers>

namespace groove::qp::testing {
namespace {

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Eigen::Vector3d in_ball(std::mt19937& rng, double radius) {
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
  } while (v.norm() > 1.0);
  return radius * v;
}

}  // namespace

GrfTask random_grf_task(std::mt19937& rng, const RandomGrfOptions& options) {
  constexpr double kMass = 75.0;
  constexpr double kHipX = 0.3735;
  constexpr double kHipY = 0.207;
  GrfTask task;
  const int swing = options.num_feet == 3 ? std::uniform_int_distribution<int>(0, 3)(rng) : -1;
  const double wall = uniform(rng, 30.0, 60.0) * std::numbers::pi / 180.0;
  const double base_height = uniform(rng, 0.55, 0.60);
  const Eigen::Vector3d com(uniform(rng, -0.05, 0.05), uniform(rng, -0.05, 0.05),
                            base_height + uniform(rng, -0.05, 0.05));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    task.stance[leg] = leg != swing;
    FootContact& foot = task.feet[leg];
    const Leg l = kLegs[leg];
    Eigen::Vector3d p(is_front(l) ? kHipX : -kHipX, is_left(l) ? kHipY : -kHipY, 0.0);
    p.x() += uniform(rng, -0.1, 0.1);
    p.y() += uniform(rng, -0.1, 0.1);
    if (options.groove) {
      // Each foot on its own wall, at least 2 cm from the groove's axis.
      const double side = is_left(l) ? 1.0 : -1.0;
      p.y() = side * std::max(std::abs(p.y()), 0.02);
      p.z() = std::tan(wall) * std::abs(p.y());
      foot.n_W = Eigen::Vector3d(0.0, -side * std::sin(wall), std::cos(wall));
    } else {
      foot.n_W = Eigen::Vector3d::UnitZ();
    }
    foot.p_CF_W = p - com;
    foot.t1_W = tangent_about_normal(foot.n_W, uniform(rng, 0.0, 2.0 * std::numbers::pi));
    foot.mu = uniform(rng, 0.3, 0.7);
    foot.f_min_N = uniform(rng, 5.0, 40.0);
    foot.f_max_N = uniform(rng, 600.0, 1500.0);
    foot.w_diag = Eigen::Vector3d(uniform(rng, 0.5, 2.0), uniform(rng, 0.5, 2.0), uniform(rng, 0.5, 2.0));
    if (options.extra_rows) {
      // Rows d·f <= d·f_c + margin (or two-sided) around f_c = 100 N along the normal, which is
      // inside the pyramid and the normal-force bounds.
      const Eigen::Vector3d f_c = 100.0 * foot.n_W;
      foot.num_extra_rows = std::uniform_int_distribution<int>(1, kMaxExtraRowsPerFoot)(rng);
      for (int k = 0; k < foot.num_extra_rows; ++k) {
        const Eigen::Vector3d d = in_ball(rng, 1.0).normalized() * uniform(rng, 0.2, 3.0);
        const double center = d.dot(f_c);
        const bool two_sided = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
        foot.extra_rows[k] = {d, two_sided ? center - uniform(rng, 5.0, 200.0) : -INFINITY,
                              center + uniform(rng, 5.0, 200.0)};
      }
    }
  }
  const Eigen::Vector3d accel = in_ball(rng, options.max_accel_m_s2);
  task.wrench_des.head<3>() = kMass * (accel + Eigen::Vector3d(0.0, 0.0, 9.81));
  task.wrench_des.tail<3>() = in_ball(rng, 20.0);
  const double s_scale = uniform(rng, 0.5, 2.0);
  task.s_diag << s_scale, s_scale, s_scale, 10 * s_scale, 10 * s_scale, 10 * s_scale;
  task.alpha = std::pow(10.0, uniform(rng, -3.0, -2.0));
  return task;
}

}  // namespace groove::qp::testing
