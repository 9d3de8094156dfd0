#pragma once
// The map between a robot's 12-vectors in the project order (LF, RF, LH, RH × HAA, HFE, KFE;
// groove/types/robot.hpp) and a Model's joints, by name. A model's own vectors are always in its
// depth-first order; anything in the project order goes through a JointMap, whatever the file
// order happens to be.
//
// File format (YAML; HyQ's is hal/hyq/hyq_joint_map.yaml):
//   robot: <name>
//   legs:
//     LF: {HAA: <joint>, HFE: <joint>, KFE: <joint>, foot: <frame>}
//     RF: ...   LH: ...   RH: ...

#include <array>
#include <string>

#include <Eigen/Core>

#include "groove/model/model.hpp"
#include "groove/types/robot.hpp"

namespace groove::model {

struct JointMapSpec {
  std::string robot;
  std::array<std::string, kNumJoints> joints;  // URDF joint names, project order
  std::array<std::string, kNumLegs> feet;      // foot frame names, LF RF LH RH
};

// Unknown keys are errors. Throws config::ConfigError (a std::runtime_error) in the format of every
// groove file, "<path>[:<line>]: key '<key>': <why>" (groove/config/yaml_reader.hpp).
JointMapSpec load_joint_map(const std::string& path);

class JointMap {
 public:
  // Throws std::invalid_argument if a name is not a 1-DoF joint / frame of the model, or a joint
  // is mapped twice.
  JointMap(const Model& model, const JointMapSpec& spec);

  // Model joint index (Model::joints()) of project slot i (joint_index(leg, joint)).
  int model_joint(int i) const { return model_joint_[i]; }
  int idx_q(int i) const { return idx_q_[i]; }
  int idx_v(int i) const { return idx_v_[i]; }
  int foot_frame(Leg leg) const { return foot_frame_[index(leg)]; }

  // Project-order joint positions from q (nq), and back into q.
  JointVector positions(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  void set_positions(const JointVector& q_joints, Eigen::Ref<Eigen::VectorXd> q) const;
  // Project-order joint part of a v-shaped vector (velocities, accelerations, torques; nv).
  JointVector velocities(const Eigen::Ref<const Eigen::VectorXd>& v) const;
  void set_velocities(const JointVector& v_joints, Eigen::Ref<Eigen::VectorXd> v) const;

 private:
  std::array<int, kNumJoints> model_joint_{};
  std::array<int, kNumJoints> idx_q_{};
  std::array<int, kNumJoints> idx_v_{};
  std::array<int, kNumLegs> foot_frame_{};
};

}  // namespace groove::model
