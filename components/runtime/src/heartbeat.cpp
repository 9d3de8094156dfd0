#include "groove/runtime/heartbeat.hpp"

#include <cstdlib>

#include "groove/runtime/conversions.hpp"

namespace groove::runtime {

std::string process_name_from_environment(const std::string& default_name) {
  const char* name = std::getenv("GROOVE_PROCESS_NAME");
  return name != nullptr && *name != '\0' ? std::string(name) : default_name;
}

HeartbeatPublisher::HeartbeatPublisher(Participant& participant, const std::string& default_name,
                                       double control_period_s, std::chrono::milliseconds interval)
    : publisher_(participant, topics::kHeartbeat),
      name_(process_name_from_environment(default_name)),
      period_s_(control_period_s) {
  message_.process_name(name_.substr(0, 31));
  message_.period_s(period_s_);
  thread_ = std::thread([this, interval] { run(interval); });
}

HeartbeatPublisher::~HeartbeatPublisher() {
  state_.store(ProcessState::kStopping);
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  publish_once();  // tell the supervisor this process is stopping on purpose
}

void HeartbeatPublisher::publish_once() {
  message_.state(to_msg(state_.load()));
  message_.last_tick(last_tick_.load());
  message_.header().tick(last_tick_.load());
  message_.header().stamp_ns(static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count()));
  publisher_.publish(message_);
}

void HeartbeatPublisher::run(std::chrono::milliseconds interval) {
  while (!stop_.load()) {
    publish_once();
    const auto wake = std::chrono::steady_clock::now() + interval;
    while (!stop_.load() && std::chrono::steady_clock::now() < wake) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
}

}  // namespace groove::runtime
