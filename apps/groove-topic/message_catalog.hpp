#pragma once
// What groove-topic knows about groove's messages, all taken from the generated code and the IDL
// rather than written by hand per message:
//   - the groove topics, their types and QoS classes (runtime/topics.hpp);
//   - per type: the DDS type name and maximum serialized size (the generated PubSubTypes), the
//     field layout for decoding (the generated TypeObjects, turned into a Fast DDS DynamicType
//     locally: no remote TypeLookup, which crashes on nested types in Fast DDS 2.9) and the
//     self-contained IDL text an MCAP schema carries (encoding `omgidl`).
// A type outside this catalog is "foreign": the tool lists it and measures its rate, but cannot
// decode or record it.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "groove/mcap/cdr.hpp"
#include "groove/runtime/topics.hpp"

namespace groove::topic {

struct GrooveTopic {
  std::string name;       // e.g. hal/state
  std::string type_name;  // e.g. groove::msg::HalState
  runtime::QosClass qos;
};

struct MessageType {
  std::string name;
  std::uint32_t max_serialized_size = 0;  // bytes, encapsulation header included
  std::shared_ptr<const mcap::CdrType> layout;
  std::string idl;  // one OMG IDL source with every type it needs, no preprocessor directives
};

class MessageCatalog {
 public:
  // Needs the TypeObjects registered, which runtime::Participant's constructor does: build the
  // catalog after the participant. Throws std::runtime_error when a type cannot be described.
  MessageCatalog();

  const std::vector<GrooveTopic>& topics() const { return topics_; }
  const GrooveTopic* find_topic(std::string_view topic_name) const;
  const MessageType* find_type(std::string_view type_name) const;

 private:
  std::vector<GrooveTopic> topics_;
  std::map<std::string, MessageType, std::less<>> types_;
};

// "control_stream", "status", "request", "latched" (stored in MCAP channel metadata).
std::string_view to_string(runtime::QosClass qos);
std::optional<runtime::QosClass> qos_class_from_string(std::string_view text);

// The field layout of a registered TypeObject (exposed for tests).
std::shared_ptr<const mcap::CdrType> layout_from_type_object(const std::string& type_name);
// idl/*.idl text of the file defining `type_name`, with its #include files inlined once each.
std::string self_contained_idl(const std::string& type_name);

}  // namespace groove::topic
