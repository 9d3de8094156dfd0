// groove-model: inspect a robot description through groove::model.
//
//   groove-model show URDF [--set JOINT=RAD ...] [--json]
//
// Evaluates the model with the base at the identity pose (so base frame = world frame), the
// joints named in --set at the given positions [rad or m] and every other joint at 0, and prints
// either a readable tree (bodies, masses, joints, limits, total mass, CoM) or, with --json, one
// JSON object:
//   total_mass         kg
//   com                whole-robot CoM in the base frame [x, y, z], m
//   joints             movable joints in the model's order
//   gravity_torque     joint -> N m (or N): the joint part of the generalized gravity g(q), the
//                      torques that hold the pose with the base fixed, gravity (0, 0, -9.81)
//   joint_mass_matrix  n×n rows in the `joints` order: the joint-joint block of M(q)
//   frames             link -> its frame origin in the base frame, m (every link but a `world` root)
// The base frame is the root body's: the floating base's, else the world's. Errors print one line
// "groove-model: error: <file>: <element>: <problem>" and exit 1; usage errors exit 2.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "groove/runtime/json.hpp"
#include "groove/model/centroidal.hpp"
#include "groove/model/configuration.hpp"
#include "groove/model/crba.hpp"
#include "groove/model/data.hpp"
#include "groove/model/kinematics.hpp"
#include "groove/model/model.hpp"
#include "groove/model/rnea.hpp"
#include "groove/model/urdf.hpp"

namespace {

using groove::model::Body;
using groove::model::BodyJoint;
using groove::model::Data;
using groove::model::Joint;
using groove::model::JointType;
using groove::model::Model;
using groove::runtime::json_string;

constexpr const char* kUsage = "usage: groove-model show URDF [--set JOINT=RAD ...] [--json]";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string urdf;
  std::vector<std::pair<std::string, std::string>> settings;  // joint, value text
  bool json = false;
};

Options parse_arguments(int argc, char** argv) {
  if (argc < 3 || std::string_view(argv[1]) != "show") throw UsageError(kUsage);
  Options options;
  for (int k = 2; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--json") {
      options.json = true;
    } else if (arg == "--set") {
      int consumed = 0;
      while (k + 1 < argc && std::string_view(argv[k + 1]).find('=') != std::string_view::npos &&
             std::string_view(argv[k + 1]).substr(0, 2) != "--") {
        const std::string setting = argv[++k];
        const auto eq = setting.find('=');
        options.settings.emplace_back(setting.substr(0, eq), setting.substr(eq + 1));
        ++consumed;
      }
      if (consumed == 0) throw UsageError("--set needs JOINT=RAD");
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError("unknown option " + arg + "\n" + kUsage);
    } else if (options.urdf.empty()) {
      options.urdf = arg;
    } else {
      throw UsageError("more than one URDF given\n" + std::string(kUsage));
    }
  }
  if (options.urdf.empty()) throw UsageError(kUsage);
  return options;
}

Eigen::VectorXd configuration(const Model& model, const Options& options) {
  Eigen::VectorXd q = groove::model::neutral(model);
  for (const auto& [name, text] : options.settings) {
    if (!model.has_joint(name)) {
      throw std::runtime_error(options.urdf + ": joint '" + name + "': not a movable joint of the model");
    }
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || !std::isfinite(value)) {
      throw std::runtime_error(options.urdf + ": joint '" + name + "': --set value '" + text +
                               "' is not a number");
    }
    q[model.joints()[model.joint_id(name)].idx_q] = value;
  }
  return q;
}

std::string json_number(double x) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", x);
  return text;
}

std::string json_vector(const Eigen::Vector3d& x) {
  std::ostringstream out;
  out << '[' << json_number(x.x()) << ", " << json_number(x.y()) << ", " << json_number(x.z()) << ']';
  return out.str();
}

struct Evaluation {
  Eigen::VectorXd q;
  Eigen::Vector3d com;
  Eigen::VectorXd gravity;
  Eigen::MatrixXd mass_matrix;
  std::vector<Eigen::Vector3d> frame_positions;
};

Evaluation evaluate(const Model& model, const Options& options) {
  Data data(model);
  Evaluation e;
  e.q = configuration(model, options);
  e.mass_matrix = groove::model::crba(model, data, e.q);
  e.gravity = groove::model::generalized_gravity(model, data, e.q);
  e.com = groove::model::center_of_mass(model, data, e.q);
  groove::model::forward_kinematics(model, data, e.q);
  for (int f = 0; f < static_cast<int>(model.frames().size()); ++f) {
    e.frame_positions.push_back(groove::model::frame_pose(model, data, f).p);
  }
  return e;
}

