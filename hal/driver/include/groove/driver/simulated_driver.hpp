#pragma once
// What every simulated robot offers besides the RobotDriver interface: the ground truth of the
// simulation (`sim/ground_truth`) and external disturbances (`sim/disturbance`). The SUNDIALS
// plant (hal/sim's SimDriver) implements it, and so will every further plant (the MuJoCo one of
// Step 16): the bridge loop (bridge_loop.hpp) publishes the ground truth and applies the
// disturbances of any SimulatedDriver, and of a plain RobotDriver (hardware, the mock) neither.
//
//   ground_truth()   the true state of the robot at the sample of the last read(): base pose and
//                    twist, CoM, per foot position, contact flag, force, slip velocity, contact
//                    normal and mu. Its tick is the caller's to set.
//   time_s()         simulated time of the current tick (the start of the next write()), s.
//   insert(d, t)     an external wrench on a named link from simulated time t on, for
//                    d.duration_s; a start in the past applies from the next write() on.
//   add_disturbance(d)  insert(d, time_s()): from the next write() on.
// All three are allocation-free and exception-free; a refused disturbance is a status.

#include <cstdint>
#include <string_view>

#include "groove/driver/robot_driver.hpp"
#include "groove/types/state.hpp"

namespace groove::driver {

enum class DisturbanceStatus : std::uint8_t {
  kOk = 0,
  kUnknownBody,   // no link of that name
  kInvalid,       // a non-finite value, a duration <= 0, or the driver is not configured
  kTooMany,       // the driver's limit of simultaneous disturbances is reached
};
std::string_view to_string(DisturbanceStatus status);

class SimulatedDriver : public RobotDriver {
 public:
  virtual const GroundTruth& ground_truth() const noexcept = 0;
  virtual double time_s() const noexcept = 0;
  virtual DisturbanceStatus insert(const Disturbance& disturbance, double start_s) noexcept = 0;

  DisturbanceStatus add_disturbance(const Disturbance& disturbance) noexcept {
    return insert(disturbance, time_s());
  }

 protected:
  SimulatedDriver() = default;
};

}  // namespace groove::driver
