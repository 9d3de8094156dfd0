#pragma once
// Internal: the tree description a robot file is read into, and the step that turns it into a
// Model (fixed-joint merging, depth-first ordering, inertia checks). The reader has already
// checked the structure (names resolve, one parent per link, a single root, no loop).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "groove/model/model.hpp"
#include "groove/model/spatial.hpp"

namespace groove::model::detail {

struct SphereSpec {
  Transform X_LS;  // sphere centre pose in the link frame
  double radius = 0.0;
};

struct LinkSpec {
  std::string name;
  bool has_inertial = false;
  double mass = 0.0;
  Eigen::Vector3d p_LC = Eigen::Vector3d::Zero();   // centre of mass in the link frame
  Eigen::Matrix3d I_C = Eigen::Matrix3d::Zero();    // about the CoM, in link axes
  std::vector<SphereSpec> spheres;
};

enum class JointSpecType { kFixed, kFloating, kRevolute, kContinuous, kPrismatic };

struct JointSpec {
  std::string name;
  JointSpecType type = JointSpecType::kFixed;
  std::string parent;
  std::string child;
  Transform X_PJ;  // joint (child link) frame in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double lower = 0.0;
  double upper = 0.0;
  double effort = 0.0;
  double velocity = 0.0;
  double damping = 0.0;
  double friction = 0.0;
};

struct TreeSpec {
  std::string robot_name;
  std::vector<LinkSpec> links;
  std::vector<JointSpec> joints;  // in file order
  std::string root;               // name of the root link
};

struct BuildOptions {
  bool fixed_base = false;
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.81};
};

struct ModelBuilder {
  // Throws std::runtime_error("<element>: <problem>").
  static Model build(const TreeSpec& tree, const BuildOptions& options);
  // Replaces a body's inertia, keeping total_mass() the sum of the bodies' masses (mass_edit.hpp).
  static void set_body_inertia(Model& model, int body, const SpatialInertia& inertia);
};

}  // namespace groove::model::detail
