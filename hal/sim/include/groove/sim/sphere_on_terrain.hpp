#pragma once
// A point mass carrying one contact sphere on a terrain: the smallest plant that exercises the
// contact model inside an integrator. It is the reference system of the contact and integrator
// tests and benchmarks (one HyQ foot's share of the robot, say), not a model of the robot.
//
// @system SphereOnTerrain
//   state  x = [p_WC (3), v_WC (3), z (contact.state_size())]: centre position (m), velocity
//          (m/s), the contact model's anchor stretches (m). The sphere does not rotate.
//   input  u = f_ext_W (3): an external force on the centre, world frame, N.
//   dynamics  ṗ = v,  m v̇ = m g_W + f_contact + f_ext,  ż from the contact model.

#include <span>
#include <vector>

#include <Eigen/Core>

#include "groove/sim/contact_model.hpp"
#include "groove/sim/integrator.hpp"

namespace groove::sim {

class SphereOnTerrain final : public ContinuousSystem {
 public:
  static constexpr int kPosition = 0;
  static constexpr int kVelocity = 3;
  static constexpr int kAnchors = 6;
  static constexpr int kInputSize = 3;

  // `contact` must model exactly one sphere. Throws std::invalid_argument otherwise or for a
  // non-positive mass.
  SphereOnTerrain(TerrainContactModel contact, double mass_kg,
                  const Eigen::Vector3d& g_W = Eigen::Vector3d(0.0, 0.0, -9.81));

  int state_size() const override { return kAnchors + contact_.state_size(); }
  int input_size() const override { return kInputSize; }
  bool derivatives(double t, std::span<const double> x, std::span<const double> u,
                   std::span<double> xdot) override;

  // A state at p_WC moving at v_WC with relaxed anchors.
  std::vector<double> make_state(const Eigen::Vector3d& p_WC,
                                 const Eigen::Vector3d& v_WC = Eigen::Vector3d::Zero()) const;

  // Contact results of the last derivatives() call.
  const TerrainContactModel::Results& contact_results() const { return results_; }
  const TerrainContactModel& contact() const { return contact_; }
  double mass_kg() const { return mass_kg_; }
  const Eigen::Vector3d& gravity_W() const { return g_W_; }

 private:
  TerrainContactModel contact_;
  double mass_kg_;
  Eigen::Vector3d g_W_;
  TerrainContactModel::Results results_;
};

}  // namespace groove::sim
