#pragma once
// The simulated robot behind the HAL interface: a driver::SimulatedDriver (a RobotDriver with
// ground truth and disturbances, hal/driver/include/groove/driver/simulated_driver.hpp) whose
// robot is a RobotPlant (robot_plant.hpp) integrated tick by tick, with sensor noise
// (sensor_model.hpp), ground truth and external disturbances.
//
// @system SimDriver
//   configure(DriverConfig)  period_s is the HAL period; parameters_file must be empty (the
//                   shell loads the parameters into the SimConfig given at construction).
//                   Builds the plant, the integrator and the sensor model and puts the robot in
//                   its initial pose at t = 0; configuring again restarts the simulation.
//   read(HalState&) the sample of the current tick t_k = k · period: encoders, actuator torques
//                   (joint torque sensors) and the IMU, each through the SensorModel; stamp_ns =
//                   t_k in ns (simulated time). Also updates ground_truth(). tick is the caller's.
//                   With sensor_latency_ticks = L > 0 the sample delivered at tick k is the one
//                   measured at tick max(k − L, 0) (sensor latency), still stamped t_k: it is the
//                   reading available at t_k. ground_truth() is never delayed.
//   write(cmd)      holds cmd.tau_Nm as the actuator command over [t_k, t_k + period] and
//                   advances the plant to t_k + period, so time passes in write(): the next
//                   read() is the next tick's sample. A loop that calls read(), computes,
//                   write() is then the same for this driver and for hardware. An integrator
//                   failure is kHardwareFault (the simulated robot broke), with the solver's
//                   message as last_error().
//   deactivate()    the command drops to zero torque.
//
// IMU: mounted on the base body with the base frame's axes (IMU frame I = base frame B):
// orientation q_WI = q_WB, gyro ω_B, accelerometer the specific force a_B − g_B of the base
// origin in base axes (a_B the classical acceleration), at the end of the tick under the torque
// held over it. For a fixed-base model the base is the world.
//
// Disturbances: an external force (through the origin of a named link's frame) and moment, both
// in world axes, for a duration; from the SimConfig schedule (start times) or added at run time
// (add_disturbance(): from the next write() on; insert(): from a given simulated time). The
// lever arm from the body origin to the link frame is taken at the start of each tick and the
// wrench held over the tick.
//
// Plant mismatch: the plant's model is the given one (the URDF the controllers use too) with
// ModelMismatch applied (plant_model()); ground_truth()'s CoM is the plant's.
//
// read(), write(), insert() and add_disturbance() are allocation-free and exception-free.

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "groove/driver/robot_driver.hpp"
#include "groove/driver/simulated_driver.hpp"
#include "groove/model/joint_map.hpp"
#include "groove/model/model.hpp"
#include "groove/sim/cvode_integrator.hpp"
#include "groove/sim/robot_plant.hpp"
#include "groove/sim/sensor_model.hpp"
#include "groove/terrain/terrain.hpp"
#include "groove/types/hal.hpp"
#include "groove/types/state.hpp"

namespace groove::sim {

// Where the robot starts: joint angles, base position in the horizontal plane and orientation;
// the base height is computed so that the collision spheres touch the terrain (touchdown_shift_m)
// plus clearance_m.
struct InitialPose {
  JointVector q_rad{JointVector::Constant(ActuatorConfig::kUnset)};  // project order
  Eigen::Vector2d p_WB_xy_m{Eigen::Vector2d::Zero()};
  Eigen::Vector3d rpy_rad{Eigen::Vector3d::Zero()};  // base roll, pitch, yaw: R = Rz Ry Rx
  double clearance_m = 0.0;                          // ≥ 0, extra height above touchdown

  void validate() const;  // throws std::invalid_argument naming the field
};

struct ScheduledDisturbance {
  double start_s = 0.0;   // simulated time, ≥ 0
  Disturbance disturbance;
};

// Integration accuracy of the plant: CVODE's relative tolerance and an absolute tolerance per
// group of states (see hal/sim/README.md for the accuracy these give).
struct PlantTolerances {
  double relative = 1e-4;
  double position = 1e-6;   // q: m, rad and quaternion components
  double velocity = 1e-4;   // v: m/s, rad/s
  double anchor_m = 1e-6;   // contact anchor stretches z

  void validate() const;    // throws std::invalid_argument naming the field
};

// How the simulated robot differs from the model it is built from (which the controllers use and
// are not told about). Defaults: no difference.
struct ModelMismatch {
  double mass_scale = 1.0;        // > 0: every body's mass and rotational inertia about its CoM × this
  double payload_mass_kg = 0.0;   // ≥ 0: a point mass rigidly fixed to the base body
  // The payload's position in the base frame relative to the base body's CoM (the trunk and the
  // links fixed to it), m.
  Eigen::Vector3d payload_com_offset_m{Eigen::Vector3d::Zero()};

