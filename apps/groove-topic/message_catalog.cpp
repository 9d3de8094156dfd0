#include "message_catalog.hpp"

#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/MemberDescriptor.h>
#include <fastrtps/types/TypeDescriptor.h>
#include <fastrtps/types/TypeObjectFactory.h>

#include "idl_text.hpp"

namespace groove::topic {
namespace {

namespace xtypes = eprosima::fastrtps::types;

std::shared_ptr<const mcap::CdrType> convert(const xtypes::DynamicType_ptr& type,
                                             std::map<std::string, std::shared_ptr<const mcap::CdrType>>& named) {
  const std::string name = type->get_name();
  if (const auto it = named.find(name); it != named.end()) return it->second;
  auto out = std::make_shared<mcap::CdrType>();
  const xtypes::TypeDescriptor* descriptor = type->get_descriptor();
  const auto primitive = [&](mcap::CdrKind kind) {
    out->kind = kind;
    return out;
  };
  switch (type->get_kind()) {
    case xtypes::TK_BOOLEAN: return primitive(mcap::CdrKind::kBool);
    case xtypes::TK_BYTE: return primitive(mcap::CdrKind::kOctet);
    case xtypes::TK_CHAR8: return primitive(mcap::CdrKind::kChar);
    case xtypes::TK_INT16: return primitive(mcap::CdrKind::kInt16);
    case xtypes::TK_UINT16: return primitive(mcap::CdrKind::kUint16);
    case xtypes::TK_INT32: return primitive(mcap::CdrKind::kInt32);
    case xtypes::TK_UINT32: return primitive(mcap::CdrKind::kUint32);
    case xtypes::TK_INT64: return primitive(mcap::CdrKind::kInt64);
    case xtypes::TK_UINT64: return primitive(mcap::CdrKind::kUint64);
    case xtypes::TK_FLOAT32: return primitive(mcap::CdrKind::kFloat32);
    case xtypes::TK_FLOAT64: return primitive(mcap::CdrKind::kFloat64);
    case xtypes::TK_STRING8:
      out->kind = mcap::CdrKind::kString;
      out->bound = type->get_bounds_size() > 0 ? type->get_bounds(0) : 0;
      return out;
    case xtypes::TK_ALIAS: return convert(descriptor->get_base_type(), named);
    case xtypes::TK_ARRAY:
      out->kind = mcap::CdrKind::kArray;
      for (std::uint32_t i = 0; i < type->get_bounds_size(); ++i) out->dimensions.push_back(type->get_bounds(i));
      out->element = convert(descriptor->get_element_type(), named);
      return out;
    case xtypes::TK_SEQUENCE:
      out->kind = mcap::CdrKind::kSequence;
      out->bound = type->get_bounds_size() > 0 ? type->get_bounds(0) : 0;
      out->element = convert(descriptor->get_element_type(), named);
      return out;
    case xtypes::TK_ENUM:
    case xtypes::TK_STRUCTURE: {
      out->name = name;
      out->kind = type->get_kind() == xtypes::TK_ENUM ? mcap::CdrKind::kEnum : mcap::CdrKind::kStruct;
      if (out->kind == mcap::CdrKind::kStruct && descriptor->get_base_type()) {
        const auto base = convert(descriptor->get_base_type(), named);
        out->fields = base->fields;
      }
      std::map<xtypes::MemberId, xtypes::DynamicTypeMember*> members;  // in declaration order
      type->get_all_members(members);
      for (const auto& [id, member] : members) {
        xtypes::MemberDescriptor member_descriptor;
        member->get_descriptor(&member_descriptor);
        if (out->kind == mcap::CdrKind::kEnum) {
          out->enumerators.emplace_back(id, member->get_name());  // the member id is the enumerator's value
        } else {
          out->fields.push_back({member->get_name(), convert(member_descriptor.get_type(), named)});
        }
      }
      named.emplace(name, out);
      return out;
    }
    default:
      throw std::runtime_error("type '" + name + "' uses an IDL construct (type kind " +
                               std::to_string(static_cast<int>(type->get_kind())) + ") groove-topic does not decode");
  }
}

template <class Message>
void add(const runtime::TopicSpec<Message>& spec, std::vector<GrooveTopic>& topics,
         std::map<std::string, MessageType, std::less<>>& types) {
  const typename runtime::PubSubTypeOf<Message>::type pubsub;
  const std::string name = pubsub.getName();
  topics.push_back({std::string(spec.name), name, spec.qos});
  if (types.find(name) != types.end()) return;
  types.emplace(name, MessageType{name, pubsub.m_typeSize, layout_from_type_object(name), self_contained_idl(name)});
}

void append_expanded(const IdlFile& file, std::set<std::string_view>& included, std::string& out) {
  included.insert(file.name);
  std::istringstream lines{std::string(file.text)};
  static const std::regex include_line(R"(^\s*#\s*include\s*["<]([^">]+)[">].*)");
  for (std::string line; std::getline(lines, line);) {
    std::smatch match;
    if (std::regex_match(line, match, include_line)) {
      const std::string name = match[1];
      if (included.count(name) > 0) continue;
      bool found = false;
      for (const auto& other : idl_files()) {
        if (other.name == name) {
          append_expanded(other, included, out);
          found = true;
        }
      }
      if (!found) throw std::runtime_error(std::string(file.name) + ": #include \"" + name + "\" is not in idl/");
      continue;
    }
    if (line.find_first_not_of(" \t") != std::string::npos && line[line.find_first_not_of(" \t")] == '#') continue;
    out += line;
    out += '\n';
  }
}

}  // namespace

std::shared_ptr<const mcap::CdrType> layout_from_type_object(const std::string& type_name) {
  auto* factory = xtypes::TypeObjectFactory::get_instance();
  const xtypes::TypeIdentifier* identifier = factory->get_type_identifier(type_name, true);
  const xtypes::TypeObject* object = factory->get_type_object(type_name, true);
  if (identifier == nullptr || object == nullptr) {
    throw std::runtime_error("no TypeObject registered for '" + type_name + "'");
  }
  const xtypes::DynamicType_ptr dynamic = factory->build_dynamic_type(type_name, identifier, object);
  if (!dynamic) throw std::runtime_error("cannot build a dynamic type for '" + type_name + "'");
  std::map<std::string, std::shared_ptr<const mcap::CdrType>> named;
  return convert(dynamic, named);
}

std::string self_contained_idl(const std::string& type_name) {
  const std::string short_name = type_name.substr(type_name.rfind(':') == std::string::npos ? 0 : type_name.rfind(':') + 1);
  const std::regex definition("\\bstruct\\s+" + short_name + "\\s*\\{");
  for (const auto& file : idl_files()) {
    const std::string text(file.text);
    if (!std::regex_search(text, definition)) continue;
    std::set<std::string_view> included;
    std::string out;
    append_expanded(file, included, out);
    return out;
  }
  throw std::runtime_error("no idl/*.idl file defines struct " + short_name);
}

MessageCatalog::MessageCatalog() {
  // Every topic of runtime/topics.hpp.
  using namespace runtime::topics;
  add(kHalState, topics_, types_);
  add(kHalStatus, topics_, types_);
  add(kWbcCommand, topics_, types_);
  add(kWbcGrf, topics_, types_);
  add(kEstimatorState, topics_, types_);
  add(kPlannerReference, topics_, types_);
  add(kOperatorCommand, topics_, types_);
  add(kSystemMode, topics_, types_);
  add(kHeartbeat, topics_, types_);
  add(kGroundTruth, topics_, types_);
  add(kDisturbance, topics_, types_);
}

const GrooveTopic* MessageCatalog::find_topic(std::string_view topic_name) const {
  for (const auto& topic : topics_) {
    if (topic.name == topic_name) return &topic;
  }
  return nullptr;
}

const MessageType* MessageCatalog::find_type(std::string_view type_name) const {
  const auto it = types_.find(type_name);
  return it == types_.end() ? nullptr : &it->second;
}

std::string_view to_string(runtime::QosClass qos) {
  switch (qos) {
    case runtime::QosClass::kControlStream: return "control_stream";
    case runtime::QosClass::kStatus: return "status";
    case runtime::QosClass::kRequest: return "request";
    case runtime::QosClass::kLatched: return "latched";
  }
  return "control_stream";
}

std::optional<runtime::QosClass> qos_class_from_string(std::string_view text) {
  for (const auto qos : {runtime::QosClass::kControlStream, runtime::QosClass::kStatus, runtime::QosClass::kRequest,
                         runtime::QosClass::kLatched}) {
    if (to_string(qos) == text) return qos;
  }
  return std::nullopt;
}

}  // namespace groove::topic
