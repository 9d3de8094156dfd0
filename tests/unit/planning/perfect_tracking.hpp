#pragma once
// A stand-in for plant + controller in the planner's unit tests: every tick the robot is placed
// exactly where the planner's reference says (base orientation R_d, whole-robot CoM at the CoM
// reference, each foot at its reference position, by HyQ's closed-form leg IK), except that a
// foot cannot enter the terrain: a reference inside it leaves the foot on the surface. A foot
// touching the terrain reports contact probability 1. The measured joint torques are those of the
// whole-body controller (components/control) for that state and reference, so the planner's
// joint-torque contact estimate sees what it would see on the robot when torques are tracked
// (optional: it costs a QP per tick).
// This runs whole gait cycles without a simulator.

#include <array>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "groove/control/whole_body_controller.hpp"
#include "groove/model/centroidal.hpp"
#include "groove/model/data.hpp"
#include "groove/model/joint_map.hpp"
#include "groove/model/kinematics.hpp"
#include "groove/model/leg_ik.hpp"
#include "groove/model/model.hpp"
#include "groove/model/rnea.hpp"
#include "groove/model/urdf.hpp"
#include "groove/terrain/terrain.hpp"
#include "groove/types/hal.hpp"
#include "groove/types/state.hpp"

namespace groove::planning::testing {

inline std::string source_path(const std::string& relative) { return std::string(GROOVE_SOURCE_DIR) + "/" + relative; }
inline std::string hyq_urdf() { return source_path("hal/hyq/hyq.urdf"); }
inline std::string hyq_joint_map() { return source_path("hal/hyq/hyq_joint_map.yaml"); }

inline constexpr double kFootRadius = 0.02175;  // HyQ's foot sphere (FACTS.md §4)

class PerfectTracking {
 public:
  // with_controller: measured torques from the whole-body controller with `wbc_config` (else the
  // legs' own gravity torques, i.e. no contact force information).
  PerfectTracking(const model::Model& model, const model::JointMapSpec& spec, terrain::Terrain terrain,
                  bool with_controller = false, const control::WbcConfig& wbc_config = {})
      : model_(model),
        map_(model, spec),
        ik_(model, map_),
        data_(model),
        q_(Eigen::VectorXd::Zero(model.nq())),
        terrain_(std::move(terrain)),
        wbc_(model, spec, wbc_config),
        with_controller_(with_controller) {
    base_.status = EstimatorStatus::kOk;
  }

  // Places the robot for `reference`. False if a leg could not reach its foot position inside
  // its joint limits.
  bool place(const PlannerReference& reference) {
    const Eigen::Quaterniond q_WB = reference.q_WB.normalized();
    FootPositions p_WF = reference.p_WF;
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      p_WF[i] = out_of_terrain(p_WF[i]);
      base_.contact_probability[i] = touches(p_WF[i]) ? 1.0 : 0.0;
    }
    // The CoM depends on the joints and the joints on the base position: a few fixed-point passes.
    Eigen::Vector3d p_WB = reference.p_WC;
    for (int pass = 0; pass < 60; ++pass) {
      solve_legs(p_WB, q_WB, p_WF);
      set_q(p_WB, q_WB);
      const Eigen::Vector3d error = reference.p_WC - model::center_of_mass(model_, data_, q_);
      p_WB += error;
      if (error.norm() < 1e-12) break;
    }
    const bool ok = solve_legs(p_WB, q_WB, p_WF);
    set_q(p_WB, q_WB);
    base_.p_WB = p_WB;
    base_.q_WB = q_WB;
    // Moving as the reference does (the legs' joint rates are left at zero), so the controller's
    // damping terms see no tracking error.
    base_.v_WB = reference.v_WC;
    base_.w_WB_B = q_WB.conjugate() * reference.w_WB;
    base_.tick = reference.tick + 1;
    hal_.tick = reference.tick + 1;
    // Torques: what the controller commands for this state and reference; before the planner
    // runs, the legs' own gravity torques (no contact force).
    if (with_controller_ && reference.mode != PlannerMode::kIdle) {
      wbc_.step(hal_, base_, reference, command_, report_);
      // What the HAL applies: the feed-forward torque plus its joint impedance.
      hal_.tau_measured_Nm = command_.tau_ff_Nm +
                             command_.kp_Nm_rad.cwiseProduct(command_.q_des_rad - hal_.q_rad) +
                             command_.kd_Nm_s_rad.cwiseProduct(command_.qd_des_rad_s - hal_.qd_rad_s);
    } else {
      hal_.tau_measured_Nm = map_.velocities(model::generalized_gravity(model_, data_, q_));
    }
    return ok;
  }

