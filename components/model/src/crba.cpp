#include "groove/model/crba.hpp"

#include "groove/types/check.hpp"
#include "joint_motion.hpp"

namespace groove::model {

using detail::joint_motion;
using detail::joint_placement;

// Body-frame CRBA: composite inertias are accumulated leaves to root in body axes, and each
// joint's column is carried up its chain of ancestors as a force. In the LOCAL base convention
// M does not depend on the base pose, so the free-flyer needs no placement.
const Eigen::MatrixXd& crba(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  GROOVE_CHECK_ARGUMENT_SIZE(q.size(), model.nq());
  const auto& bodies = model.bodies();
  const int n = model.num_bodies();
  for (int i = 1; i < n; ++i) {
    const Body& body = bodies[i];
    if (body.joint != BodyJoint::kFreeFlyer) joint_placement(body, q.data(), data.X_PB[i]);
    data.Y_B[i] = body.inertia;
  }

  Eigen::MatrixXd& M = data.M;
  for (int i = n - 1; i >= 1; --i) {
    const Body& body = bodies[i];
    const SpatialInertia& Y = data.Y_B[i];
    if (body.joint == BodyJoint::kFreeFlyer) {
      M.block<6, 6>(body.idx_v, body.idx_v) = Y.matrix();
      continue;  // the universe takes no composite inertia
    }
    const int column = body.idx_v;
    Force f = Y * joint_motion(body, 1.0);
    M(column, column) = body.joint == BodyJoint::kPrismatic ? body.axis.dot(f.linear) : body.axis.dot(f.angular);
    for (int j = i; bodies[j].parent > 0;) {
      f = data.X_PB[j].act(f);
      j = bodies[j].parent;
      const Body& ancestor = bodies[j];
      switch (ancestor.joint) {
        case BodyJoint::kRevolute:
          M(ancestor.idx_v, column) = M(column, ancestor.idx_v) = ancestor.axis.dot(f.angular);
          break;
        case BodyJoint::kPrismatic:
          M(ancestor.idx_v, column) = M(column, ancestor.idx_v) = ancestor.axis.dot(f.linear);
          break;
        case BodyJoint::kFreeFlyer:
          for (int r = 0; r < 3; ++r) {
            M(ancestor.idx_v + r, column) = M(column, ancestor.idx_v + r) = f.linear[r];
            M(ancestor.idx_v + 3 + r, column) = M(column, ancestor.idx_v + 3 + r) = f.angular[r];
          }
          break;
        case BodyJoint::kNone:
          break;
      }
    }
    if (body.parent > 0) data.Y_B[body.parent] += Y.transformed(data.X_PB[i]);
  }
  return M;
}

}  // namespace groove::model
