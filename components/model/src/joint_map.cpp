#include "groove/model/joint_map.hpp"

#include <stdexcept>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace groove::model {

JointMapSpec load_joint_map(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": file: cannot be read");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": YAML line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  auto require = [&](const YAML::Node& node, const std::string& key) {
    if (!node.IsMap() || !node[key]) throw std::runtime_error(path + ": " + key + ": missing");
    return node[key];
  };
  JointMapSpec spec;
  spec.robot = require(root, "robot").as<std::string>();
  const YAML::Node legs = require(root, "legs");
  for (Leg leg : kLegs) {
    const std::string leg_name(kLegNames[index(leg)]);
    const YAML::Node entry = require(legs, leg_name);
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const std::string key(kLegJointNames[j]);
      const YAML::Node name = entry[key];
      if (!name || !name.IsScalar()) {
        throw std::runtime_error(path + ": legs." + leg_name + "." + key + ": missing joint name");
      }
      spec.joints[joint_index(leg, static_cast<LegJoint>(j))] = name.as<std::string>();
    }
    const YAML::Node foot = entry["foot"];
    if (!foot || !foot.IsScalar()) {
      throw std::runtime_error(path + ": legs." + leg_name + ".foot: missing frame name");
    }
    spec.feet[index(leg)] = foot.as<std::string>();
  }
  return spec;
}

JointMap::JointMap(const Model& model, const JointMapSpec& spec) {
  std::vector<bool> taken(model.joints().size(), false);
  for (int i = 0; i < kNumJoints; ++i) {
    const int k = model.joint_id(spec.joints[i]);
    if (taken[k]) {
      throw std::invalid_argument("joint map for '" + spec.robot + "': joint '" + spec.joints[i] +
                                  "' is mapped twice");
    }
    taken[k] = true;
    model_joint_[i] = k;
    idx_q_[i] = model.joints()[k].idx_q;
    idx_v_[i] = model.joints()[k].idx_v;
  }
  for (int leg = 0; leg < kNumLegs; ++leg) foot_frame_[leg] = model.frame_id(spec.feet[leg]);
}

JointVector JointMap::positions(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  JointVector out;
  for (int i = 0; i < kNumJoints; ++i) out[i] = q[idx_q_[i]];
  return out;
}

void JointMap::set_positions(const JointVector& q_joints, Eigen::Ref<Eigen::VectorXd> q) const {
  for (int i = 0; i < kNumJoints; ++i) q[idx_q_[i]] = q_joints[i];
}

JointVector JointMap::velocities(const Eigen::Ref<const Eigen::VectorXd>& v) const {
  JointVector out;
  for (int i = 0; i < kNumJoints; ++i) out[i] = v[idx_v_[i]];
  return out;
}

void JointMap::set_velocities(const JointVector& v_joints, Eigen::Ref<Eigen::VectorXd> v) const {
  for (int i = 0; i < kNumJoints; ++i) v[idx_v_[i]] = v_joints[i];
}

}  // namespace groove::model
