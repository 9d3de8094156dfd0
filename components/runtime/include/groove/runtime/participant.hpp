#pragma once
// A DDS participant built from groove's XML profiles (deploy/dds/). The QoS always starts from a
// named profile of the loaded XML, never from a locally built DomainParticipantQos, so the
// transport set-up (localhost-only by default) applies to every participant the project creates.
//
// Which profile: DdsOptions::profiles_file / profile if set (command line --dds-profiles /
// --dds-profile), else the environment (GROOVE_DDS_PROFILES_FILE, GROOVE_DDS_PROFILE), else the
// localhost-only profile `groove_localhost` of deploy/dds/localhost.xml. A profile that cannot be
// loaded is an error: falling back to Fast DDS's builtin transports would multicast discovery out
// of every network interface.

#include <cstdint>
#include <memory>
#include <string>

namespace eprosima::fastdds::dds {
class DomainParticipant;
class Topic;
class TypeSupport;
}  // namespace eprosima::fastdds::dds

namespace groove::runtime {

struct DdsOptions {
  std::uint32_t domain_id = 0;   // env GROOVE_DOMAIN_ID when not set on the command line
  std::string profiles_file;     // XML file with participant profiles
  std::string profile;           // participant profile name inside it
  // Network interface (e.g. "eth1") the profile's UDPv4 transports are bound to; empty: as the
  // profile says. Fast DDS 2.9 whitelists addresses only, so the name is resolved to the
  // interface's IPv4 address when the participant is created (env GROOVE_DDS_INTERFACE).
  std::string interface_name;
  // DDS Security (deploy/security/make-pki.sh): the artefact folder and this process's identity in
  // it (a subfolder with cert.pem, key.pem, permissions.smime). Empty: no security. Env
  // GROOVE_DDS_SECURITY_DIR and GROOVE_DDS_IDENTITY.
  std::string security_dir;
  std::string identity;
  // What Fast DDS itself logs (to stderr, in its own format): "error" (its default), "warning"
  // (also transport trouble: shared-memory ports found dead or recreated, buffers overwritten
  // before a reader took them) or "info". Env GROOVE_DDS_LOG; process-wide.
  std::string fastdds_log = "error";
};

// The IPv4 address of a network interface, e.g. "10.231.0.1"; throws naming the interface when it
// does not exist or has no IPv4 address.
std::string interface_ipv4_address(const std::string& interface_name);

// DdsOptions from the environment, with the defaults above filled in.
DdsOptions dds_options_from_environment();

class Participant {
 public:
  // `name` is the participant name shown by discovery tools (the process name).
  Participant(const DdsOptions& options, const std::string& name);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DomainParticipant& dds() { return *participant_; }
  const std::string& name() const { return name_; }
  const DdsOptions& options() const { return options_; }

  // The topic of that name and type, created on first use (set-up time only).
  eprosima::fastdds::dds::Topic& topic(const std::string& topic_name,
                                       eprosima::fastdds::dds::TypeSupport type);

 private:
  DdsOptions options_;
  std::string name_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
};

}  // namespace groove::runtime
