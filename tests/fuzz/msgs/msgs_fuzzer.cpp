// Fuzzes what a groove reader does with a sample from the wire: the type support the runtime
// registers for each topic (runtime::PubSubTypeOf, the runtime's CheckedPubSubType around the
// generated PubSubTypes) deserializes the payload, then runtime::from_msg validates it into the
// component's plain type and must return a status, never crash. Input: the first byte picks the message type, the rest
// is the serialized payload (encapsulation header first), as Fast DDS hands it to the type.
// A fastcdr exception escaping the checked type support is a finding (tests/fuzz/README.md).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "groove/runtime/conversions.hpp"
#include "groove/runtime/topics.hpp"

namespace {

using groove::runtime::ConversionResult;
using groove::runtime::ConversionStatus;

void check(const ConversionResult& result) {
  const bool known = result.status == ConversionStatus::kOk || result.status == ConversionStatus::kNonFinite ||
                     result.status == ConversionStatus::kOutOfRange || result.status == ConversionStatus::kUnknownEnum;
  // A rejection names its field (the shells log it); kOk names none.
  if (!known || result.field == nullptr || (!result.ok() && result.field[0] == '\0')) std::abort();
  (void)groove::runtime::to_string(result.status);
}

// Deserializes into `message`; false when the type support rejected the payload.
template <class Message>
bool deserialize(const std::uint8_t* data, std::size_t size, Message& message) {
  typename groove::runtime::PubSubTypeOf<Message>::type type_support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  // PubSubTypeOf is the checked type support (topics.hpp): a fastcdr exception escaping it is a
  // finding, not a rejection.
  return type_support.deserialize(&payload, &message);
}

template <class Message, class Plain>
void convert(const std::uint8_t* data, std::size_t size) {
  Message message;
  if (!deserialize(data, size, message)) return;
  Plain plain{};
  check(groove::runtime::from_msg(message, plain));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace msg = groove::msg;
  if (size == 0) return 0;
  const std::uint8_t* payload = data + 1;
  const std::size_t length = size - 1;
  switch (data[0] % 11) {  // the order of runtime::topics (and of groove-topic's catalog)
    case 0: convert<msg::HalState, groove::HalState>(payload, length); break;
    case 1: convert<msg::HalStatus, groove::HalStatus>(payload, length); break;
    case 2: convert<msg::WbcCommand, groove::JointCommand>(payload, length); break;
    case 3: convert<msg::WbcGrf, groove::GrfReport>(payload, length); break;
    case 4: convert<msg::EstimatorState, groove::BaseState>(payload, length); break;
    case 5: convert<msg::PlannerReference, groove::PlannerReference>(payload, length); break;
    case 6: convert<msg::OperatorCommand, groove::OperatorCommand>(payload, length); break;
    case 7: convert<msg::ModeRequest, groove::ModeRequest>(payload, length); break;
    case 8: {  // system/heartbeat: read by the launcher's readiness check, no component type
      msg::Heartbeat heartbeat;
      (void)deserialize(payload, length, heartbeat);
      break;
    }
    case 9: convert<msg::GroundTruth, groove::GroundTruth>(payload, length); break;
    default: convert<msg::Disturbance, groove::Disturbance>(payload, length); break;
  }
  return 0;
}
