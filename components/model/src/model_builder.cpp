#include "model_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace groove::model::detail {
namespace {

std::string quoted(const std::string& name) { return "'" + name + "'"; }

[[noreturn]] void fail(const std::string& element, const std::string& problem) {
  throw std::runtime_error(element + ": " + problem);
}

std::string format_vector(const Eigen::Vector3d& x) {
  std::ostringstream out;
  out.precision(6);
  out << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
  return out.str();
}

// 0..2 for +x, +y, +z; 3..5 for -x, -y, -z; 6 otherwise.
int axis_code(const Eigen::Vector3d& axis) {
  for (int k = 0; k < 3; ++k) {
    const bool others_zero = axis((k + 1) % 3) == 0.0 && axis((k + 2) % 3) == 0.0;
    if (others_zero && axis(k) == 1.0) return k;
    if (others_zero && axis(k) == -1.0) return 3 + k;
  }
  return 6;
}

// Principal moments of a symmetric 3×3 inertia, ascending.
Eigen::Vector3d principal_moments(const Eigen::Matrix3d& I) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
}

// A link's inertia must have no negative principal moment (beyond rounding of its entries).
void check_link_inertial(const LinkSpec& link) {
  const std::string element = "link " + quoted(link.name) + " <inertial>";
  if (!std::isfinite(link.mass) || link.mass < 0.0) {
    fail(element, "mass " + std::to_string(link.mass) + " kg is not a non-negative number");
  }
  if (!link.I_C.allFinite() || !link.p_LC.allFinite()) fail(element, "non-finite value");
  const Eigen::Vector3d moments = principal_moments(link.I_C);
  if (moments(0) < -1e-6 * moments.cwiseAbs().maxCoeff()) {
    fail(element, "inertia is not positive definite: principal moments " +
                      format_vector(moments) + " kg m^2");
  }
}

// A rigid body's principal moments about its CoM must satisfy the triangle inequality
// (I1 + I2 >= I3). The tolerance, 1 % of I3, admits entries rounded when a URDF was written (a
// thin rod's I1 + I2 ~ I3 is easily broken by the last digit) and still rejects made-up values.
void check_body_inertia(const SpatialInertia& inertia, const std::vector<std::string>& links) {
  if (inertia.mass() <= 0.0) return;
  const Eigen::Vector3d moments = principal_moments(inertia.inertia_about_com());
  const double tolerance = 1e-2 * moments(2);
  if (moments(0) < -tolerance || moments(0) + moments(1) < moments(2) - tolerance) {
    std::ostringstream element;
    element << "link '" << links.front() << "'";
    if (links.size() > 1) {
      element << " (with";
      for (std::size_t k = 1; k < links.size(); ++k) element << " '" << links[k] << "'";
      element << " merged by fixed joints)";
    }
    fail(element.str(), "inertia is not physically consistent: principal moments about the CoM " +
                      format_vector(moments) + " kg m^2 violate I1 + I2 >= I3");
  }
}

}  // namespace

