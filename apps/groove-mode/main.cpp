// groove-mode: sends one request to the bridge's safety layer on system/mode and confirms that
// the bridge received it.
//
//   groove-mode activate|damping|estop|reset [--requester NAME] [--reason TEXT] [--wait-s S]
//
// Waits (up to --wait-s, default 5 s) for a system/mode reader (the bridge) to be discovered,
// publishes the request, and waits (same bound) until every matched reader acknowledged it.
// Exit 0 when acknowledged; 1 with a message naming what did not happen otherwise. Whether the
// request changed the mode is the bridge's decision: see hal/status (mode, last_event).

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "groove/runtime/command_line.hpp"
#include "groove/runtime/conversions.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/participant.hpp"
#include "groove/runtime/qos.hpp"
#include "groove/runtime/topics.hpp"

namespace {

using namespace groove;
namespace dds = eprosima::fastdds::dds;

ModeRequest parse_request(const std::string& word) {
  if (word == "activate") return ModeRequest::kActivate;
  if (word == "damping") return ModeRequest::kDamping;
  if (word == "estop") return ModeRequest::kEStop;
  if (word == "reset") return ModeRequest::kReset;
  throw runtime::UsageError("request '" + word + "': must be activate, damping, estop or reset");
}

int mode_main(const runtime::CommandLine& command_line) {
  if (command_line.positionals().size() != 1) {
    throw runtime::UsageError("expected exactly one request: activate, damping, estop or reset");
  }
  const ModeRequest request = parse_request(command_line.positionals()[0]);
  const std::string requester = command_line.value("requester").value_or("groove-mode");
  const std::string reason = command_line.value("reason").value_or("operator request");
  if (requester.empty() || requester.size() > 32) throw runtime::UsageError("--requester: 1 to 32 characters");
  if (reason.size() > 96) throw runtime::UsageError("--reason: at most 96 characters");
  const std::string wait_text = command_line.value("wait-s").value_or("5");
  char* end = nullptr;
  const double wait_s = std::strtod(wait_text.c_str(), &end);
  if (*end != '\0' || !(wait_s > 0.0) || !std::isfinite(wait_s)) throw runtime::UsageError("--wait-s: a time > 0 in s");
  const auto wait = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(wait_s));

  runtime::Participant participant(command_line.dds_options(), "groove-mode");
  // The writer is made here rather than with runtime::Publisher, which does not offer
  // wait_for_acknowledgments(); same topic, type and QoS class.
  const auto& spec = runtime::topics::kSystemMode;
  dds::Topic& topic = participant.topic(std::string(spec.name),
                                        dds::TypeSupport(new runtime::PubSubTypeOf<msg::ModeRequest>::type()));
  dds::Publisher* publisher = participant.dds().create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  dds::DataWriter* writer =
      publisher != nullptr ? publisher->create_datawriter(&topic, runtime::writer_qos(spec.qos)) : nullptr;
  if (writer == nullptr) throw std::runtime_error("cannot create a writer for 'system/mode'");

  int exit_code = 1;
  const auto deadline = std::chrono::steady_clock::now() + wait;
  dds::PublicationMatchedStatus matched;
  while (writer->get_publication_matched_status(matched) == ReturnCode_t::RETCODE_OK && matched.current_count == 0 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (matched.current_count == 0) {
    GROOVE_LOG_ERROR("no system/mode reader (groove-bridge) found on domain %u within %.1f s",
                     participant.options().domain_id, wait_s);
  } else {
    msg::ModeRequest message;
    runtime::to_msg(request, message);
    message.header().source("groove-mode");
    message.header().stamp_ns(static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count()));
    message.requester(requester);
    message.reason(reason);
    const auto remaining = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - std::chrono::steady_clock::now());
    const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(remaining);
    const eprosima::fastrtps::Duration_t ack_wait(static_cast<std::int32_t>(seconds.count()),
                                                  static_cast<std::uint32_t>((remaining - seconds).count()));
    if (!writer->write(&message)) {
      GROOVE_LOG_ERROR("system/mode: the request could not be written");
    } else if (writer->wait_for_acknowledgments(ack_wait) != ReturnCode_t::RETCODE_OK) {
      GROOVE_LOG_ERROR("system/mode: '%s' was not acknowledged by %d reader(s) within %.1f s",
                       command_line.positionals()[0].c_str(), matched.current_count, wait_s);
    } else {
      GROOVE_LOG_INFO("'%s' acknowledged by %d system/mode reader(s) (requester %s: %s)",
                      command_line.positionals()[0].c_str(), matched.current_count, requester.c_str(), reason.c_str());
      exit_code = 0;
    }
  }
  publisher->delete_contained_entities();
  participant.dds().delete_publisher(publisher);
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  return groove::runtime::run_main(
      "groove-mode", argc, argv,
      "groove-mode activate|damping|estop|reset [--requester NAME] [--reason TEXT] [--wait-s S] [options]",
      {{"requester", groove::runtime::OptionKind::kValue, "who asks (logged by the bridge; default groove-mode)"},
       {"reason", groove::runtime::OptionKind::kValue, "why (logged by the bridge, shown in hal/status)"},
       {"wait-s", groove::runtime::OptionKind::kValue, "longest wait for the bridge and for its acknowledgment (5)"}},
      mode_main);
}
