#include "groove/model/feet.hpp"

#include "groove/model/kinematics.hpp"

namespace groove::model {

FootPositions foot_positions(const Model& model, const Data& data, const JointMap& map) {
  FootPositions p_W;
  for (Leg leg : kLegs) p_W[index(leg)] = frame_pose(model, data, map.foot_frame(leg)).p;
  return p_W;
}

void foot_jacobian(const Model& model, const Data& data, const JointMap& map, Leg leg,
                   Eigen::Ref<Matrix3Xd> J_W) {
  const int frame = map.foot_frame(leg);
  point_jacobian(model, data, model.frames()[frame].body, frame_pose(model, data, frame).p, J_W);
}

void add_foot_forces(const Model& model, const Data& data, const JointMap& map, const FootForces& f_W,
                     Eigen::Ref<Eigen::VectorXd> tau) {
  for (Leg leg : kLegs) {
    const int frame = map.foot_frame(leg);
    add_point_force(model, data, model.frames()[frame].body, frame_pose(model, data, frame).p,
                    f_W[index(leg)], tau);
  }
}

}  // namespace groove::model
