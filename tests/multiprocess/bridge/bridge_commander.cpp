// Test commander for the bridge: answers every hal/state tick k with a wbc/command for tick k
// that holds the standing posture of the bridge's parameter file by joint PD (kp 400 N m/rad,
// kd 10 N m s/rad, no feed-forward). --nan-after T --nan-count N: the answers to the N ticks
// from T ticks after the first hal/state it sees carry a NaN feed-forward torque instead (they
// must be rejected and counted). Relative to the first tick: the bridge runs freely until the
// commander is discovered.
// Runs until SIGINT/SIGTERM (the multi-process test kills it with SIGKILL).
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>

#include "groove/bridge/bridge_config.hpp"
#include "groove/runtime/command_line.hpp"
#include "groove/runtime/conversions.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/shutdown.hpp"

namespace {

using namespace groove;
using namespace std::chrono_literals;

std::uint64_t count_option(const runtime::CommandLine& command_line, const char* name) {
  const auto text = command_line.value(name);
  return text ? std::strtoull(text->c_str(), nullptr, 10) : 0;
}

int commander_main(const runtime::CommandLine& command_line) {
  const bridge::LoadedBridge loaded = bridge::load_bridge(command_line.parameters());
  const std::uint64_t nan_after = count_option(command_line, "nan-after");
  const std::uint64_t nan_count = count_option(command_line, "nan-count");

  runtime::Participant participant(command_line.dds_options(), "bridge-commander");
  runtime::Subscriber<msg::HalState> state_reader(participant, runtime::topics::kHalState);
  runtime::Publisher<msg::WbcCommand> command_writer(participant, runtime::topics::kWbcCommand);
  msg::HalState state_msg;
  msg::WbcCommand command_msg;
  JointCommand command;
  command.q_des_rad = loaded.config.standing_q_rad;
  command.kp_Nm_rad.setConstant(400.0);
  command.kd_Nm_s_rad.setConstant(10.0);
  std::uint64_t answered = 0, nan_sent = 0;
  std::optional<std::uint64_t> nan_from;
  while (!runtime::shutdown_requested()) {
    state_reader.wait(20ms);
    while (state_reader.take(state_msg)) {
      const std::uint64_t k = state_msg.header().tick();
      if (!nan_from) nan_from = k + nan_after;
      command.tick = k;
      const bool poison = k >= *nan_from && k < *nan_from + nan_count;
      command.tau_ff_Nm[0] = poison ? std::numeric_limits<double>::quiet_NaN() : 0.0;
      runtime::to_msg(command, command_msg);
      command_msg.header().stamp_ns(state_msg.header().stamp_ns());
      command_writer.publish(command_msg);
      ++answered;
      if (poison && ++nan_sent == nan_count) {
        GROOVE_LOG_INFO("sent %llu NaN commands (ticks %llu..%llu)", static_cast<unsigned long long>(nan_sent),
                        static_cast<unsigned long long>(*nan_from), static_cast<unsigned long long>(k));
      }
    }
  }
  GROOVE_LOG_INFO("answered %llu ticks", static_cast<unsigned long long>(answered));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return groove::runtime::run_main(
      "bridge-commander", argc, argv, "bridge_commander --config BRIDGE.yaml [--nan-after T --nan-count N]",
      {{"nan-after", groove::runtime::OptionKind::kValue, "ticks after the first one seen until the NaN commands"},
       {"nan-count", groove::runtime::OptionKind::kValue, "number of NaN commands"}},
      commander_main);
}
