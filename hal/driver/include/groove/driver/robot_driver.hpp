#pragma once
// The hardware-abstraction interface every robot back end implements: the simulated plant
// (hal/sim), a HyQ hardware driver, and the mock used by unit tests. The bridge loop talks only to
// this interface (through the SafetyLayer), so it does not change between them.
//
// Lifecycle (ros2_control-style, enforced here once for every implementation):
//
//     kUnconfigured --configure()--> kInactive --activate()--> kActive
//          ^                            ^  |                     |
//          |                            |  +---configure()       |
//          +--------configure()---- kError <---any hook failure--+
//                                       ^---deactivate()-- kActive -> kInactive
//
//   - configure(cfg): allowed from kUnconfigured, kInactive and kError (re-configuring is how a
//     driver recovers from kError). May allocate and open devices. A hook that throws (e.g. a
//     parameter file that fails validation) is caught here: configure() returns kInvalidConfig
//     with the exception's message as last_error().
//   - activate(): kInactive -> kActive. From here read()/write() exchange data with the robot.
//   - deactivate(): kActive -> kInactive. The implementation leaves the actuators in a passive,
//     safe state (zero torque / valves closed).
//   - read()/write(): only in kActive; elsewhere they return kNotActive and touch nothing.
//     They never throw, never allocate and never block longer than the implementation's
//     documented bound. A failing hook moves the driver to kError and keeps its text in
//     last_error() (fixed-size buffer, truncated).
//
// The driver's lifecycle is not the safety mode: an active driver streams data while the
// SafetyLayer decides whether the torques it is given are the controller's, damping or zero.
//
// ---------------------------------------------------------------------------------------------
// What a HyQ hardware driver must implement (the bridge code and the SafetyLayer stay the same)
// ---------------------------------------------------------------------------------------------
// HyQ's joints are hydraulic (HFE, KFE) and electric (HAA) actuators, each closed in a joint-level
// torque loop on the robot's own real-time computer (800 Hz in Focchi et al.; the loop consumes a
// torque reference and tracks it with the load-cell/torque-sensor feedback). The driver is the
// thin link between that computer and the bridge:
//   1. Joint order and signs. Map HyQ's joints by name ({lf,rf,lh,rh}_{haa,hfe,kfe}_joint) into
//      the project order of robot.hpp (LF, RF, LH, RH × HAA, HFE, KFE), never by the order of the
//      robot's own bus or of a URDF parse. Angles follow the URDF's zero and axis conventions
//      (shared/reference/hyq/FACTS.md §2.4): if the hardware encoders use another zero or sign,
//      the driver converts, per joint, at configure time from a calibration file.
//   2. Units. SI everywhere: q in rad, q̇ in rad/s, τ in N m, IMU angular velocity in rad/s in the
//      IMU frame, specific force in m/s² in the IMU frame, orientation as a unit quaternion
//      (w, x, y, z) of the IMU in the world (z up). Hydraulic pressures or cylinder forces are
//      converted to joint torque by the driver (lever-arm geometry of the cylinder), not upstream.
//   3. read(HalState&): fill every field of one consistent sample: encoder angles, joint
//      velocities (the driver's own differentiation/filtering, with its delay documented),
//      measured torques from the load cells, IMU, contact switches if fitted; set stamp_ns from
//      CLOCK_MONOTONIC at the time of acquisition. The bridge sets `tick`. read() must not wait
//      for a new sample longer than one HAL period; a missing sample is kTimeout, not a block.
//   4. write(const TorqueCommand&): forward the 12 torque references to the joint-level loops
//      within the same HAL period. The torque is already resolved and limited by the
//      SafetyLayer (feed-forward + joint PD + soft limits, clamped to the URDF effort limits); the
//      driver applies it as is and does not add its own PD. Valve/driver saturation remains the
//      hardware's business.
//   5. Timing. One read() and one write() per HAL tick (1 kHz nominal), both bounded and
//      non-blocking; any communication loss or a hardware-side fault flag is kCommunicationError
//      or kHardwareFault, which puts the driver in kError and the SafetyLayer in kFault.
//   6. Independent hardware watchdog. The robot computer must go passive by itself if write()s
//      stop arriving (bridge crash): the SafetyLayer's watchdog only covers a silent controller.
//   7. deactivate(): command zero torque / close the servo valves, and return only once the
//      robot acknowledged it.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "groove/types/hal.hpp"

namespace groove::driver {

// Result of a driver call. kOk is the only success value.
enum class DriverStatus : std::uint8_t {
  kOk = 0,
  kNotActive,           // read()/write() outside kActive; nothing was exchanged
  kInvalidTransition,   // lifecycle call not allowed from the current state
  kInvalidConfig,       // configure(): the configuration was rejected (see last_error())
  kTimeout,             // no fresh sample within the HAL period
  kCommunicationError,  // link to the robot lost or corrupted
  kHardwareFault,       // the robot reports a fault (actuator, sensor, power)
};

enum class DriverState : std::uint8_t { kUnconfigured = 0, kInactive, kActive, kError };

std::string_view to_string(DriverStatus status);
std::string_view to_string(DriverState state);

// Configure-time settings common to every driver. Implementation-specific parameters live in
// the file named by parameters_file (the sim's plant and terrain, a hardware driver's
// calibration), which the driver reads in on_configure().
struct DriverConfig {
  double period_s = 0.0;          // HAL tick period, s; > 0
  std::string parameters_file;    // driver-specific parameters; may be empty if the driver needs none
};

// The torques a driver applies for one HAL tick, project joint order, N m.
struct TorqueCommand {
  std::uint64_t tick = 0;         // HAL tick these torques are computed for
  JointVector tau_Nm{JointVector::Zero()};
};

class RobotDriver {
 public:
  static constexpr std::size_t kErrorTextCapacity = 256;

  virtual ~RobotDriver() = default;
  RobotDriver(const RobotDriver&) = delete;
  RobotDriver& operator=(const RobotDriver&) = delete;

  DriverStatus configure(const DriverConfig& config);
  DriverStatus activate();
  DriverStatus deactivate();

  // One sample of the robot's sensors into `state` (tick is left for the caller to set).
  DriverStatus read(HalState& state) noexcept;
  // Applies `command` until the next write().
  DriverStatus write(const TorqueCommand& command) noexcept;

  DriverState state() const { return state_; }
  // Text of the last failure; empty if there was none since the last successful configure().
  std::string_view last_error() const { return {error_text_.data(), error_length_}; }

 protected:
  RobotDriver() = default;

  // Implementation hooks, called only from an allowed lifecycle state. Returning anything but
  // kOk moves the driver to kError; call set_error() first to say why.
  virtual DriverStatus on_configure(const DriverConfig& config) = 0;
  virtual DriverStatus on_activate() = 0;
  virtual DriverStatus on_deactivate() = 0;
  virtual DriverStatus on_read(HalState& state) noexcept = 0;
  virtual DriverStatus on_write(const TorqueCommand& command) noexcept = 0;

  // Keeps `text` (truncated to kErrorTextCapacity) as last_error(); allocation-free.
  void set_error(std::string_view text) noexcept;

 private:
  DriverStatus finish(DriverStatus status, DriverState on_success) noexcept;

  DriverState state_ = DriverState::kUnconfigured;
  std::array<char, kErrorTextCapacity> error_text_{};
  std::size_t error_length_ = 0;
};

}  // namespace groove::driver
