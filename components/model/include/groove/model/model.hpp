#pragma once
// The immutable rigid-body model of a robot (the Pinocchio Model/Data pattern: a Model is built once,
// algorithms take it by const reference and write into a preallocated Data).
//
// Tree. Body 0 is the universe (world, fixed). Bodies 1..N are in depth-first pre-order over the
// URDF tree, children in the order their joints appear in the file, so parent(i) < i and the
// subtree of body i is the index range [i, subtree_end(i)). Links attached through fixed joints are
// merged into their parent body (their inertia is lumped, their frames are kept as named frames).
//
// Generalized coordinates (LOCAL convention, as Pinocchio's):
//   floating base: q = [p_WB (3, world) | quat_WB (w, x, y, z) (4) | joint positions (n)], nq = 7 + n
//                  v = [v_B (3) | ω_B (3) | joint velocities (n)], nv = 6 + n, where v_B is the
//                  velocity of the base origin and ω_B the angular velocity, both in BASE axes.
//                  The base acceleration is the time derivative of (v_B, ω_B) taken in base axes.
//   fixed base:    q = joint positions, v = joint velocities (nq = nv = n).
// Joint k (0-based, model order) has q index idx_q(k) = 7 + k (or k) and v index 6 + k (or k).
// Generalized forces are the duals of v: for a floating base, the first 6 are the force and moment
// on the base in base axes.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "groove/model/spatial.hpp"

namespace groove::model {

// How a body moves relative to its parent body.
enum class BodyJoint {
  kNone,       // the universe
  kFreeFlyer,  // 6-DoF floating base (world -> base)
  kRevolute,   // 1-DoF rotation about `axis` through the body origin
  kPrismatic,  // 1-DoF translation along `axis`
};

// URDF joint types kept as 1-DoF model joints.
enum class JointType { kRevolute, kContinuous, kPrismatic };

// A 1-DoF joint, in the model's order.
struct Joint {
  std::string name;
  JointType type = JointType::kRevolute;
  int body = 0;   // the body it moves
  int idx_q = 0;  // index in q
  int idx_v = 0;  // index in v
  // Position limits [rad or m]; -inf/+inf for continuous joints.
  double lower = 0.0;
  double upper = 0.0;
  double effort = 0.0;    // [N m or N]; 0 when the URDF gives none (continuous)
  double velocity = 0.0;  // [rad/s or m/s]; 0 when the URDF gives none (continuous)
  double damping = 0.0;   // URDF <dynamics damping>, [N m s/rad or N s/m]
  double friction = 0.0;  // URDF <dynamics friction>, [N m or N]
};

struct Body {
  std::string name;  // the URDF link that defines the body frame ("world" for the universe)
  int parent = -1;   // parent body; -1 for the universe
  BodyJoint joint = BodyJoint::kNone;
  int joint_index = -1;  // index into Model::joints() for 1-DoF bodies, else -1
  int idx_q = 0;         // first index in q of this body's joint
  int idx_v = 0;         // first index in v of this body's joint
  int nv = 0;            // DoF of this body's joint (0, 1 or 6)
  int subtree_end = 0;   // one past the last body of this body's subtree
  int nv_subtree = 0;    // DoF of the joints in the subtree: v indices [idx_v, idx_v + nv_subtree)
  // Body frame at q = 0 in the parent body frame (URDF joint origin, composed with fixed joints).
  Transform X_PJ;
  // Unit joint axis in the body frame (1-DoF joints).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  // Inertia in the body frame, including every link merged into the body.
  SpatialInertia inertia;
  // Internal: 0..2 for +x, +y, +z axes, 3..5 for -x, -y, -z, 6 for any other direction.
  int axis_code = 6;
};

// A named frame: every URDF link (except a `world` root) is one.
struct Frame {
  std::string name;
  int body = 0;
  Transform X_BF;  // frame pose in its body frame
};

// A collision sphere from a URDF <collision><sphere>.
struct CollisionSphere {
  std::string link;
  int body = 0;
  Eigen::Vector3d p_BS = Eigen::Vector3d::Zero();  // centre in the body frame [m]
  double radius = 0.0;                             // [m]
};

namespace detail {
struct ModelBuilder;
}

class Model {
 public:
  const std::string& name() const { return name_; }
  bool floating_base() const { return floating_base_; }
  int nq() const { return nq_; }
  int nv() const { return nv_; }
  // Number of 1-DoF joints n.
  int num_joints() const { return static_cast<int>(joints_.size()); }
  // Number of bodies, the universe included.
  int num_bodies() const { return static_cast<int>(bodies_.size()); }
  // The body that carries the base frame: the free-flyer body, or the universe for a fixed base.
  int base_body() const { return floating_base_ ? 1 : 0; }
  // First q and v index of the joints (7 and 6 for a floating base, else 0).
  int joint_q_offset() const { return floating_base_ ? 7 : 0; }
  int joint_v_offset() const { return floating_base_ ? 6 : 0; }

  const std::vector<Joint>& joints() const { return joints_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<Frame>& frames() const { return frames_; }
  const std::vector<CollisionSphere>& collision_spheres() const { return spheres_; }

  // Gravity in the world frame [m/s²].
  const Eigen::Vector3d& gravity() const { return gravity_W_; }
  // Total mass of every link [kg], a fixed base included.
  double total_mass() const { return total_mass_; }

  // Index of a joint / frame / body by name; throws std::invalid_argument naming it if absent.
  int joint_id(std::string_view name) const;
  int frame_id(std::string_view name) const;
  int body_id(std::string_view name) const;
  bool has_joint(std::string_view name) const;
  bool has_frame(std::string_view name) const;

 private:
  friend struct detail::ModelBuilder;
  Model() = default;

  std::string name_;
  bool floating_base_ = false;
  int nq_ = 0;
  int nv_ = 0;
  double total_mass_ = 0.0;
  Eigen::Vector3d gravity_W_{0.0, 0.0, -9.81};
  std::vector<Joint> joints_;
  std::vector<Body> bodies_;
  std::vector<Frame> frames_;
  std::vector<CollisionSphere> spheres_;
};

}  // namespace groove::model
