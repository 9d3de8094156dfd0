// groove-mode: the operator's requests. To the bridge's safety layer on system/mode:
//
//   groove-mode activate|damping|estop|reset [--requester NAME] [--reason TEXT] [--wait-s S]
//
// and to the planner on operator/command (latched: a planner started later still gets the last):
//
//   groove-mode stand|crawl|stop|sit-down [--step-length M | --speed M/S] [--yaw-rate RAD/S]
//
// Waits (up to --wait-s, default 5 s) for a reader of the topic (the bridge, the planner) to be
// discovered, publishes, and waits (same bound) until every matched reader acknowledged it.
// Exit 0 when acknowledged; 1 with a message naming what did not happen otherwise. Whether the
// request changed anything is the receiver's decision: see hal/status (mode, last_event) and the
// planner's log and planner/reference (mode).

#include <chrono>
#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <optional>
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

std::optional<ModeRequest> parse_request(const std::string& word) {
  if (word == "activate") return ModeRequest::kActivate;
  if (word == "damping") return ModeRequest::kDamping;
  if (word == "estop") return ModeRequest::kEStop;
  if (word == "reset") return ModeRequest::kReset;
  return std::nullopt;
}

std::optional<OperatorAction> parse_action(const std::string& word) {
  if (word == "stand") return OperatorAction::kStand;
  if (word == "crawl") return OperatorAction::kCrawl;
  if (word == "stop") return OperatorAction::kStop;
  if (word == "sit-down") return OperatorAction::kSitDown;
  return std::nullopt;
}

double number_option(const runtime::CommandLine& command_line, const char* name, double fallback) {
  const auto text = command_line.value(name);
  if (!text) return fallback;
  char* end = nullptr;
  const double value = std::strtod(text->c_str(), &end);
  if (*end != '\0' || !std::isfinite(value)) throw runtime::UsageError(std::string("--") + name + ": not a number: " + *text);
  return value;
}

// Publishes one message on `spec` once a reader is matched and waits for every matched reader's
// acknowledgment. The writer is made here rather than with runtime::Publisher, which does not
// offer wait_for_acknowledgments(); same topic, type and QoS class. True when acknowledged.
template <class Message>
bool send_acknowledged(runtime::Participant& participant, const runtime::TopicSpec<Message>& spec, Message& message,
                       double wait_s, const std::string& what) {
  const std::string topic_name(spec.name);
  dds::Topic& topic =
      participant.topic(topic_name, dds::TypeSupport(new typename runtime::PubSubTypeOf<Message>::type()));
  dds::Publisher* publisher = participant.dds().create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  dds::DataWriter* writer =
      publisher != nullptr ? publisher->create_datawriter(&topic, runtime::writer_qos(spec.qos)) : nullptr;
  if (writer == nullptr) throw std::runtime_error("cannot create a writer for '" + topic_name + "'");

  bool acknowledged = false;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(wait_s));
  dds::PublicationMatchedStatus matched;
  while (writer->get_publication_matched_status(matched) == ReturnCode_t::RETCODE_OK && matched.current_count == 0 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (matched.current_count == 0) {
    GROOVE_LOG_ERROR("no %s reader found on domain %u within %.1f s", topic_name.c_str(),
                     participant.options().domain_id, wait_s);
  } else {
    message.header().source("groove-mode");
    message.header().stamp_ns(static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count()));
    const auto remaining = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - std::chrono::steady_clock::now());
    const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(remaining);
    const eprosima::fastrtps::Duration_t ack_wait(static_cast<std::int32_t>(std::max<std::int64_t>(0, seconds.count())),
                                                  static_cast<std::uint32_t>(std::max<std::int64_t>(0, (remaining - seconds).count())));
    if (!writer->write(&message)) {
      GROOVE_LOG_ERROR("%s: '%s' could not be written", topic_name.c_str(), what.c_str());
    } else if (writer->wait_for_acknowledgments(ack_wait) != ReturnCode_t::RETCODE_OK) {
      GROOVE_LOG_ERROR("%s: '%s' was not acknowledged by %d reader(s) within %.1f s", topic_name.c_str(), what.c_str(),
                       matched.current_count, wait_s);
    } else {
      GROOVE_LOG_INFO("%s: '%s' acknowledged by %d reader(s)", topic_name.c_str(), what.c_str(), matched.current_count);
      acknowledged = true;
    }
  }
  publisher->delete_contained_entities();
  participant.dds().delete_publisher(publisher);
  return acknowledged;
}

