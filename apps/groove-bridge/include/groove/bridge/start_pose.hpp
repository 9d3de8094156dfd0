#pragma once
// The simulated robot's start pose on any terrain, with every foot on the ground.
//
// A pose of bridge.yaml (sim.poses.<name>) gives joint angles for flat ground, the base's
// horizontal position and orientation. Where the footholds are not at one height (an incline)
// those joints leave feet in the air, and lowering the robot until the first foot touches
// (SimDriver's touchdown) starts it on two feet. place_on_terrain() adapts the pose:
//   1. support plane: the feet of the pose as given (base origin at height 0) are lowered
//      vertically onto the terrain, each on its own; the least-squares plane through the four
//      sphere centres is the support plane;
//   2. base orientation: the given one, tilted about the horizontal axis of the support plane by
//      tilt_fraction × its inclination (0: as given; 1: parallel to the plane);
//   3. footholds: each foot's position for the tilted base (the given joints) is moved vertically
//      until its sphere touches the terrain (Terrain::touchdown_lift_m: the highest surface below
//      it, touched along that surface's normal); the base height is the mean of the four lifts,
//      so on average the legs keep the extension the given joints have;
//   4. joints: the closed-form leg IK (model/leg_ik.hpp) puts each foot on its foothold, with the
//      knee bent the way the given joints bend it. A leg whose foot the base height already puts
//      on the terrain (within 1 nm) keeps the given joints exactly, so on flat ground and in the
//      symmetric V-groove the pose is the file's.
// With these joints and orientation SimDriver's touchdown puts all four feet down at once.
//
// Why a tilt: HyQ cannot stand level on a 30° incline with its feet below their nominal x, y: the
// hind feet would be 0.43 m lower than the front ones, beyond the hind legs' reach while the
// front knees fold to their limit. Half the slope's pitch leaves every joint ≥ 0.3 rad inside its
// range (deploy/config/bridge.yaml).

#include <string>

#include "groove/model/joint_map.hpp"
#include "groove/model/model.hpp"
#include "groove/sim/sim_driver.hpp"
#include "groove/terrain/terrain.hpp"

namespace groove::bridge {

// `name` names the pose in error messages (e.g. "sim.poses.standing"). tilt_fraction in [0, 1].
// Throws std::invalid_argument naming the pose and the foot if a foot has no terrain below it,
// the feet give no support plane, or a leg cannot reach its foothold within its joint limits.
sim::InitialPose place_on_terrain(const model::Model& model, const model::JointMap& map,
                                  const terrain::Terrain& terrain, const sim::InitialPose& pose,
                                  double tilt_fraction, const std::string& name);

}  // namespace groove::bridge
