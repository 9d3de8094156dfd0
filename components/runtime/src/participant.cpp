#include "groove/runtime/participant.hpp"

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <utility>

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include "groove/runtime/log.hpp"
#include "groove/runtime/message_registry.hpp"

namespace groove::runtime {

namespace dds = eprosima::fastdds::dds;

namespace {

std::string environment_or(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? std::string(value) : fallback;
}

// Fast DDS's own messages go to stderr, like groove's log: its default consumer writes to
// stdout, which tools such as `groove-topic echo` print their values on.
void set_fastdds_log(const std::string& level) {
  using dds::Log;
  auto to_stderr = std::make_unique<dds::StdoutErrConsumer>();
  to_stderr->stderr_threshold(Log::Kind::Info);
  Log::ClearConsumers();
  Log::RegisterConsumer(std::move(to_stderr));
  if (level == "error") {
    Log::SetVerbosity(Log::Error);
  } else if (level == "warning") {
    Log::SetVerbosity(Log::Warning);
  } else if (level == "info") {
    Log::SetVerbosity(Log::Info);
  } else {
    throw std::runtime_error("GROOVE_DDS_LOG: '" + level + "' is not a Fast DDS log level (error, warning, info)");
  }
}

// Restricts every UDPv4 transport of the profile to one interface's address.
void bind_to_interface(dds::DomainParticipantQos& qos, const std::string& interface_name, const std::string& profile) {
  const std::string address = interface_ipv4_address(interface_name);
  if (qos.transport().use_builtin_transports) {
    throw std::runtime_error("profile '" + profile + "' uses Fast DDS's builtin transports: binding it to " +
                             interface_name + " needs a profile with an explicit UDPv4 transport (e.g. groove_lan)");
  }
  int bound = 0;
  for (auto& descriptor : qos.transport().user_transports) {
    if (auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(descriptor)) {
      // The descriptor object is shared with the loaded profile: copy it before changing it.
      auto bound_udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(*udp);
      bound_udp->interfaceWhiteList = {address};
      descriptor = bound_udp;
      ++bound;
    }
  }
  if (bound == 0) {
    throw std::runtime_error("profile '" + profile + "' has no UDPv4 transport to bind to " + interface_name);
  }
  GROOVE_LOG_INFO("UDPv4 bound to %s (%s)", interface_name.c_str(), address.c_str());
}

// Authentication (PKI-DH), access control (signed governance and permissions) and encryption
// (AES-GCM-GMAC) with the artefacts of deploy/security/make-pki.sh.
void enable_security(dds::DomainParticipantQos& qos, const std::string& directory, const std::string& identity) {
  if (identity.empty()) throw std::runtime_error("DDS security is on (" + directory + ") but no identity is given");
  const std::filesystem::path dir = std::filesystem::absolute(directory);
  const auto file = [&](const std::filesystem::path& relative) {
    const auto path = dir / relative;
    if (!std::filesystem::exists(path)) throw std::runtime_error("DDS security: missing " + path.string());
    return "file://" + path.string();
  };
  auto& properties = qos.properties().properties();
  properties.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  properties.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", file("ca_cert.pem"));
  properties.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", file(std::filesystem::path(identity) / "cert.pem"));
  properties.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", file(std::filesystem::path(identity) / "key.pem"));
  properties.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  properties.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", file("ca_cert.pem"));
  properties.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", file("governance.smime"));
  properties.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions",
                          file(std::filesystem::path(identity) / "permissions.smime"));
  properties.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  GROOVE_LOG_INFO("DDS security on: identity '%s' from %s", identity.c_str(), dir.c_str());
}

}  // namespace

