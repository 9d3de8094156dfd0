#pragma once
// The simulated robot as a continuous-state system: the reduced-coordinate rigid-body dynamics of
// a URDF model (articulated-body algorithm of groove::model), its foot spheres against a terrain
// (contact_model.hpp), the joint actuators (actuator_model.hpp) and external wrenches.
//
// @system RobotPlant
//   state  x = [q (nq) | v (nv) | z (contact().state_size())]
//            q, v   generalized coordinates and velocities of the model (layout in
//                   groove/model/model.hpp: for a floating base q = [p_WB, quat_WB (w,x,y,z),
//                   joints], v = [v_B, ω_B (base axes), joint rates])
//            z      the contact model's stick-anchor stretches, m (one 2-vector per
//                   (sphere, surface) pair)
//   input  u = [τ_cmd (12, project joint order, N m) | w (6 per model body)]
//            τ_cmd  the joint torque command, held over the tick. The actuator model holds the
//                   same command (set_joint_command() writes both), so that an integrator which
//                   compares inputs bitwise sees every new command as a discontinuity.
//            w      per body b (index Model::bodies()), [f_W (3), n_W (3)]: an external force
//                   through the body frame origin and a moment, world axes, N and N m
//   dynamics
//            q̇ = configuration_rate(q, v) (+ the quaternion stabilisation below)
//            v̇ = ABA(q, v, τ, f_ext): τ on the mapped joints from the actuator model
//                (saturation, optional lag, viscous friction, hard-limit stops), zero on any
//                other joint; f_ext = contact forces of the collision spheres + w
//            ż  from the contact model, with each sphere's centre velocity and its body's
//               angular velocity from forward kinematics
//
// Contacts: every <collision><sphere> of the URDF (Model::collision_spheres()) is a contact
// sphere; the force on each sphere (at its contact points) is mapped to a spatial force on its
// body about the body origin, the form aba() takes.
//
// Base quaternion. The dynamics read the quaternion normalised (the model's kinematics
// normalise it), so its norm is physically meaningless and only drifts with integration error.
// The rate carries a stabilisation term λ (1 − |quat|²) quat, which changes only the norm and
// pulls it back to 1 with rate 2λ: no restart of the integrator is needed to keep the
// quaternion normalised. The reported orientation (sensors, ground truth) is normalised.
//
// Any URDF that groove::model loads can be simulated: the joint map names the 12 actuated
// joints (LF, RF, LH, RH × HAA, HFE, KFE) and the four foot frames; joints it does not name are
// passive. A fixed-base model has no quaternion. Every per-step call is allocation-free and
// exception-free.

#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "groove/model/data.hpp"
#include "groove/model/joint_map.hpp"
#include "groove/model/model.hpp"
#include "groove/sim/actuator_model.hpp"
#include "groove/sim/contact_model.hpp"
#include "groove/sim/integrator.hpp"
#include "groove/types/robot.hpp"

namespace groove::sim {

struct PlantConfig {
  ContactParameters contact;
  ActuatorConfig actuators;                  // limits normally from the URDF (actuators_from_urdf)
  double quaternion_stabilization_per_s = 10.0;  // λ ≥ 0, 1/s (see the header comment)

  // Throws std::invalid_argument naming the field and value.
  void validate() const;
};

// The URDF's per-joint data in project order: effort limits (tau_max), position limits, and
// <dynamics damping> as viscous friction. stop stiffness / damping and the lag are left to the
// caller (the URDF has no such fields).
ActuatorConfig actuators_from_urdf(const model::Model& model, const model::JointMap& joint_map);

class RobotPlant final : public ContinuousSystem {
 public:
  // Throws std::invalid_argument for an invalid config, a joint map naming a joint or frame the
  // model lacks, or a foot frame whose body carries no collision sphere.
  RobotPlant(model::Model model, const model::JointMapSpec& joint_map, terrain::Terrain terrain,
             const PlantConfig& config);

  int state_size() const override { return nq_ + nv_ + contact_.state_size(); }
  int input_size() const override { return kNumJoints + 6 * model_.num_bodies(); }
  bool derivatives(double t, std::span<const double> x, std::span<const double> u,
                   std::span<double> xdot) override;

  // Input layout.
  static constexpr int kTorqueOffset = 0;
  int wrench_offset(int body) const { return kNumJoints + 6 * body; }
  // A new joint torque command from tick time t_k on: the actuator model's command and
  // u[0, 12). u: input_size().
  void set_joint_command(double t_k, const JointVector& tau_cmd_Nm, std::span<double> u);

  // State layout.
  int nq() const { return nq_; }
  int nv() const { return nv_; }
  int anchor_offset() const { return nq_ + nv_; }
  // x from q and v with relaxed anchors (z = 0). Configure time (allocates).
  std::vector<double> make_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
  // The height by which a configuration must be raised (world z, may be negative) so that no
  // collision sphere penetrates the terrain and at least one touches it. Spheres that touch
  // no surface at any height do not count; returns 0 if none touches anything.
  double touchdown_shift_m(const Eigen::VectorXd& q);

  // Evaluates everything at (t, x, u) — forces, accelerations, sphere kinematics — for the
  // accessors below (the derivatives() of one point, without a caller-side buffer). Returns
  // false like derivatives().
  bool evaluate(double t, std::span<const double> x, std::span<const double> u);

  // Results of the last derivatives() / evaluate() call:
  const TerrainContactModel::Results& contact_results() const { return contact_results_; }
  // Motion of each collision sphere (Model::collision_spheres() order).
  const std::vector<SphereMotion>& sphere_motions() const { return motions_; }
  // Generalized accelerations (nv).
  const Eigen::VectorXd& accelerations() const { return data_.ddq; }
  // The actuator output torque (what the joint torque sensors measure), project order.
  const JointVector& actuator_torque() const { return tau_actuator_; }

  // Collision-sphere index of each foot (LF, RF, LH, RH): the sphere on the foot frame's body
  // nearest the foot frame origin.
  const std::array<int, kNumLegs>& foot_spheres() const { return foot_sphere_; }

  const model::Model& model() const { return model_; }
  const model::JointMap& joint_map() const { return joint_map_; }
  model::Data& data() { return data_; }
  const TerrainContactModel& contact() const { return contact_; }
  const ActuatorModel& actuators() const { return actuators_; }
  ActuatorModel& actuators() { return actuators_; }
  const PlantConfig& config() const { return config_; }

 private:
  model::Model model_;
  model::JointMap joint_map_;
  PlantConfig config_;
  TerrainContactModel contact_;
  ActuatorModel actuators_;
  model::Data data_;
  int nq_ = 0;
  int nv_ = 0;
  std::array<int, kNumLegs> foot_sphere_{};
  // Per-evaluation workspace (sized at construction).
  std::vector<SphereMotion> motions_;
  std::vector<model::Force> f_ext_B_;
  TerrainContactModel::Results contact_results_;
  Eigen::VectorXd tau_v_;
  Eigen::VectorXd xdot_scratch_;
  JointVector tau_actuator_{JointVector::Zero()};
  JointVector tau_joint_{JointVector::Zero()};
};

}  // namespace groove::sim