  void validate() const;  // throws std::invalid_argument naming the field
};

// `model` with every mass scaled, then the payload added (not scaled): total mass
// mass_scale · m + payload_mass_kg. The defaults return `model` unchanged (bit for bit). Throws
// std::invalid_argument for a payload on a fixed-base model.
model::Model plant_model(const model::Model& model, const ModelMismatch& mismatch);

struct SimConfig {
  static constexpr int kMaxSensorLatencyTicks = 1000;

  PlantConfig plant;
  ModelMismatch mismatch;
  terrain::Terrain terrain;
  CvodeConfig integrator;    // method and solver settings; rel_tol and abs_tols come from tolerances
  PlantTolerances tolerances;
  double rk4_step_s = 0.0;   // > 0: integrate with the fixed-step RK4 oracle instead of CVODE
  JointSensorNoise joint_noise;
  ImuNoise imu_noise;
  std::uint64_t seed = 1;
  // hal/state delivered this many ticks after it was measured, 0 .. kMaxSensorLatencyTicks.
  int sensor_latency_ticks = 0;
  InitialPose initial_pose;
  std::vector<ScheduledDisturbance> disturbances;

  void validate() const;  // throws std::invalid_argument naming the field
};

// kUnknownBody, kInvalid (a non-finite value or a duration ≤ 0), kTooMany
// (kMaxActiveDisturbances already active); driver::to_string names them.
using DisturbanceStatus = driver::DisturbanceStatus;

class SimDriver final : public driver::SimulatedDriver {
 public:
  static constexpr std::size_t kMaxActiveDisturbances = 16;

  // Validates the config (std::invalid_argument); the plant is built in configure() from
  // plant_model(model, config.mismatch).
  SimDriver(model::Model model, model::JointMapSpec joint_map, SimConfig config);
  ~SimDriver() override;

  // driver::SimulatedDriver. An external wrench from simulated time start_s on (kInvalid before
  // configure()); add_disturbance(d), from the next tick on, is insert(d, time_s()).
  DisturbanceStatus insert(const Disturbance& disturbance, double start_s) noexcept override;

  // After configure():
  const GroundTruth& ground_truth() const noexcept override { return truth_; }  // of the last read()
  double time_s() const noexcept override;
  std::uint64_t ticks() const { return ticks_; }              // writes since configure()
  std::span<const double> plant_state() const;                // x (RobotPlant layout)
  IntegratorStats integrator_stats() const;
  const RobotPlant& plant() const { return *plant_; }
  RobotPlant& plant() { return *plant_; }
  std::size_t active_disturbances() const { return active_count_; }
  const SimConfig& config() const { return config_; }

 private:
  struct ActiveDisturbance {
    int body = 0;
    Eigen::Vector3d p_BF{Eigen::Vector3d::Zero()};  // application point in the body frame
    Eigen::Vector3d f_W{Eigen::Vector3d::Zero()};
    Eigen::Vector3d n_W{Eigen::Vector3d::Zero()};
    double start_s = 0.0;
    double end_s = 0.0;
  };

  driver::DriverStatus on_configure(const driver::DriverConfig& config) override;
  driver::DriverStatus on_activate() override;
  driver::DriverStatus on_deactivate() override;
  driver::DriverStatus on_read(HalState& state) noexcept override;
  driver::DriverStatus on_write(const driver::TorqueCommand& command) noexcept override;

  DisturbanceStatus activate_disturbance(const Disturbance& disturbance, double start_s) noexcept;
  void update_wrenches(double t_s) noexcept;
  void fill_ground_truth() noexcept;

  model::Model model_;   // the plant's (plant_model())
  model::JointMapSpec joint_map_;
  SimConfig config_;
  double period_s_ = 0.0;
  std::unique_ptr<RobotPlant> plant_;
  std::unique_ptr<OdeIntegrator> integrator_;
  std::unique_ptr<SensorModel> sensors_;
  std::vector<double> u_;
  std::uint64_t ticks_ = 0;
  // Sensor latency: the samples of the last L + 1 ticks, the one of tick k in slot k mod (L + 1).
  std::vector<HalState> samples_;
  std::array<ActiveDisturbance, kMaxActiveDisturbances> active_{};
  std::size_t active_count_ = 0;
  std::size_t next_scheduled_ = 0;   // config_.disturbances sorted by start time at configure
  GroundTruth truth_;
};

}  // namespace groove::sim