void print_json(const Model& model, const Evaluation& e) {
  const int n = model.num_joints();
  const int v0 = model.joint_v_offset();
  std::ostringstream out;
  out << "{\n  \"total_mass\": " << json_number(model.total_mass()) << ",\n";
  out << "  \"com\": " << json_vector(e.com) << ",\n";
  out << "  \"joints\": [";
  for (int k = 0; k < n; ++k) out << (k ? ", " : "") << json_string(model.joints()[k].name);
  out << "],\n  \"gravity_torque\": {";
  for (int k = 0; k < n; ++k) {
    out << (k ? ", " : "") << json_string(model.joints()[k].name) << ": " << json_number(e.gravity[v0 + k]);
  }
  out << "},\n  \"joint_mass_matrix\": [";
  for (int r = 0; r < n; ++r) {
    out << (r ? ",\n    [" : "\n    [");
    for (int c = 0; c < n; ++c) out << (c ? ", " : "") << json_number(e.mass_matrix(v0 + r, v0 + c));
    out << "]";
  }
  out << (n ? "\n  ],\n" : "],\n") << "  \"frames\": {";
  for (std::size_t f = 0; f < model.frames().size(); ++f) {
    out << (f ? ",\n    " : "\n    ") << json_string(model.frames()[f].name) << ": "
        << json_vector(e.frame_positions[f]);
  }
  out << (model.frames().empty() ? "}\n}\n" : "\n  }\n}\n");
  std::cout << out.str();
}

std::string fixed(double x, int digits) {
  char text[48];
  std::snprintf(text, sizeof(text), "%.*f", digits, x);
  return text;
}

std::string joint_description(const Joint& joint, const Body& body, double q) {
  const bool prismatic = joint.type == JointType::kPrismatic;
  const char* unit = prismatic ? "m" : "rad";
  std::ostringstream out;
  out << "joint " << joint.name << "  "
      << (prismatic ? "prismatic" : joint.type == JointType::kContinuous ? "continuous" : "revolute")
      << "  axis (" << fixed(body.axis.x(), 4) << ", " << fixed(body.axis.y(), 4) << ", "
      << fixed(body.axis.z(), 4) << ")";
  if (joint.type == JointType::kContinuous) {
    out << "  no position limits";
  } else {
    out << "  limits [" << fixed(joint.lower, 4) << ", " << fixed(joint.upper, 4) << "] " << unit;
  }
  if (joint.effort > 0.0) out << "  effort " << fixed(joint.effort, 1) << (prismatic ? " N" : " N m");
  if (joint.velocity > 0.0) out << "  velocity " << fixed(joint.velocity, 2) << " " << unit << "/s";
  out << "  q = " << fixed(q, 4) << " " << unit;
  return out.str();
}

void print_tree(const Model& model, const Evaluation& e) {
  std::cout << "robot " << model.name() << ": " << (model.floating_base() ? "floating" : "fixed")
            << " base, " << model.num_joints() << " movable joints, " << model.num_bodies() - 1
            << " moving bodies, total mass " << fixed(model.total_mass(), 4) << " kg\n";
  std::cout << "CoM in the base frame: (" << fixed(e.com.x(), 5) << ", " << fixed(e.com.y(), 5) << ", "
            << fixed(e.com.z(), 5) << ") m\n";
  const auto& bodies = model.bodies();
  std::vector<int> depth(bodies.size(), 0);
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& body = bodies[i];
    if (i > 0) depth[i] = depth[body.parent] + 1;
    std::string indent(2 * static_cast<std::size_t>(depth[i]), ' ');
    if (body.joint == BodyJoint::kFreeFlyer) {
      std::cout << indent << "joint (free-flyer)  base pose at the identity\n";
    } else if (body.joint_index >= 0) {
      std::cout << indent << joint_description(model.joints()[body.joint_index], body, e.q[body.idx_q]) << "\n";
    }
    std::cout << indent << "body " << body.name << (i == 0 ? " (fixed)" : "") << "  "
              << fixed(body.inertia.mass(), 4) << " kg";
    std::string frames;
    for (const auto& frame : model.frames()) {
      if (frame.body == i && frame.name != body.name) frames += " " + frame.name;
    }
    if (!frames.empty()) std::cout << "  (fixed links:" << frames << ")";
    std::cout << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options options = parse_arguments(argc, argv);
    const Model model = groove::model::load_urdf(options.urdf);
    const Evaluation evaluation = evaluate(model, options);
    if (options.json) {
      print_json(model, evaluation);
    } else {
      print_tree(model, evaluation);
    }
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "groove-model: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "groove-model: error: " << e.what() << "\n";
    return 1;
  }
}
