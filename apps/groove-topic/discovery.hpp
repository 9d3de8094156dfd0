#pragma once
// The DDS graph as discovery reports it: participants, and each writer and reader with its topic,
// type and QoS. Built from the participant listener's discovery callbacks (no TypeLookup), so
// foreign topics appear with their type names too.

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "groove/runtime/participant.hpp"

namespace groove::topic {

struct Endpoint {
  std::string guid;             // "prefix|entity", unique per writer or reader
  std::string participant;      // GUID prefix of its participant
  std::string topic;
  std::string type_name;
  bool reliable = false;
  bool transient_local = false;  // durability transient-local (or stronger) rather than volatile
  std::uint32_t max_serialized_size = 0;  // writers only: what the writer announced
};

struct Graph {
  std::map<std::string, std::string> participants;  // GUID prefix -> participant name
  std::map<std::string, Endpoint> writers;          // by guid
  std::map<std::string, Endpoint> readers;
};

class DiscoveryListener : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;

  Graph graph() const;

 private:
  mutable std::mutex mutex_;
  Graph graph_;
};

// runtime::Participant (same XML profiles, same options) with the discovery listener attached
// before it is enabled, so not one discovery event is missed. Endpoints of this participant itself
// are not reported (discovery reports remote entities only).
class ToolParticipant {
 public:
  ToolParticipant(const runtime::DdsOptions& options, const std::string& name);
  ~ToolParticipant();
  ToolParticipant(const ToolParticipant&) = delete;
  ToolParticipant& operator=(const ToolParticipant&) = delete;

  runtime::Participant& participant() { return *participant_; }
  Graph graph() const { return listener_.graph(); }

 private:
  DiscoveryListener listener_;
  std::unique_ptr<runtime::Participant> participant_;
};

}  // namespace groove::topic