std::string interface_ipv4_address(const std::string& interface_name) {
  ifaddrs* addresses = nullptr;
  if (getifaddrs(&addresses) != 0) throw std::runtime_error("cannot list the network interfaces");
  std::string found;
  bool exists = false;
  for (const ifaddrs* entry = addresses; entry != nullptr; entry = entry->ifa_next) {
    if (interface_name != entry->ifa_name) continue;
    exists = true;
    if (entry->ifa_addr != nullptr && entry->ifa_addr->sa_family == AF_INET && found.empty()) {
      char text[INET_ADDRSTRLEN];
      const auto* ipv4 = reinterpret_cast<const sockaddr_in*>(entry->ifa_addr);
      inet_ntop(AF_INET, &ipv4->sin_addr, text, sizeof text);
      found = text;
    }
  }
  freeifaddrs(addresses);
  if (!exists) throw std::runtime_error("network interface '" + interface_name + "' does not exist");
  if (found.empty()) throw std::runtime_error("network interface '" + interface_name + "' has no IPv4 address");
  return found;
}

DdsOptions dds_options_from_environment() {
  DdsOptions options;
  const std::string domain = environment_or("GROOVE_DOMAIN_ID", "0");
  char* end = nullptr;
  const unsigned long value = std::strtoul(domain.c_str(), &end, 10);
  if (domain.empty() || *end != '\0' || value > 232) {
    throw std::runtime_error("GROOVE_DOMAIN_ID: '" + domain + "' is not a DDS domain id (0..232)");
  }
  options.domain_id = static_cast<std::uint32_t>(value);
  options.profiles_file = environment_or("GROOVE_DDS_PROFILES_FILE", GROOVE_DEFAULT_DDS_PROFILES_FILE);
  options.profile = environment_or("GROOVE_DDS_PROFILE", "groove_localhost");
  options.interface_name = environment_or("GROOVE_DDS_INTERFACE", "");
  options.security_dir = environment_or("GROOVE_DDS_SECURITY_DIR", "");
  options.identity = environment_or("GROOVE_DDS_IDENTITY", "");
  options.fastdds_log = environment_or("GROOVE_DDS_LOG", "error");
  return options;
}

Participant::Participant(const DdsOptions& options, const std::string& name)
    : options_(options), name_(name) {
  register_message_type_objects();
  set_fastdds_log(options_.fastdds_log);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(options_.profiles_file) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(options_.profiles_file + ": cannot load the DDS XML profiles file");
  }
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  if (factory->get_participant_qos_from_profile(options_.profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(options_.profiles_file + ": no participant profile named '" +
                             options_.profile + "'");
  }
  qos.name(name_);
  if (!options_.interface_name.empty()) bind_to_interface(qos, options_.interface_name, options_.profile);
  if (!options_.security_dir.empty()) enable_security(qos, options_.security_dir, options_.identity);
  participant_ = factory->create_participant(options_.domain_id, qos);
  if (participant_ == nullptr) {
    throw std::runtime_error("cannot create the DDS participant '" + name_ + "' (profile '" +
                             options_.profile + "' of " + options_.profiles_file +
                             "); with security on, check the identity and permissions");
  }
  GROOVE_LOG_INFO("DDS participant '%s' on domain %u, profile '%s' (%s)", name_.c_str(),
                  options_.domain_id, options_.profile.c_str(), options_.profiles_file.c_str());
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic& Participant::topic(const std::string& topic_name, dds::TypeSupport type) {
  if (participant_->find_type(type.get_type_name()).empty()) {
    // Endpoints announce their type's TypeInformation but not its complete TypeObject: a Fast DDS
    // 2.9 participant without groove's types compiled in (fast-discovery-server among them) builds
    // a DynamicType from every complete TypeObject it discovers and crashes (SIGSEGV in
    // TypeObjectFactory) on groove's array members.
    type->auto_fill_type_object(false);
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot register DDS type " + type.get_type_name());
    }
  }
  if (auto* existing = participant_->lookup_topicdescription(topic_name)) {
    auto* topic = dynamic_cast<dds::Topic*>(existing);
    if (topic == nullptr || topic->get_type_name() != type.get_type_name()) {
      throw std::runtime_error("topic '" + topic_name + "' already exists with another type");
    }
    return *topic;
  }
  dds::Topic* topic = participant_->create_topic(topic_name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("cannot create DDS topic '" + topic_name + "'");
  return *topic;
}

}  // namespace groove::runtime
