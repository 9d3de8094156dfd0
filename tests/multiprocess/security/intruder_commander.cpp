// An intruder on the robot's network: writes wbc/command blindly, without reading anything (so it
// needs no peer to answer), every --period-ms until SIGINT/SIGTERM. Each command claims the tick
// 2^62 and zero torque without joint targets: a bridge that accepted a single one would end its
// lockstep wait on it and let the robot's joints go limp, which the run's figures would show.
// On exit it prints how many commands it wrote and the most wbc/command readers it ever matched.
// A participant that may not publish wbc/command fails at start ("cannot create a writer").
#include <algorithm>
#include <chrono>
#include <cstdlib>

#include "groove/runtime/command_line.hpp"
#include "groove/runtime/conversions.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/shutdown.hpp"

namespace {

using namespace groove;

int intruder_main(const runtime::CommandLine& command_line) {
  const auto period_text = command_line.value("period-ms");
  const long period_ms = period_text ? std::strtol(period_text->c_str(), nullptr, 10) : 2;
  if (period_ms < 1 || period_ms > 1000) throw runtime::UsageError("--period-ms must be 1..1000");

  runtime::Participant participant(command_line.dds_options(), "intruder-commander");
  runtime::Publisher<msg::WbcCommand> command_writer(participant, runtime::topics::kWbcCommand);
  JointCommand command;
  command.tick = std::uint64_t{1} << 62;
  msg::WbcCommand command_msg;
  runtime::to_msg(command, command_msg);
  GROOVE_LOG_INFO("writing wbc/command (tick %llu, zero torque) every %ld ms",
                  static_cast<unsigned long long>(command.tick), period_ms);

  unsigned long long written = 0;
  int most_matched = 0;
  while (!runtime::shutdown_requested()) {
    if (command_writer.publish(command_msg)) ++written;
    most_matched = std::max(most_matched, command_writer.matched_subscribers());
    runtime::sleep_unless_shutdown(std::chrono::milliseconds(period_ms));
  }
  GROOVE_LOG_INFO("intruder: %llu wbc/command written, at most %d reader(s) matched", written, most_matched);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return groove::runtime::run_main(
      "intruder-commander", argc, argv, "intruder_commander [--period-ms N] [DDS options]",
      {{"period-ms", groove::runtime::OptionKind::kValue, "ms between two commands (default 2)"}}, intruder_main);
}