Model ModelBuilder::build(const TreeSpec& tree, const BuildOptions& options) {
  Model model;
  model.name_ = tree.robot_name;
  model.gravity_W_ = options.gravity_W;

  std::unordered_map<std::string, int> link_index;
  for (std::size_t k = 0; k < tree.links.size(); ++k) {
    link_index.emplace(tree.links[k].name, static_cast<int>(k));
  }
  std::vector<std::vector<int>> child_joints(tree.links.size());
  for (std::size_t j = 0; j < tree.joints.size(); ++j) {
    child_joints[link_index.at(tree.joints[j].parent)].push_back(static_cast<int>(j));
  }
  const int root = link_index.at(tree.root);
  const bool world_root = tree.root == "world";

  Body universe;
  universe.name = "world";
  universe.X_PJ = Transform::Identity();
  model.bodies_.push_back(universe);
  std::vector<std::vector<std::string>> body_links(1);

  auto add_body = [&](int parent, BodyJoint joint, const Transform& X_PJ, const std::string& link) {
    Body body;
    body.name = link;
    body.parent = parent;
    body.joint = joint;
    body.X_PJ = X_PJ;
    model.bodies_.push_back(body);
    body_links.emplace_back();
    return static_cast<int>(model.bodies_.size()) - 1;
  };

  auto attach_link = [&](int link, int body, const Transform& X_BL) {
    const LinkSpec& spec = tree.links[link];
    const bool is_world = world_root && link == root;
    if (!is_world) {
      model.frames_.push_back({spec.name, body, X_BL});
      body_links[body].push_back(spec.name);
      if (spec.has_inertial) {
        check_link_inertial(spec);
        model.total_mass_ += spec.mass;
        model.bodies_[body].inertia +=
            SpatialInertia::FromCom(spec.mass, spec.p_LC, spec.I_C).transformed(X_BL);
      }
      for (const SphereSpec& sphere : spec.spheres) {
        model.spheres_.push_back({spec.name, body, X_BL.transform_point(sphere.X_LS.p), sphere.radius});
      }
    }
  };

  // Depth-first pre-order; children in file order.
  auto visit = [&](auto&& self, int link, int body, const Transform& X_BL) -> void {
    attach_link(link, body, X_BL);
    for (int j : child_joints[link]) {
      const JointSpec& joint = tree.joints[j];
      const int child = link_index.at(joint.child);
      const Transform X_BJ = X_BL * joint.X_PJ;
      const std::string element = "joint " + quoted(joint.name);
      switch (joint.type) {
        case JointSpecType::kFixed:
          self(self, child, body, X_BJ);
          break;
        case JointSpecType::kFloating: {
          if (!(world_root && link == root)) {
            fail(element, "a floating joint must have the 'world' root link as its parent");
          }
          if (child_joints[root].size() != 1) {
            fail(element, "a floating joint must be the only joint of the 'world' link");
          }
          if (options.fixed_base) {
            self(self, child, body, X_BJ);
          } else {
            const int b = add_body(body, BodyJoint::kFreeFlyer, X_BJ, joint.child);
            self(self, child, b, Transform::Identity());
            model.bodies_[b].subtree_end = model.num_bodies();
          }
          break;
        }
        case JointSpecType::kRevolute:
        case JointSpecType::kContinuous:
        case JointSpecType::kPrismatic: {
          const double norm = joint.axis.norm();
          if (!(norm > 1e-12) || !joint.axis.allFinite()) {
            fail(element, "<axis> " + format_vector(joint.axis) + " is not a direction");
          }
          const bool prismatic = joint.type == JointSpecType::kPrismatic;
          const int b = add_body(body, prismatic ? BodyJoint::kPrismatic : BodyJoint::kRevolute,
                                 X_BJ, joint.child);
          Body& created = model.bodies_[b];
          created.axis = joint.axis / norm;
          created.axis_code = axis_code(created.axis);
          created.joint_index = static_cast<int>(model.joints_.size());
          created.nv = 1;
          Joint model_joint;
          model_joint.name = joint.name;
          model_joint.type = prismatic ? JointType::kPrismatic
                             : joint.type == JointSpecType::kContinuous ? JointType::kContinuous
                                                                        : JointType::kRevolute;
          model_joint.body = b;
          if (joint.type == JointSpecType::kContinuous) {
            model_joint.lower = -std::numeric_limits<double>::infinity();
            model_joint.upper = std::numeric_limits<double>::infinity();
          } else {
            model_joint.lower = joint.lower;
            model_joint.upper = joint.upper;
          }
          model_joint.effort = joint.effort;
          model_joint.velocity = joint.velocity;
          model_joint.damping = joint.damping;
          model_joint.friction = joint.friction;
          model.joints_.push_back(model_joint);
          self(self, child, b, Transform::Identity());
          model.bodies_[b].subtree_end = model.num_bodies();
          break;
        }
      }
    }
  };

  if (world_root || options.fixed_base) {
    visit(visit, root, 0, Transform::Identity());
  } else {
    const int base = add_body(0, BodyJoint::kFreeFlyer, Transform::Identity(), tree.links[root].name);
    visit(visit, root, base, Transform::Identity());
    model.bodies_[base].subtree_end = model.num_bodies();
  }
  model.bodies_[0].subtree_end = model.num_bodies();

  model.floating_base_ = model.num_bodies() > 1 && model.bodies_[1].joint == BodyJoint::kFreeFlyer;
  const int n = model.num_joints();
  model.nq_ = model.joint_q_offset() + n;
  model.nv_ = model.joint_v_offset() + n;
  for (Joint& joint : model.joints_) {
    const int k = model.bodies_[joint.body].joint_index;
    joint.idx_q = model.joint_q_offset() + k;
    joint.idx_v = model.joint_v_offset() + k;
    model.bodies_[joint.body].idx_q = joint.idx_q;
    model.bodies_[joint.body].idx_v = joint.idx_v;
  }
  if (model.floating_base_) {
    model.bodies_[1].idx_q = 0;
    model.bodies_[1].idx_v = 0;
    model.bodies_[1].nv = 6;
  }
  for (int i = 0; i < model.num_bodies(); ++i) {
    Body& body = model.bodies_[i];
    body.nv_subtree = 0;
    for (int k = i; k < body.subtree_end; ++k) body.nv_subtree += model.bodies_[k].nv;
  }

  for (int i = 1; i < model.num_bodies(); ++i) check_body_inertia(model.bodies_[i].inertia, body_links[i]);

  // Every joint must move some inertia along its motion, else the mass matrix is singular.
  std::vector<SpatialInertia> composite(model.bodies_.size());
  for (int i = model.num_bodies() - 1; i >= 1; --i) {
    const Body& body = model.bodies_[i];
    composite[i] += body.inertia;
    composite[body.parent] += composite[i].transformed(body.X_PJ);
  }
  for (int i = 1; i < model.num_bodies(); ++i) {
    const Body& body = model.bodies_[i];
    const Matrix6d Y = composite[i].matrix();
    const double scale = std::max(1.0, Y.diagonal().cwiseAbs().maxCoeff());
    if (body.joint == BodyJoint::kFreeFlyer) {
      const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(Y, Eigen::EigenvaluesOnly);
      if (!(eigen.eigenvalues()(0) > 1e-12 * scale)) {
        fail("link " + quoted(body.name),
             "the floating base and everything it carries have a singular inertia");
      }
    } else {
      Vector6d S = Vector6d::Zero();
      if (body.joint == BodyJoint::kPrismatic) {
        S.head<3>() = body.axis;
      } else {
        S.tail<3>() = body.axis;
      }
      if (!(S.dot(Y * S) > 1e-12 * scale)) {
        fail("joint " + quoted(model.joints_[body.joint_index].name),
             "the links it moves have no inertia along its axis (singular mass matrix)");
      }
    }
  }
  return model;
}

void ModelBuilder::set_body_inertia(Model& model, int body, const SpatialInertia& inertia) {
  SpatialInertia& current = model.bodies_[static_cast<std::size_t>(body)].inertia;
  model.total_mass_ += inertia.mass() - current.mass();
  current = inertia;
}

}  // namespace groove::model::detail
