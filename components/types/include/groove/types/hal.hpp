#pragma once
// Plain data exchanged with the hardware abstraction layer: what a driver reads from the robot and
// what it is asked to apply. No middleware types here; components/runtime converts these to and
// from the `hal/state`, `hal/status` and `wbc/command` messages.

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "groove/types/robot.hpp"

namespace groove {

// Sensor readings of one HAL tick. Joint vectors in project order (LF, RF, LH, RH × HAA, HFE, KFE).
struct ImuReading {
  Eigen::Quaterniond q_WI{Eigen::Quaterniond::Identity()};  // IMU orientation in world (w, x, y, z)
  Eigen::Vector3d w_I{Eigen::Vector3d::Zero()};             // angular velocity, IMU frame, rad/s
  Eigen::Vector3d specific_force_I{Eigen::Vector3d::Zero()};  // accelerometer, IMU frame, m/s²
};

struct HalState {
  std::uint64_t tick = 0;
  std::int64_t stamp_ns = 0;   // time of the reading on the bridge clock
  JointVector q_rad{JointVector::Zero()};
  JointVector qd_rad_s{JointVector::Zero()};
  JointVector tau_measured_Nm{JointVector::Zero()};
  ImuReading imu;
  bool has_contact_switches = false;
  FootFlags contact_switch{};
};

// What the controller asks of the joints: tau = tau_ff + kp (q_des − q) + kd (qd_des − qd).
// kp = kd = 0 is pure torque control.
struct JointCommand {
  std::uint64_t tick = 0;      // tick of the state this command answers
  JointVector tau_ff_Nm{JointVector::Zero()};
  JointVector q_des_rad{JointVector::Zero()};
  JointVector qd_des_rad_s{JointVector::Zero()};
  JointVector kp_Nm_rad{JointVector::Zero()};
  JointVector kd_Nm_s_rad{JointVector::Zero()};
};

enum class HalMode : std::uint8_t { kIdle = 0, kActive = 1, kDamping = 2, kEStop = 3, kFault = 4 };

// Requests on `system/mode`.
enum class ModeRequest : std::uint8_t { kActivate = 0, kDamping = 1, kEStop = 2, kReset = 3 };

// What the safety layer did, cumulative since start, reported on `hal/status`.
struct HalStatus {
  std::uint64_t tick = 0;
  HalMode mode = HalMode::kIdle;
  std::uint32_t watchdog_trips = 0;
  std::uint32_t rejected_commands = 0;    // NaN/Inf, out of range, stale tick
  std::uint32_t clamped_commands = 0;     // commands with at least one torque clamped to its limit
  std::uint32_t soft_limit_events = 0;
  double period_mean_s = 0.0;
  double period_max_s = 0.0;
  std::uint32_t overruns = 0;             // real-time ticks that missed their deadline
  std::array<char, 96> last_event{};      // NUL-terminated cause of the last mode change or rejection
};

}  // namespace groove