int mode_main(const runtime::CommandLine& command_line) {
  if (command_line.positionals().size() != 1) {
    throw runtime::UsageError("expected exactly one request: activate, damping, estop, reset (bridge) or stand, crawl, "
                              "stop, sit-down (planner)");
  }
  const std::string& word = command_line.positionals()[0];
  const auto request = parse_request(word);
  const auto action = parse_action(word);
  if (!request && !action) {
    throw runtime::UsageError("request '" + word +
                              "': must be activate, damping, estop, reset, stand, crawl, stop or sit-down");
  }
  const double wait_s = number_option(command_line, "wait-s", 5.0);
  if (!(wait_s > 0.0)) throw runtime::UsageError("--wait-s: a time > 0 in s");
  runtime::Participant participant(command_line.dds_options(), "groove-mode");

  if (request) {
    const std::string requester = command_line.value("requester").value_or("groove-mode");
    const std::string reason = command_line.value("reason").value_or("operator request");
    if (requester.empty() || requester.size() > 32) throw runtime::UsageError("--requester: 1 to 32 characters");
    if (reason.size() > 96) throw runtime::UsageError("--reason: at most 96 characters");
    msg::ModeRequest message;
    runtime::to_msg(*request, message);
    message.requester(requester);
    message.reason(reason);
    return send_acknowledged(participant, runtime::topics::kSystemMode, message, wait_s, word + " (" + requester + ": " + reason + ")")
               ? 0
               : 1;
  }
  OperatorCommand command;
  command.action = *action;
  command.step_length_m = number_option(command_line, "step-length", 0.0);
  command.forward_speed_m_s = number_option(command_line, "speed", 0.0);
  command.yaw_rate_rad_s = number_option(command_line, "yaw-rate", 0.0);
  if (command.step_length_m < 0.0) {
    throw runtime::UsageError("--step-length must be > 0 (crawl backwards with a negative --speed)");
  }
  if (command.action == OperatorAction::kCrawl && command.step_length_m == 0.0 && command.forward_speed_m_s == 0.0) {
    throw runtime::UsageError("crawl needs --step-length M (> 0) or --speed M/S (not 0; < 0 crawls backwards)");
  }
  msg::OperatorCommand message;
  runtime::to_msg(command, message);
  return send_acknowledged(participant, runtime::topics::kOperatorCommand, message, wait_s, word) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  using groove::runtime::OptionKind;
  return groove::runtime::run_main(
      "groove-mode", argc, argv,
      "groove-mode activate|damping|estop|reset [--requester NAME] [--reason TEXT] [--wait-s S] [options]\n"
      "       groove-mode stand|crawl|stop|sit-down [--step-length M | --speed M/S] [--yaw-rate RAD/S] [options]",
      {{"requester", OptionKind::kValue, "bridge requests: who asks (logged by the bridge; default groove-mode)"},
       {"reason", OptionKind::kValue, "bridge requests: why (logged by the bridge, shown in hal/status)"},
       {"step-length", OptionKind::kValue, "crawl: step length per cycle, m"},
       {"speed", OptionKind::kValue, "crawl: forward speed, m/s, < 0 backwards (instead of --step-length)"},
       {"yaw-rate", OptionKind::kValue, "crawl: yaw rate, rad/s (0)"},
       {"wait-s", OptionKind::kValue, "longest wait for the receiver and for its acknowledgment (5)"}},
      mode_main);
}