  // A standing robot: CoM at p_WC, level base with the given yaw, feet at p_WF (foot centres).
  bool stand(const Eigen::Vector3d& p_WC, const FootPositions& p_WF) {
    PlannerReference reference;
    reference.mode = PlannerMode::kIdle;
    reference.p_WC = p_WC;
    reference.p_WF = p_WF;
    reference.tick = static_cast<std::uint64_t>(-1);  // the first tick is 0
    return place(reference);
  }

  // The foot centre resting on the terrain at (x, y): the highest surface there.
  Eigen::Vector3d foot_on_terrain(double x, double y) const {
    double best = -1e9;
    for (const auto& s : terrain_.surfaces()) {
      if (s.n_W.z() < 0.1) continue;
      const double z = s.p_WS.z() + (kFootRadius - s.n_W.x() * (x - s.p_WS.x()) - s.n_W.y() * (y - s.p_WS.y())) / s.n_W.z();
      const Eigen::Vector3d contact = Eigen::Vector3d(x, y, z) - kFootRadius * s.n_W;
      if (z > best && s.bounds_W.contains(contact)) best = z;
    }
    if (best < -1e8) throw std::runtime_error("no terrain at the foot position");
    return {x, y, best};
  }

  const BaseState& base() const { return base_; }
  BaseState& base() { return base_; }
  const HalState& hal() const { return hal_; }
  const GrfReport& grf() const { return report_; }
  const FootPositions& feet() const { return feet_; }
  const terrain::Terrain& terrain() const { return terrain_; }

 private:
  bool touches(const Eigen::Vector3d& c) const {
    terrain::SphereContacts contacts;
    terrain_.contacts(c, kFootRadius + 1e-6, contacts);
    return contacts.count > 0;
  }

  // A foot centre inside the terrain moved back out along the deepest surface's normal.
  Eigen::Vector3d out_of_terrain(Eigen::Vector3d c) const {
    for (int pass = 0; pass < 3; ++pass) {
      terrain::SphereContacts contacts;
      terrain_.contacts(c, kFootRadius, contacts);
      if (contacts.count == 0) break;
      c += contacts.contacts[0].depth_m * contacts.contacts[0].n_W;
    }
    return c;
  }

  bool solve_legs(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB, const FootPositions& p_WF) {
    bool ok = true;
    for (const Leg leg : kLegs) {
      const auto i = static_cast<std::size_t>(index(leg));
      const model::LegIkResult r = ik_.solve(leg, q_WB.conjugate() * (p_WF[i] - p_WB), model::kInwardKnees[i]);
      ok = ok && r.status == model::IkStatus::kOk;
      hal_.q_rad.segment<3>(joint_index(leg, LegJoint::HAA)) = r.q;
      feet_[i] = p_WF[i];
    }
    return ok;
  }

  void set_q(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB) {
    q_.head<3>() = p_WB;
    q_.segment<4>(3) << q_WB.w(), q_WB.x(), q_WB.y(), q_WB.z();
    map_.set_positions(hal_.q_rad, q_);
  }

  const model::Model& model_;
  model::JointMap map_;
  model::LegIk ik_;
  model::Data data_;
  Eigen::VectorXd q_;
  terrain::Terrain terrain_;
  control::WholeBodyController wbc_;
  bool with_controller_;
  BaseState base_;
  HalState hal_;
  JointCommand command_;
  GrfReport report_;
  FootPositions feet_{};
};

}  // namespace groove::planning::testing
