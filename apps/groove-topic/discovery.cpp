#include "discovery.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

namespace groove::topic {
namespace {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

std::string to_text(const rtps::GuidPrefix_t& prefix) {
  std::string out;
  char byte[4];
  for (std::size_t i = 0; i < rtps::GuidPrefix_t::size; ++i) {
    std::snprintf(byte, sizeof byte, i == 0 ? "%02x" : ".%02x", static_cast<unsigned>(prefix.value[i]));
    out += byte;
  }
  return out;
}

std::string to_text(const rtps::GUID_t& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

template <class ProxyData>
Endpoint endpoint(const ProxyData& data) {
  Endpoint e;
  e.guid = to_text(data.guid());
  e.participant = to_text(data.guid().guidPrefix);
  e.topic = data.topicName().to_string();
  e.type_name = data.typeName().to_string();
  e.reliable = data.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS;
  e.transient_local = data.m_qos.m_durability.kind != dds::VOLATILE_DURABILITY_QOS;
  return e;
}

}  // namespace

void DiscoveryListener::on_participant_discovery(dds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) {
  const std::string prefix = to_text(info.info.m_guid.guidPrefix);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
      info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT) {
    graph_.participants.erase(prefix);
    std::erase_if(graph_.writers, [&](const auto& entry) { return entry.second.participant == prefix; });
    std::erase_if(graph_.readers, [&](const auto& entry) { return entry.second.participant == prefix; });
    return;
  }
  graph_.participants[prefix] = info.info.m_participantName.to_string();
}

void DiscoveryListener::on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) {
  Endpoint e = endpoint(info.info);
  e.max_serialized_size = info.info.typeMaxSerialized();
  const std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER) {
    graph_.writers.erase(e.guid);
  } else {
    graph_.writers[e.guid] = std::move(e);
  }
}

void DiscoveryListener::on_subscriber_discovery(dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) {
  Endpoint e = endpoint(info.info);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER) {
    graph_.readers.erase(e.guid);
  } else {
    graph_.readers[e.guid] = std::move(e);
  }
}

Graph DiscoveryListener::graph() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return graph_;
}

ToolParticipant::ToolParticipant(const runtime::DdsOptions& options, const std::string& name) {
  // Created disabled, so the listener is in place before the first discovery message is handled.
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantFactoryQos factory_qos;
  factory->get_qos(factory_qos);
  const bool autoenable = factory_qos.entity_factory().autoenable_created_entities;
  factory_qos.entity_factory().autoenable_created_entities = false;
  factory->set_qos(factory_qos);
  try {
    participant_ = std::make_unique<runtime::Participant>(options, name);
  } catch (...) {
    factory_qos.entity_factory().autoenable_created_entities = autoenable;
    factory->set_qos(factory_qos);
    throw;
  }
  factory_qos.entity_factory().autoenable_created_entities = autoenable;
  factory->set_qos(factory_qos);
  // No status bits: data callbacks stay with the entities' own listeners and wait sets; the
  // discovery callbacks are not masked.
  participant_->dds().set_listener(&listener_, dds::StatusMask::none());
  if (participant_->dds().enable() != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot enable the DDS participant '" + name + "'");
  }
}

ToolParticipant::~ToolParticipant() {
  // The listener must outlive every callback: detach it before the participant goes.
  if (participant_) participant_->dds().set_listener(nullptr);
  participant_.reset();
}

}  // namespace groove::topic
