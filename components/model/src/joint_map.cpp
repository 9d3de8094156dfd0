#include "groove/model/joint_map.hpp"

#include <stdexcept>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "groove/config/yaml_reader.hpp"

namespace groove::model {

JointMapSpec load_joint_map(const std::string& path) {
  const YAML::Node root = config::parse_yaml(config::read_text_file(path, "joint map"), path);
  const config::YamlReader r(path);
  r.only_keys(root, "", {"robot", "legs"});
  JointMapSpec spec;
  spec.robot = r.non_empty_string(r.required(root, "", "robot"), "robot");
  const YAML::Node legs = r.required(root, "", "legs");
  r.only_keys(legs, "legs", {kLegNames[0], kLegNames[1], kLegNames[2], kLegNames[3]});
  for (Leg leg : kLegs) {
    const std::string leg_name(kLegNames[index(leg)]);
    const std::string key = "legs." + leg_name;
    const YAML::Node entry = r.required(legs, "legs", leg_name);
    r.only_keys(entry, key, {kLegJointNames[0], kLegJointNames[1], kLegJointNames[2], "foot"});
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const std::string joint(kLegJointNames[j]);
      spec.joints[joint_index(leg, static_cast<LegJoint>(j))] =
          r.non_empty_string(r.required(entry, key, joint), key + "." + joint);
    }
    spec.feet[index(leg)] = r.non_empty_string(r.required(entry, key, "foot"), key + ".foot");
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
