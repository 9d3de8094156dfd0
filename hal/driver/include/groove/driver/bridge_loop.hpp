#pragma once
// The HAL loop of groove-bridge, over any RobotDriver: the bridge's clock (lockstep or real
// time), the lockstep command gate, the mode-request queue, the SafetyLayer between the
// controller and the driver, the hal/status report, and for a SimulatedDriver its ground truth
// and disturbances. The loop reaches the topics through BridgeIo and the time through LoopClock
// (bridge_io.hpp): no middleware here, so the whole loop is unit-tested with a mock driver and a
// fake BridgeIo (tests/unit/driver/bridge_loop_test.cpp).
//
// @system BridgeLoop
//   inputs    wbc/command (JointCommand, header tick = the hal/state tick it answers),
//             system/mode (ModeRequest + requester, reason), sim/disturbance (simulated drivers)
//   outputs   hal/state every tick, sim/ground_truth every tick (simulated drivers),
//             hal/status every round(rate_hz / status_rate_hz) ticks and once at the end,
//             the heartbeat's state (ready; running while the safety mode is active; fault) and tick
//   state     tick k, the SafetyLayer, the StatusReporter, the requests carried into tick 0,
//             the real-time deadline, counters (BridgeCounters)
//   parameters BridgeLoopConfig
//
// start(): heartbeat ready; with start_wait_s > 0 wait up to that long for a controller and
// start_readers hal/state readers (BridgeIo::wait_for_peers); with start_on_activation then hold
// tick 0, up to start_wait_s again, until an activation request was taken, and handle it at
// tick 0 (a lockstep scenario then starts at the same tick every run).
//
// tick() k:
//   1. driver.read → hal/state k (stamp: lockstep k · period in ns, real time the clock at the
//      tick's start) and, for a SimulatedDriver, its ground truth k; a failed read is a driver fault.
//   2. The command gate. Lockstep, while a wbc/command writer is matched and a hal/state was put on
//      the wire: wait until a command answering the newest hal/state sent (tick k; older when fault
//      injection dropped or held hal/state k back) or a newer one came from the transport, valid
//      or not, or lockstep_timeout_s passed (a lockstep timeout: the SafetyLayer's watchdog counts
//      the ticks). Real time: no wait, the freshest. Of several commands taken in one tick the one
//      answering the newest tick is kept; an older one after it is counted as stale.
//   3. The system/mode requests taken (at most kMaxModeRequestsPerTick a tick, in order; the
//      rest dropped with a warning), and for a SimulatedDriver the disturbances (from this tick on).
//   4. SafetyLayer::step → driver.write (a simulated robot advances to k + 1); a failed write is a
//      driver fault from the next tick on. The heartbeat follows the safety mode.
//   5. hal/status every status period. Real time: sleep to the next absolute deadline; a tick that
//      ends after it is an overrun (counted in hal/status) and the schedule is re-anchored at its
//      end instead of bursting to catch up.
// finish(): heartbeat stopping, the stop line (ticks, simulated and wall time, real-time factor,
// every counter), a last hal/status. The driver's lifecycle (configure, activate, deactivate) is
// the caller's: run() needs an active driver and leaves it active.
//
// tick() is allocation-free, exception-free and lock-free given a BridgeIo that is; the log lines
// (events only, never one per tick: repeated ones are logged the first time and every 1000th)
// are formatted into a fixed buffer.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "groove/driver/bridge_io.hpp"
#include "groove/driver/robot_driver.hpp"
#include "groove/driver/safety_layer.hpp"
#include "groove/driver/simulated_driver.hpp"
#include "groove/driver/status_report.hpp"

namespace groove::driver {

enum class ClockMode : std::uint8_t {
  kLockstep = 0,  // tick k + 1 only after the command answering tick k (or the timeout)
  kRealtime,      // absolute-deadline pacing on the LoopClock, the freshest command
};
// "lockstep" / "realtime".
const char* to_string(ClockMode clock);

struct BridgeLoopConfig {
  double rate_hz = 0.0;               // HAL rate, Hz, > 0 (period 1 / rate_hz)
  ClockMode clock = ClockMode::kLockstep;
  double lockstep_timeout_s = 0.0;    // > 0: longest lockstep wait for a tick's command
  double status_rate_hz = 0.0;        // > 0: hal/status rate (at most rate_hz)
  double start_wait_s = 0.0;          // >= 0: the start-up waits (0: start at once)
  int start_readers = 1;              // >= 0: hal/state readers the start-up wait means
  bool start_on_activation = false;   // hold tick 0 until an activation arrived (up to start_wait_s)
  double duration_s = 0.0;            // >= 0: stop after this much robot time (0: until stop_requested)
  SafetyConfig safety;                // validated by the SafetyLayer

