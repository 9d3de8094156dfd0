#pragma once
// Building a Model from a URDF (parsed with urdfdom).
//
// Supported joints: revolute, continuous, prismatic (1-DoF model joints), fixed (the child link is
// merged into the parent body and kept as a named frame) and floating, which must connect a root
// link named `world` to the robot and becomes the free-flyer. A URDF whose root is not `world`
// gets a free-flyer root joint (legged use), or a fixed base with `fixed_base`. A `world` root is
// the universe: it is not a frame and its <inertial>, if any, is ignored.
//
// Joint order: depth-first over the tree, children in the order their <joint> elements appear in
// the file (never urdfdom's name-sorted order).
//
// Validation (configure time): a std::runtime_error whose message is
// "<source>: <element>: <problem>", e.g. "hyq.urdf: joint 'lf_haa_joint': revolute joint has no
// <limit> element". Rejected: unreadable file, malformed XML, unsupported joint types (planar, or
// unknown), a revolute/prismatic joint without <limit lower upper effort velocity>, lower > upper,
// a zero joint axis, a link with negative mass or an inertia with a negative principal moment, a
// rigid body (links merged by fixed joints) whose principal moments violate the triangle
// inequality by more than 1 % of the largest (rounded entries pass, made-up values do not), a
// movable joint that moves no inertia along its axis (singular mass matrix), a link
// with two parent joints or any other kinematic loop, more than one root link, a floating joint
// anywhere but below the `world` root.

#include <string>

#include <Eigen/Core>

#include "groove/model/model.hpp"

namespace groove::model {

struct UrdfOptions {
  // Weld the root link (or a `world` root's floating joint) to the world instead of a free-flyer.
  bool fixed_base = false;
  // Gravity in the world frame [m/s²].
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.81};
};

// Loads the URDF file at `path`; error messages start with `path`.
Model load_urdf(const std::string& path, const UrdfOptions& options = {});

// Parses URDF text; error messages start with `source_name`.
Model parse_urdf(const std::string& xml, const std::string& source_name,
                 const UrdfOptions& options = {});

}  // namespace groove::model
