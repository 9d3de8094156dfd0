#pragma once
// Every groove topic, its message type and its QoS class, declared once. Publishers and
// subscribers take one of these constants, so a topic name or type can never be mistyped.
//
// QoS classes (qos.cpp turns them into DDS QoS):
//   kControlStream  per-tick data (hal/state, wbc/command, ...): reliable, keep-last 256, volatile.
//                   Keep-last keeps a writer from blocking when a reader dies; in lockstep a writer
//                   is never more than one sample ahead, so nothing is overwritten.
//   kStatus         periodic status (hal/status, heartbeat): reliable, keep-last 4, volatile.
//   kRequest        one-shot requests (system/mode, sim/disturbance): reliable, keep-last 16, volatile:
//                   a restarted bridge must not replay an old request.
//   kLatched        the operator's latest command: reliable, transient-local, keep-last 1, so a
//                   restarted planner gets it.

#include <cstdint>
#include <string_view>

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <groove/msg/controlPubSubTypes.h>
#include <groove/msg/estimationPubSubTypes.h>
#include <groove/msg/halPubSubTypes.h>
#include <groove/msg/operatorPubSubTypes.h>
#include <groove/msg/planningPubSubTypes.h>
#include <groove/msg/simPubSubTypes.h>
#include <groove/msg/systemPubSubTypes.h>

namespace groove::runtime {

enum class QosClass { kControlStream, kStatus, kRequest, kLatched };

// fastddsgen's type support of a groove message, with a deserialize() that never throws.
//
// The generated deserialize() turns only fastcdr's NotEnoughMemoryException (a truncated payload)
// into `false`. A payload with an unknown encapsulation or a boolean byte other than 0 or 1 makes
// fastcdr throw BadParamException out of it, and Fast DDS 2.9 lets that leave
// DataReader::take_next_sample() with the sample still first in the reader's history: every later
// take() throws again and the shell's loop ends (any participant on the domain could stop any
// groove process with one sample; tests/fuzz/README.md). Here every fastcdr exception is a
// `false`, on which Fast DDS drops the sample and take() goes on to the next one. groove's types
// have no sequences or unbounded strings, so deserializing allocates nothing and fastcdr's
// exceptions are the only ones it throws.
//
// On `false` the message holds whatever was read before the error. Each rejection is counted on
// the calling thread (rejected_on_this_thread()): Fast DDS deserializes a sample of these unkeyed
// types in the thread that takes it, so a reader knows what its own take() rejected
// (runtime::Subscriber counts and logs them).
template <class Generated>
class CheckedPubSubType : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      if (Generated::deserialize(payload, data)) return true;
    } catch (const eprosima::fastcdr::exception::Exception&) {
    }
    ++rejected_on_this_thread_;
    return false;
  }

  // Payloads this type (any instance) rejected on the calling thread since it started.
  static std::uint64_t rejected_on_this_thread() { return rejected_on_this_thread_; }

 private:
  inline static thread_local std::uint64_t rejected_on_this_thread_ = 0;
};

template <class Message>
struct PubSubTypeOf;

#define GROOVE_MESSAGE_TYPE(Message)                            \
  template <>                                                   \
  struct PubSubTypeOf<msg::Message> {                           \
    using type = CheckedPubSubType<msg::Message##PubSubType>;   \
  };
GROOVE_MESSAGE_TYPE(HalState)
GROOVE_MESSAGE_TYPE(HalStatus)
GROOVE_MESSAGE_TYPE(WbcCommand)
GROOVE_MESSAGE_TYPE(WbcGrf)
GROOVE_MESSAGE_TYPE(EstimatorState)
GROOVE_MESSAGE_TYPE(PlannerReference)
GROOVE_MESSAGE_TYPE(OperatorCommand)
GROOVE_MESSAGE_TYPE(ModeRequest)
GROOVE_MESSAGE_TYPE(Heartbeat)
GROOVE_MESSAGE_TYPE(GroundTruth)
GROOVE_MESSAGE_TYPE(Disturbance)
#undef GROOVE_MESSAGE_TYPE

template <class Message>
struct TopicSpec {
  using message_type = Message;
  std::string_view name;
  QosClass qos;
};

namespace topics {
inline constexpr TopicSpec<msg::HalState> kHalState{"hal/state", QosClass::kControlStream};
inline constexpr TopicSpec<msg::HalStatus> kHalStatus{"hal/status", QosClass::kStatus};
inline constexpr TopicSpec<msg::WbcCommand> kWbcCommand{"wbc/command", QosClass::kControlStream};
inline constexpr TopicSpec<msg::WbcGrf> kWbcGrf{"wbc/grf", QosClass::kControlStream};
inline constexpr TopicSpec<msg::EstimatorState> kEstimatorState{"estimator/state", QosClass::kControlStream};
inline constexpr TopicSpec<msg::PlannerReference> kPlannerReference{"planner/reference", QosClass::kControlStream};
inline constexpr TopicSpec<msg::OperatorCommand> kOperatorCommand{"operator/command", QosClass::kLatched};
inline constexpr TopicSpec<msg::ModeRequest> kSystemMode{"system/mode", QosClass::kRequest};
inline constexpr TopicSpec<msg::Heartbeat> kHeartbeat{"system/heartbeat", QosClass::kStatus};
inline constexpr TopicSpec<msg::GroundTruth> kGroundTruth{"sim/ground_truth", QosClass::kControlStream};
inline constexpr TopicSpec<msg::Disturbance> kDisturbance{"sim/disturbance", QosClass::kRequest};
}  // namespace topics

}  // namespace groove::runtime
