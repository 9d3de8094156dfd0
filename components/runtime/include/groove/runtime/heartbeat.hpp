#pragma once
// Publishes `system/heartbeat` for this process at a fixed rate from a thread of its own, so a
// process blocked waiting for its inputs (lockstep) still shows it is alive. The control loop only
// stores its state and last tick in atomics: no lock, no DDS call on the control path.
//
// The process name is $GROOVE_PROCESS_NAME when groove-launch started the process (the name in
// the launch file), else the name given here.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <thread>

#include "groove/runtime/pubsub.hpp"
#include "groove/types/state.hpp"

namespace groove::runtime {

class HeartbeatPublisher {
 public:
  HeartbeatPublisher(Participant& participant, const std::string& default_name, double control_period_s,
                     std::chrono::milliseconds interval = std::chrono::milliseconds(200));
  ~HeartbeatPublisher();
  HeartbeatPublisher(const HeartbeatPublisher&) = delete;
  HeartbeatPublisher& operator=(const HeartbeatPublisher&) = delete;

  void set_state(ProcessState state) { state_.store(state); }
  void set_last_tick(std::uint64_t tick) { last_tick_.store(tick); }
  const std::string& process_name() const { return name_; }

 private:
  void run(std::chrono::milliseconds interval);
  void publish_once();

  Publisher<msg::Heartbeat> publisher_;
  std::string name_;
  double period_s_;
  std::atomic<ProcessState> state_{ProcessState::kStarting};
  std::atomic<std::uint64_t> last_tick_{0};
  std::atomic<bool> stop_{false};
  msg::Heartbeat message_;
  std::thread thread_;
};

// The process name a process should report: $GROOVE_PROCESS_NAME, else `default_name`.
std::string process_name_from_environment(const std::string& default_name);

}  // namespace groove::runtime
