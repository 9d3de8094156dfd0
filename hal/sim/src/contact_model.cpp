#include "groove/sim/contact_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace groove::sim {

namespace {

void require(bool ok, const char* field, double value, const char* what) {
  if (!ok) {
    std::ostringstream msg;
    msg << "ContactParameters." << field << " = " << value << ": " << what;
    throw std::invalid_argument(msg.str());
  }
}

// a(w): 0 up to β, 1 from 1 on, a C¹ sine ramp between.
double plastic_fraction(double w, double beta) {
  if (w <= beta) return 0.0;
  if (w >= 1.0) return 1.0;
  return 0.5 * (1.0 + std::sin(std::numbers::pi * (w - 0.5 * (1.0 + beta)) / (1.0 - beta)));
}

double smoothstep(double x) {
  if (x >= 1.0) return 1.0;
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace

void ContactParameters::validate() const {
  require(stiffness > 0.0 && std::isfinite(stiffness), "stiffness", stiffness, "must be > 0");
  require(exponent >= 1.0 && std::isfinite(exponent), "exponent", exponent, "must be >= 1");
  require(dissipation_s_m >= 0.0 && std::isfinite(dissipation_s_m), "dissipation_s_m",
          dissipation_s_m, "must be >= 0");
  require(tangential_stiffness_N_m > 0.0 && std::isfinite(tangential_stiffness_N_m),
          "tangential_stiffness_N_m", tangential_stiffness_N_m, "must be > 0");
  require(tangential_damping_N_s_m >= 0.0 && std::isfinite(tangential_damping_N_s_m),
          "tangential_damping_N_s_m", tangential_damping_N_s_m, "must be >= 0");
  require(stick_fraction > 0.0 && stick_fraction < 1.0, "stick_fraction", stick_fraction,
          "must be in (0, 1)");
  require(engagement_force_N > 0.0 && std::isfinite(engagement_force_N), "engagement_force_N",
          engagement_force_N, "must be > 0");
  require(relaxation_time_s > 0.0 && std::isfinite(relaxation_time_s), "relaxation_time_s",
          relaxation_time_s, "must be > 0");
}

PairForce evaluate_pair(const ContactParameters& params, double mu, double depth_m,
                        double depth_rate_m_s, const Eigen::Vector2d& v_t_m_s,
                        const Eigen::Vector2d& z_m) {
  PairForce out;
  if (depth_m > 0.0) {
    out.f_n_N = std::max(0.0, params.stiffness * std::pow(depth_m, params.exponent) *
                                  (1.0 + params.dissipation_s_m * depth_rate_m_s));
  }
  if (!(out.f_n_N > 0.0)) {
    out.f_n_N = 0.0;
    out.z_dot_m_s = -z_m / params.relaxation_time_s;
    return out;
  }

  // The anchor engages smoothly with the load, so that ż is continuous at touchdown (where it
  // is −z/τ = 0 out of contact); fully engaged (true stick) from engagement_force_N on.
  const double engagement = smoothstep(out.f_n_N / params.engagement_force_N);
  const Eigen::Vector2d v_engaged = engagement * v_t_m_s;
  const double z_max = mu * out.f_n_N / params.tangential_stiffness_N_m;
  const double stretch = z_m.norm();
  out.z_dot_m_s = v_engaged;
  out.phase = ContactPhase::kStick;
  if (stretch > params.stick_fraction * z_max) {
    out.phase = ContactPhase::kSlip;
    const Eigen::Vector2d z_hat = z_m / stretch;
    const double a = z_max > 0.0 ? plastic_fraction(stretch / z_max, params.stick_fraction) : 1.0;
    const double v_radial = z_hat.dot(v_engaged);
    out.z_dot_m_s -= (a * std::max(v_radial, 0.0) +
                      std::max(0.0, stretch - z_max) / params.relaxation_time_s) *
                     z_hat;
  }
  out.f_t_N = -params.tangential_stiffness_N_m * z_m - params.tangential_damping_N_s_m * out.z_dot_m_s;
  const double limit = mu * out.f_n_N;
  const double magnitude = out.f_t_N.norm();
  if (magnitude > limit) out.f_t_N *= limit / magnitude;
  return out;
}

TerrainContactModel::TerrainContactModel(terrain::Terrain terrain, const ContactParameters& params,
                                         std::vector<double> sphere_radii_m)
    : terrain_(std::move(terrain)), params_(params), radii_m_(std::move(sphere_radii_m)) {
  params_.validate();
  for (std::size_t i = 0; i < radii_m_.size(); ++i) {
    if (!(radii_m_[i] > 0.0) || !std::isfinite(radii_m_[i])) {
      std::ostringstream msg;
      msg << "TerrainContactModel: sphere_radii_m[" << i << "] = " << radii_m_[i] << ": must be > 0";
      throw std::invalid_argument(msg.str());
    }
  }
}

TerrainContactModel::Results TerrainContactModel::make_results() const {
  Results r;
  r.pairs.resize(static_cast<std::size_t>(num_spheres() * num_surfaces()));
  r.spheres.resize(static_cast<std::size_t>(num_spheres()));
  return r;
}

void TerrainContactModel::evaluate(std::span<const SphereMotion> spheres, std::span<const double> z,
                                   std::span<double> z_dot, Results& results) const {
  const int ns = num_surfaces();
  terrain::SurfaceContact contact;
  for (int i = 0; i < num_spheres(); ++i) {
    const SphereMotion& motion = spheres[static_cast<std::size_t>(i)];
    SphereResult& sphere = results.spheres[static_cast<std::size_t>(i)];
    sphere = SphereResult{};
    double most_load_N = 0.0;
    for (int s = 0; s < ns; ++s) {
      const std::size_t pair_index = static_cast<std::size_t>(i * ns + s);
      const std::size_t offset = 2 * pair_index;
      const Eigen::Vector2d z_pair(z[offset], z[offset + 1]);
      PairResult& pair = results.pairs[pair_index];
      const terrain::Surface& surface = terrain_.surface(s);
      if (terrain_.contact(s, motion.p_WC, radius(i), contact)) {
        const Eigen::Vector3d r_CP = contact.p_WP - motion.p_WC;
        const Eigen::Vector3d v_P = motion.v_WC + motion.w_W.cross(r_CP);
        const double v_normal = surface.n_W.dot(v_P);
        const Eigen::Vector3d v_t = v_P - v_normal * surface.n_W;
        const Eigen::Vector2d v_t_S(surface.t1_W.dot(v_t), surface.t2_W.dot(v_t));
        pair.force = evaluate_pair(params_, contact.mu, contact.depth_m, -v_normal, v_t_S, z_pair);
        pair.depth_m = contact.depth_m;
        pair.p_WP = contact.p_WP;
        pair.v_slip_W = v_t;
        pair.f_W = pair.force.f_n_N * surface.n_W + pair.force.f_t_N.x() * surface.t1_W +
                   pair.force.f_t_N.y() * surface.t2_W;
        sphere.f_W += pair.f_W;
        sphere.m_W += r_CP.cross(pair.f_W);
        if (pair.force.f_n_N > most_load_N) {
          most_load_N = pair.force.f_n_N;
          sphere.in_contact = true;
          sphere.v_slip_W = v_t;
          sphere.n_W = surface.n_W;
          sphere.mu = contact.mu;
        }
      } else {
        pair.force = evaluate_pair(params_, surface.mu, 0.0, 0.0, Eigen::Vector2d::Zero(), z_pair);
        pair.depth_m = 0.0;
        pair.p_WP = motion.p_WC - surface.signed_distance(motion.p_WC) * surface.n_W;
        pair.v_slip_W.setZero();
        pair.f_W.setZero();
      }
      z_dot[offset] = pair.force.z_dot_m_s.x();
      z_dot[offset + 1] = pair.force.z_dot_m_s.y();
    }
  }
}

}  // namespace groove::sim
