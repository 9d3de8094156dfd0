#include "groove/sim/sim_driver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "groove/model/centroidal.hpp"
#include "groove/model/configuration.hpp"
#include "groove/model/kinematics.hpp"
#include "groove/model/mass_edit.hpp"

namespace groove::sim {

namespace {

[[noreturn]] void reject(const std::string& field, double value, const char* what) {
  std::ostringstream msg;
  msg << field << " = " << value << ": " << what;
  throw std::invalid_argument(msg.str());
}

std::string_view body_name(const Disturbance& d) {
  return {d.body.data(), strnlen(d.body.data(), d.body.size())};
}

bool finite(const Disturbance& d) {
  return d.force_W.allFinite() && d.torque_W.allFinite() && std::isfinite(d.duration_s);
}

}  // namespace

void InitialPose::validate() const {
  for (int j = 0; j < kNumJoints; ++j) {
    if (!std::isfinite(q_rad[j])) reject("InitialPose.q_rad[" + std::to_string(j) + "]", q_rad[j], "must be finite");
  }
  if (!p_WB_xy_m.allFinite()) reject("InitialPose.p_WB_xy_m", p_WB_xy_m.norm(), "must be finite");
  if (!rpy_rad.allFinite()) reject("InitialPose.rpy_rad", rpy_rad.norm(), "must be finite");
  if (!(clearance_m >= 0.0) || !std::isfinite(clearance_m)) {
    reject("InitialPose.clearance_m", clearance_m, "must be finite and >= 0");
  }
}

void PlantTolerances::validate() const {
  const std::pair<const char*, double> fields[] = {
      {"relative", relative}, {"position", position}, {"velocity", velocity}, {"anchor_m", anchor_m}};
  for (const auto& [name, value] : fields) {
    if (!(value > 0.0) || !std::isfinite(value)) reject(std::string("PlantTolerances.") + name, value, "must be > 0");
  }
}

void ModelMismatch::validate() const {
  if (!(mass_scale > 0.0) || !std::isfinite(mass_scale)) {
    reject("ModelMismatch.mass_scale", mass_scale, "must be finite and > 0");
  }
  if (!(payload_mass_kg >= 0.0) || !std::isfinite(payload_mass_kg)) {
    reject("ModelMismatch.payload_mass_kg", payload_mass_kg, "must be finite and >= 0");
  }
  if (!payload_com_offset_m.allFinite()) {
    reject("ModelMismatch.payload_com_offset_m", payload_com_offset_m.norm(), "must be finite");
  }
}

model::Model plant_model(const model::Model& model, const ModelMismatch& mismatch) {
  mismatch.validate();
  // Skipping the identities keeps the default plant bit-identical to the model (re-deriving an
  // inertia about its CoM and back rounds).
  model::Model plant = mismatch.mass_scale == 1.0 ? model : model::scale_masses(model, mismatch.mass_scale);
  if (mismatch.payload_mass_kg == 0.0) return plant;
  if (!plant.floating_base()) {
    reject("ModelMismatch.payload_mass_kg", mismatch.payload_mass_kg,
           "a payload needs a floating base to ride on (this model's base is fixed)");
  }
  const int base = plant.base_body();
  const Eigen::Vector3d p_BP = plant.bodies()[static_cast<std::size_t>(base)].inertia.com() + mismatch.payload_com_offset_m;
  return model::add_point_mass(std::move(plant), base, mismatch.payload_mass_kg, p_BP);
}

void SimConfig::validate() const {
  plant.validate();
  mismatch.validate();
  tolerances.validate();
  if (sensor_latency_ticks < 0 || sensor_latency_ticks > kMaxSensorLatencyTicks) {
    reject("SimConfig.sensor_latency_ticks", sensor_latency_ticks,
           ("must be in [0, " + std::to_string(kMaxSensorLatencyTicks) + "]").c_str());
  }
  if (!(rk4_step_s >= 0.0) || !std::isfinite(rk4_step_s)) {
    reject("SimConfig.rk4_step_s", rk4_step_s, "must be finite and >= 0 (0: CVODE)");
  }
  if (terrain.size() == 0) throw std::invalid_argument("SimConfig.terrain: has no surface");
  initial_pose.validate();
  for (std::size_t i = 0; i < disturbances.size(); ++i) {
    const ScheduledDisturbance& d = disturbances[i];
    const std::string field = "SimConfig.disturbances[" + std::to_string(i) + "]";
    if (!(d.start_s >= 0.0) || !std::isfinite(d.start_s)) reject(field + ".start_s", d.start_s, "must be >= 0");
    if (!finite(d.disturbance) || !(d.disturbance.duration_s > 0.0)) {
      reject(field + ".duration_s", d.disturbance.duration_s, "must be > 0, force and torque finite");
    }
    if (d.disturbance.body[0] == '\0') throw std::invalid_argument(field + ".body: is empty");
  }
}

SimDriver::SimDriver(model::Model model, model::JointMapSpec joint_map, SimConfig config)
    : model_(std::move(model)), joint_map_(std::move(joint_map)), config_(std::move(config)) {
  config_.validate();
  model_ = plant_model(model_, config_.mismatch);
  std::stable_sort(config_.disturbances.begin(), config_.disturbances.end(),
                   [](const ScheduledDisturbance& a, const ScheduledDisturbance& b) { return a.start_s < b.start_s; });
  for (const ScheduledDisturbance& d : config_.disturbances) {
    if (!model_.has_frame(body_name(d.disturbance))) {
      throw std::invalid_argument("SimConfig.disturbances: body '" + std::string(body_name(d.disturbance)) +
                                  "' is not a link of model '" + model_.name() + "'");
    }
  }
}

SimDriver::~SimDriver() = default;

driver::DriverStatus SimDriver::on_configure(const driver::DriverConfig& config) {
  if (!(config.period_s > 0.0) || !std::isfinite(config.period_s)) {
    reject("DriverConfig.period_s", config.period_s, "must be finite and > 0");
  }
  if (!config.parameters_file.empty()) {
    throw std::invalid_argument("DriverConfig.parameters_file = '" + config.parameters_file +
                                "': the sim driver takes its parameters as a SimConfig at construction");
  }
  period_s_ = config.period_s;
  integrator_.reset();
  plant_ = std::make_unique<RobotPlant>(model_, joint_map_, config_.terrain, config_.plant);
  sensors_ = std::make_unique<SensorModel>(config_.joint_noise, config_.imu_noise, config_.seed);

  // Initial pose: joints, base orientation and horizontal position, then the height at which the
  // spheres touch the terrain.
  Eigen::VectorXd q = model::neutral(model_);
  plant_->joint_map().set_positions(config_.initial_pose.q_rad, q);
  if (model_.floating_base()) {
    const Eigen::Vector3d& rpy = config_.initial_pose.rpy_rad;
    const Eigen::Quaterniond quat = Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
    q.head<2>() = config_.initial_pose.p_WB_xy_m;
    q.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
    q[2] = plant_->touchdown_shift_m(q) + config_.initial_pose.clearance_m;
  }
  const std::vector<double> x0 = plant_->make_state(q, Eigen::VectorXd::Zero(model_.nv()));

  u_.assign(static_cast<std::size_t>(plant_->input_size()), 0.0);
  plant_->actuators().reset(0.0, JointVector::Zero());
  if (config_.rk4_step_s > 0.0) {
    integrator_ = std::make_unique<Rk4Integrator>(*plant_, config_.rk4_step_s);
  } else {
    CvodeConfig cvode = config_.integrator;
    cvode.rel_tol = config_.tolerances.relative;
    cvode.abs_tols.assign(static_cast<std::size_t>(plant_->state_size()), config_.tolerances.anchor_m);
    std::fill_n(cvode.abs_tols.begin(), plant_->nq(), config_.tolerances.position);
    std::fill_n(cvode.abs_tols.begin() + plant_->nq(), plant_->nv(), config_.tolerances.velocity);
    integrator_ = std::make_unique<CvodeIntegrator>(*plant_, cvode);
  }
  integrator_->initialize(0.0, x0, u_);
  ticks_ = 0;
  active_count_ = 0;
  next_scheduled_ = 0;
  truth_ = GroundTruth{};
  samples_.assign(static_cast<std::size_t>(config_.sensor_latency_ticks) + 1, HalState{});
  return driver::DriverStatus::kOk;
}

driver::DriverStatus SimDriver::on_activate() { return driver::DriverStatus::kOk; }

driver::DriverStatus SimDriver::on_deactivate() {
  plant_->set_joint_command(time_s(), JointVector::Zero(), u_);
  return driver::DriverStatus::kOk;
}

double SimDriver::time_s() const noexcept { return static_cast<double>(ticks_) * period_s_; }

std::span<const double> SimDriver::plant_state() const { return integrator_->state(); }

IntegratorStats SimDriver::integrator_stats() const { return integrator_->stats(); }

driver::DriverStatus SimDriver::on_read(HalState& state) noexcept {
  const double t = time_s();
  const std::span<const double> x = integrator_->state();
  if (!plant_->evaluate(t, x, u_)) {
    set_error("sim: the plant state is not finite");
    return driver::DriverStatus::kHardwareFault;
  }
  const int nq = plant_->nq();
  const Eigen::Map<const Eigen::VectorXd> q(x.data(), nq);
  const Eigen::Map<const Eigen::VectorXd> v(x.data() + nq, plant_->nv());
  const model::JointMap& joints = plant_->joint_map();
  // Measured into the ring; delivered below from the slot of tick max(k − L, 0), which until tick L
  // is slot 0, tick 0's sample.
  const std::uint64_t slots = samples_.size();
  HalState& sample = samples_[ticks_ % slots];
  sensors_->measure_joints(joints.positions(q), joints.velocities(v), plant_->actuator_torque(), sample);

  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_B = Eigen::Vector3d::Zero();
  if (model_.floating_base()) {
    q_WB = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized();
    w_B = v.segment<3>(3);
    a_B = plant_->accelerations().head<3>() + w_B.cross(v.head<3>());
  }
  const Eigen::Vector3d specific_force_B = a_B - q_WB.conjugate() * model_.gravity();
  sample.imu = sensors_->measure_imu(q_WB, w_B, specific_force_B);
  sample.has_contact_switches = false;

  const HalState& delivered = samples_[(ticks_ >= slots - 1 ? ticks_ - (slots - 1) : 0) % slots];
  state.q_rad = delivered.q_rad;
  state.qd_rad_s = delivered.qd_rad_s;
  state.tau_measured_Nm = delivered.tau_measured_Nm;
  state.imu = delivered.imu;
  state.has_contact_switches = delivered.has_contact_switches;
  state.contact_switch = delivered.contact_switch;
  state.stamp_ns = static_cast<std::int64_t>(std::llround(t * 1e9));
  fill_ground_truth();
  return driver::DriverStatus::kOk;
}

void SimDriver::fill_ground_truth() noexcept {
  const std::span<const double> x = integrator_->state();
  const int nq = plant_->nq();
  const Eigen::Map<const Eigen::VectorXd> q(x.data(), nq);
  const Eigen::Map<const Eigen::VectorXd> v(x.data() + nq, plant_->nv());
  if (model_.floating_base()) {
    truth_.p_WB = q.head<3>();
    truth_.q_WB = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized();
    truth_.v_WB = truth_.q_WB * v.head<3>();
    truth_.w_WB_B = v.segment<3>(3);
  }
  const TerrainContactModel::Results& contacts = plant_->contact_results();
  for (Leg leg : kLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    const auto sphere = static_cast<std::size_t>(plant_->foot_spheres()[i]);
    const SphereResult& result = contacts.spheres[sphere];
    truth_.foot_contact[i] = result.in_contact;
    truth_.f_W[i] = result.f_W;
    truth_.v_slip_W[i] = result.in_contact ? result.v_slip_W : Eigen::Vector3d::Zero();
    truth_.n_contact_W[i] = result.n_W;
    truth_.mu_contact[i] = result.mu;
    truth_.p_WF[i] = plant_->sphere_motions()[sphere].p_WC;
  }
  // Last: the CoM Jacobian overwrites the kinematics the accessors above were computed with.
  const model::Matrix3Xd& J_com = model::com_jacobian(model_, plant_->data(), q);
  truth_.p_WC = plant_->data().p_WCom;
  truth_.v_WC = J_com * v;
}

DisturbanceStatus SimDriver::activate_disturbance(const Disturbance& disturbance, double start_s) noexcept {
  if (!finite(disturbance) || !(disturbance.duration_s > 0.0)) return DisturbanceStatus::kInvalid;
  const std::string_view name = body_name(disturbance);
  if (!model_.has_frame(name)) return DisturbanceStatus::kUnknownBody;
  if (active_count_ == active_.size()) return DisturbanceStatus::kTooMany;
  const model::Frame& frame = model_.frames()[static_cast<std::size_t>(model_.frame_id(name))];
  ActiveDisturbance& slot = active_[active_count_++];
  slot.body = frame.body;
  slot.p_BF = frame.X_BF.p;
  slot.f_W = disturbance.force_W;
  slot.n_W = disturbance.torque_W;
  slot.start_s = start_s;
  slot.end_s = start_s + disturbance.duration_s;
  return DisturbanceStatus::kOk;
}

DisturbanceStatus SimDriver::insert(const Disturbance& disturbance, double start_s) noexcept {
  if (!plant_) return DisturbanceStatus::kInvalid;
  return activate_disturbance(disturbance, start_s);
}

void SimDriver::update_wrenches(double t_s) noexcept {
  // A tolerance of a thousandth of a period makes a start time given as k·period land on tick k.
  const double due = t_s + 1e-3 * period_s_;
  while (next_scheduled_ < config_.disturbances.size() && config_.disturbances[next_scheduled_].start_s <= due) {
    const ScheduledDisturbance& d = config_.disturbances[next_scheduled_++];
    activate_disturbance(d.disturbance, d.start_s);
  }
  for (std::size_t i = 0; i < active_count_;) {
    if (active_[i].end_s <= due) {
      active_[i] = active_[--active_count_];
    } else {
      ++i;
    }
  }
  std::fill(u_.begin() + plant_->wrench_offset(0), u_.end(), 0.0);
  if (active_count_ == 0) return;
  const std::span<const double> x = integrator_->state();
  model::forward_kinematics(model_, plant_->data(), Eigen::Map<const Eigen::VectorXd>(x.data(), plant_->nq()));
  for (std::size_t i = 0; i < active_count_; ++i) {
    const ActiveDisturbance& d = active_[i];
    const Eigen::Vector3d lever_W = plant_->data().X_WB[static_cast<std::size_t>(d.body)].R * d.p_BF;
    Eigen::Map<Eigen::Matrix<double, 6, 1>> w(u_.data() + plant_->wrench_offset(d.body));
    w.head<3>() += d.f_W;
    w.tail<3>() += d.n_W + lever_W.cross(d.f_W);
  }
}

driver::DriverStatus SimDriver::on_write(const driver::TorqueCommand& command) noexcept {
  const double t = time_s();
  plant_->set_joint_command(t, command.tau_Nm, u_);
  update_wrenches(t);
  const IntegratorStatus status = integrator_->advance_to(static_cast<double>(ticks_ + 1) * period_s_, u_);
  if (status != IntegratorStatus::kOk) {
    std::array<char, kErrorTextCapacity> text{};
    const std::string_view what = to_string(status);
    const std::string_view detail = integrator_->last_error();
    std::snprintf(text.data(), text.size(), "sim: integrator %.*s at t = %.6f s: %.*s",
                  static_cast<int>(what.size()), what.data(), integrator_->time(),
                  static_cast<int>(detail.size()), detail.data());
    set_error(text.data());
    return driver::DriverStatus::kHardwareFault;
  }
  ++ticks_;
  return driver::DriverStatus::kOk;
}

}  // namespace groove::sim
