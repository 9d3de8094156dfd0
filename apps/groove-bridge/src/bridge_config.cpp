#include "groove/bridge/bridge_config.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "groove/bridge/start_pose.hpp"
#include "groove/model/urdf.hpp"
#include "groove/sim/disturbance_yaml.hpp"
#include "groove/terrain/terrain_yaml.hpp"

namespace groove::bridge {

namespace {

using runtime::Parameters;
using runtime::Range;

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr Range kNonNegative{0.0, 1e12};

JointVector joint_vector(const Parameters& p, const std::string& key, Range range) {
  const std::vector<double> values = p.get_doubles(key, kNumJoints, range);
  return Eigen::Map<const JointVector>(values.data());
}

// A pose of the file with its feet placed on the terrain (start_pose.hpp).
sim::InitialPose pose(const Parameters& p, const std::string& prefix, const model::Model& model,
                      const model::JointMap& map, const terrain::Terrain& terrain) {
  sim::InitialPose pose;
  pose.q_rad = joint_vector(p, prefix + ".joints_rad", {-10.0, 10.0});
  pose.rpy_rad = p.get_vector3(prefix + ".rpy_deg", {-180.0, 180.0}) * kDegToRad;
  const std::vector<double> xy = p.get_doubles(prefix + ".xy_m", 2, {-1e3, 1e3});
  pose.p_WB_xy_m = Eigen::Vector2d(xy[0], xy[1]);
  pose.clearance_m = p.get_double(prefix + ".clearance_m", {0.0, 10.0});
  const double tilt_fraction = p.get_double(prefix + ".terrain_tilt_fraction", {0.0, 1.0});
  return place_on_terrain(model, map, terrain, pose, tilt_fraction, p.source() + ": " + prefix);
}

sim::ContactParameters contact(const Parameters& p) {
  sim::ContactParameters c;
  c.stiffness = p.get_double("sim.contact.stiffness", {1.0, 1e12});
  c.exponent = p.get_double("sim.contact.exponent", {1.0, 3.0});
  c.dissipation_s_m = p.get_double("sim.contact.dissipation_s_m", kNonNegative);
  c.tangential_stiffness_N_m = p.get_double("sim.contact.tangential_stiffness_N_m", {1.0, 1e12});
  c.tangential_damping_N_s_m = p.get_double("sim.contact.tangential_damping_N_s_m", kNonNegative);
  c.stick_fraction = p.get_double("sim.contact.stick_fraction", {0.01, 0.99});
  c.engagement_force_N = p.get_double("sim.contact.engagement_force_N", {1e-6, 1e6});
  c.relaxation_time_s = p.get_double("sim.contact.relaxation_time_s", {1e-6, 10.0});
  return c;
}

sim::CvodeConfig integrator(const Parameters& p) {
  sim::CvodeConfig c;
  c.method = p.get_choice("sim.integrator.method", {"bdf", "adams"}) == "bdf" ? sim::CvodeConfig::Method::kBdf
                                                                             : sim::CvodeConfig::Method::kAdams;
  c.iteration = p.get_choice("sim.integrator.iteration", {"newton", "fixed_point"}) == "newton"
                    ? sim::CvodeConfig::Iteration::kNewtonDense
                    : sim::CvodeConfig::Iteration::kFixedPoint;
  c.restart_on_input_change = p.get_bool("sim.integrator.restart_on_input_change");
  c.jacobian_max_age_steps = p.get_int("sim.integrator.jacobian_max_age_steps", 0, 1000000);
  c.lsetup_max_age_steps = p.get_int("sim.integrator.lsetup_max_age_steps", 0, 1000000);
  c.lsetup_max_gamma_change = p.get_double("sim.integrator.lsetup_max_gamma_change", {0.0, 1e6});
  c.max_step_s = p.get_double("sim.integrator.max_step_s", {0.0, 1.0});
  c.max_order = static_cast<int>(p.get_int("sim.integrator.max_order", 0, 12));
  return c;
}

void noise(const Parameters& p, sim::SimConfig& c) {
  const auto joints = [&](const char* key) { return JointVector::Constant(p.get_double(key, {-1e3, 1e3})); };
  const auto stddev = [&](const char* key) { return JointVector::Constant(p.get_double(key, {0.0, 1e3})); };
  c.joint_noise.q_bias_rad = joints("sim.noise.q_bias_rad");
  c.joint_noise.q_stddev_rad = stddev("sim.noise.q_stddev_rad");
  c.joint_noise.qd_bias_rad_s = joints("sim.noise.qd_bias_rad_s");
  c.joint_noise.qd_stddev_rad_s = stddev("sim.noise.qd_stddev_rad_s");
  c.joint_noise.tau_bias_Nm = joints("sim.noise.tau_bias_Nm");
  c.joint_noise.tau_stddev_Nm = stddev("sim.noise.tau_stddev_Nm");
  const Range bias{-1e3, 1e3};
  const Range spread{0.0, 1e3};
  c.imu_noise.orientation_bias_rad = p.get_vector3("sim.noise.orientation_bias_rad", bias);
  c.imu_noise.orientation_stddev_rad = p.get_vector3("sim.noise.orientation_stddev_rad", spread);
  c.imu_noise.gyro_bias_rad_s = p.get_vector3("sim.noise.gyro_bias_rad_s", bias);
  c.imu_noise.gyro_stddev_rad_s = p.get_vector3("sim.noise.gyro_stddev_rad_s", spread);
  c.imu_noise.accel_bias_m_s2 = p.get_vector3("sim.noise.accel_bias_m_s2", bias);
  c.imu_noise.accel_stddev_m_s2 = p.get_vector3("sim.noise.accel_stddev_m_s2", spread);
}

// A per-joint-type triple (HAA, HFE, KFE) of the file for every leg.
JointVector per_leg(const LegVector& haa_hfe_kfe) {
  JointVector v;
  for (const Leg leg : kLegs) v.segment<kJointsPerLeg>(joint_index(leg, LegJoint::HAA)) = haa_hfe_kfe;
  return v;
}

LegVector leg_vector(const Parameters& p, const std::string& key, Range range) {
  const std::vector<double> values = p.get_doubles(key, kJointsPerLeg, range);
  return Eigen::Map<const LegVector>(values.data());
}

driver::SafetyConfig safety(const Parameters& s, const model::Model& model, const model::JointMap& map,
                            double period_s) {
  driver::SafetyConfig c;
  for (int i = 0; i < kNumJoints; ++i) {
    const model::Joint& joint = model.joints()[static_cast<std::size_t>(map.model_joint(i))];
    c.tau_max_Nm[i] = joint.effort;
    c.q_min_rad[i] = joint.lower;
    c.q_max_rad[i] = joint.upper;
    c.qd_max_rad_s[i] = joint.velocity;
  }
  c.period_s = period_s;
  c.damping_Nm_s_rad = s.get_double("safety.damping_Nm_s_rad", {1e-6, 1e4});
  c.watchdog_ticks = driver::ticks_for("safety.watchdog_timeout_s", s.get_double("safety.watchdog_timeout_s", {1e-4, 60.0}),
                                       period_s);
  c.command_window_ticks = driver::ticks_for("safety.command_window_s", s.get_double("safety.command_window_s", {1e-4, 60.0}),
                                             period_s);
  const double min_command_share = s.get_double("safety.min_command_share", {1e-3, 1.0});
  c.min_commands_in_window = static_cast<std::uint32_t>(std::ceil(min_command_share * c.command_window_ticks));
  c.soft_limit_margin_rad = s.get_double("safety.soft_limit_margin_rad", {0.0, 1.0});
  c.soft_limit_stiffness_Nm_rad = s.get_double("safety.soft_limit_stiffness_Nm_rad", kNonNegative);
  c.soft_limit_damping_Nm_s_rad = s.get_double("safety.soft_limit_damping_Nm_s_rad", kNonNegative);
  c.kp_max_Nm_rad = s.get_double("safety.kp_max_Nm_rad", kNonNegative);
  c.kd_max_Nm_s_rad = s.get_double("safety.kd_max_Nm_s_rad", kNonNegative);
  // The fold per joint type of the front and the hind legs; the same angles fold the left and the
  // right leg alike (HyQ's URDF mirrors their joint frames: its standing pose is HAA -0.2 on all four).
  const LegVector front = leg_vector(s, "safety.lowering.fold_front_rad", {-10.0, 10.0});
  const LegVector hind = leg_vector(s, "safety.lowering.fold_hind_rad", {-10.0, 10.0});
  for (const Leg leg : kLegs) {
    c.lowering_fold_rad.segment<kJointsPerLeg>(joint_index(leg, LegJoint::HAA)) = is_front(leg) ? front : hind;
  }
  c.lowering_kp_Nm_rad = per_leg(leg_vector(s, "safety.lowering.kp_Nm_rad", {1e-6, 1e5}));
  c.lowering_kd_Nm_s_rad = per_leg(leg_vector(s, "safety.lowering.kd_Nm_s_rad", kNonNegative));
  c.lowering_ticks = driver::ticks_for("safety.lowering.duration_s", s.get_double("safety.lowering.duration_s", {1e-4, 60.0}),
                                       period_s);
  c.reading_margin_rad = s.get_double("safety.lowering.reading_margin_rad", {0.0, 1.0});
  c.activation_blend_ticks =
      driver::ticks_for("safety.activation_blend_s", s.get_double("safety.activation_blend_s", {1e-4, 10.0}), period_s);
  c.validate();
  return c;
}

}  // namespace

StartPose parse_start_pose(const std::string& text) {
  if (text == "resting") return StartPose::kResting;
  if (text == "standing") return StartPose::kStanding;
  throw std::invalid_argument("start pose '" + text + "': must be 'resting' or 'standing'");
}

const char* to_string(StartPose pose) { return pose == StartPose::kResting ? "resting" : "standing"; }

LoadedBridge load_bridge(const Parameters& p, const BridgeOverrides& overrides) {
  const std::string urdf = p.get_existing_path("robot.urdf");
  const std::string joint_map_path = p.get_existing_path("robot.joint_map");
  const Parameters s = Parameters::load(p.get_existing_path("robot.safety"));
  LoadedBridge out{model::load_urdf(urdf), model::load_joint_map(joint_map_path), {}, {}};
  const model::JointMap map(out.model, out.joint_map);
  BridgeConfig& c = out.config;

  c.rate_hz = p.get_double("bridge.rate_hz", {1.0, 20000.0});
  if (overrides.rate_hz) {
    if (!(*overrides.rate_hz >= 1.0 && *overrides.rate_hz <= 20000.0)) {
      throw std::invalid_argument("--rate " + std::to_string(*overrides.rate_hz) + ": must be in [1, 20000] Hz");
    }
    c.rate_hz = *overrides.rate_hz;
  }
  c.lockstep_timeout_s = p.get_double("bridge.lockstep_timeout_s", {1e-4, 60.0});
  c.start_wait_s = p.get_double("bridge.start_wait_s", {0.0, 600.0});
  c.start_readers = static_cast<int>(p.get_int("bridge.start_readers", 1, 64));
  c.start_on_activation = p.get_bool("bridge.start_on_activation");
  c.status_rate_hz = p.get_double("bridge.status_rate_hz", {0.1, 1000.0});
  c.start = parse_start_pose(p.get_choice("bridge.start", {"resting", "standing"}));
  if (overrides.start) c.start = *overrides.start;

  try {
    c.safety = safety(s, out.model, map, 1.0 / c.rate_hz);
  } catch (const std::invalid_argument& e) {  // the cross-field checks and tick conversions
    throw std::invalid_argument(s.source() + ": " + e.what());
  }

  sim::SimConfig& sim = c.sim;
  terrain::WallOverrides walls;
  walls.angle_deg = p.get_double("sim.wall_angle_deg", {0.0, 89.0});
  walls.mu = p.get_double("sim.wall_mu", {0.0, 5.0});
  sim.terrain = terrain::load_terrain_file(p.get_existing_path("sim.terrain"), walls);
  if (p.get_string("sim.disturbances") != "none") {
    sim.disturbances = sim::load_disturbance_file(p.get_existing_path("sim.disturbances"));
  }
  sim.seed = static_cast<std::uint64_t>(p.get_int("sim.seed", 0, std::numeric_limits<std::int64_t>::max()));
  sim.plant.contact = contact(p);
  sim.plant.actuators = sim::actuators_from_urdf(out.model, map);
  if (!p.get_bool("sim.actuators.viscous_friction_from_urdf")) sim.plant.actuators.viscous_friction_Nm_s_rad.setZero();
  sim.plant.actuators.stop_stiffness_Nm_rad = p.get_double("sim.actuators.stop_stiffness_Nm_rad", {1e-6, 1e9});
  sim.plant.actuators.stop_damping_Nm_s_rad = p.get_double("sim.actuators.stop_damping_Nm_s_rad", kNonNegative);
  sim.plant.actuators.lag_time_constant_s = p.get_double("sim.actuators.lag_time_constant_s", {0.0, 1.0});
  sim.plant.actuators.coulomb_friction_Nm.setConstant(p.get_double("sim.actuators.coulomb_friction_Nm", {0.0, 1e3}));
  sim.plant.actuators.coulomb_velocity_scale_rad_s =
      p.get_double("sim.actuators.coulomb_velocity_scale_rad_s", {1e-6, 10.0});
  sim.mismatch.mass_scale = p.get_double("sim.model_error.mass_scale", {0.01, 100.0});
  sim.mismatch.payload_mass_kg = p.get_double("sim.payload.mass_kg", {0.0, 1e3});
  sim.mismatch.payload_com_offset_m = p.get_vector3("sim.payload.com_offset_m", {-10.0, 10.0});
  sim.plant.quaternion_stabilization_per_s = p.get_double("sim.quaternion_stabilization_per_s", {0.0, 1e4});
  sim.integrator = integrator(p);
  sim.tolerances.relative = p.get_double("sim.tolerances.relative", {1e-14, 1.0});
  sim.tolerances.position = p.get_double("sim.tolerances.position", {1e-16, 1.0});
  sim.tolerances.velocity = p.get_double("sim.tolerances.velocity", {1e-16, 1.0});
  sim.tolerances.anchor_m = p.get_double("sim.tolerances.anchor_m", {1e-16, 1.0});
  sim.rk4_step_s = p.get_double("sim.rk4_step_s", {0.0, 1.0});
  noise(p, sim);
  sim.sensor_latency_ticks =
      static_cast<int>(p.get_int("sim.noise.latency_ticks", 0, sim::SimConfig::kMaxSensorLatencyTicks));
  const sim::InitialPose standing = pose(p, "sim.poses.standing", out.model, map, sim.terrain);
  const sim::InitialPose resting = pose(p, "sim.poses.resting", out.model, map, sim.terrain);
  c.standing_q_rad = standing.q_rad;
  c.resting_q_rad = resting.q_rad;
  sim.initial_pose = c.start == StartPose::kStanding ? standing : resting;
  sim.validate();

  p.require_all_used();
  s.require_all_used();
  out.description = p.source() + ":\n" + p.describe() + s.source() + ":\n" + s.describe();
  return out;
}

LoadedBridge load_bridge_file(const std::string& path, const std::vector<std::string>& sets,
                              const BridgeOverrides& overrides) {
  Parameters p = Parameters::load(path);
  for (const std::string& set : sets) p.apply_override(set);
  return load_bridge(p, overrides);
}

}  // namespace groove::bridge