  // Throws std::invalid_argument naming the field and the value (not the safety config's).
  void validate() const;
};

struct BridgeCounters {
  std::uint64_t lockstep_timeouts = 0;
  std::uint64_t driver_failures = 0;       // failed write()s
  std::uint64_t command_rejects = 0;       // by the conversion, plus the stale ones
  std::uint64_t stale_commands = 0;        // taken after a newer one in the same tick
  std::uint64_t mode_requests_dropped = 0; // beyond kMaxModeRequestsPerTick in one tick
  std::uint64_t disturbances_applied = 0;
  std::uint64_t disturbances_refused = 0;
};

class BridgeLoop {
 public:
  static constexpr std::size_t kMaxModeRequestsPerTick = 16;

  // Validates the config (std::invalid_argument, also the SafetyLayer's). A driver that is a
  // SimulatedDriver gets its ground truth published and the disturbances applied. `driver`, `io`
  // and `clock` must outlive the loop.
  BridgeLoop(const BridgeLoopConfig& config, RobotDriver& driver, BridgeIo& io, LoopClock& clock);
  BridgeLoop(const BridgeLoop&) = delete;
  BridgeLoop& operator=(const BridgeLoop&) = delete;

  // start(), tick() until stop_requested() or duration_s, finish(). Returns the ticks run.
  std::uint64_t run();

  void start();
  // True once the run is over: stop requested, or duration_s reached.
  bool done() const;
  void tick();
  void finish();

  std::uint64_t ticks() const { return k_; }  // ticks run; the next tick's number
  const BridgeCounters& counters() const { return counters_; }
  const SafetyLayer& safety() const { return safety_; }
  const StatusReporter& reporter() const { return reporter_; }
  SimulatedDriver* simulated() const { return simulated_; }
  const BridgeLoopConfig& config() const { return config_; }
  std::int64_t period_ns() const { return period_ns_; }

 private:
  void take_mode_requests(std::uint64_t k, std::size_t& count);
  bool activation_taken() const;
  void take_command_for(std::uint64_t k);
  void take_disturbances(std::uint64_t k);
  double robot_time_s() const;
  void logf(LogLevel level, const char* format, ...) __attribute__((format(printf, 3, 4)));

  BridgeLoopConfig config_;
  RobotDriver& driver_;
  SimulatedDriver* simulated_;  // driver_ if it is one, else null
  BridgeIo& io_;
  LoopClock& clock_;
  SafetyLayer safety_;
  StatusReporter reporter_;
  double period_s_;
  std::int64_t period_ns_;
  std::int64_t lockstep_timeout_ns_;
  std::uint64_t status_every_;
  std::uint64_t last_tick_;  // 0: no limit

  // Everything a tick touches lives here: nothing is allocated per tick.
  HalState state_;
  GroundTruth truth_;
  JointCommand command_, incoming_;
  CommandReject reject_;
  bool have_command_ = false;
  ModeRequestSample request_sample_;
  Disturbance disturbance_;
  std::array<ModeRequest, kMaxModeRequestsPerTick> requests_{};
  std::size_t carried_requests_ = 0;  // taken before tick 0, handled at tick 0
  bool driver_fault_ = false;
  std::uint64_t k_ = 0;
  std::uint64_t writes_ = 0;          // successful driver writes
  std::int64_t wall_start_ns_ = 0;
  std::int64_t deadline_ns_ = 0;
  std::int64_t previous_start_ns_ = 0;
  std::int64_t status_stamp_ns_ = 0;  // of the last hal/status published
  BridgeCounters counters_;
  std::array<char, 1024> log_line_{};
};

}  // namespace groove::driver
