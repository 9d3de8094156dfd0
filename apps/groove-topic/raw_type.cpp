#include "raw_type.hpp"

#include <cstring>

#include <fastdds/rtps/common/SerializedPayload.h>

namespace groove::topic {

RawPubSubType::RawPubSubType(const std::string& type_name, std::uint32_t max_serialized_size) {
  setName(type_name.c_str());
  m_typeSize = max_serialized_size;
  m_isGetKeyDefined = false;  // groove's types have no @key; a keyed foreign type shows as one instance
}

bool RawPubSubType::serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) {
  const auto& sample = *static_cast<RawSample*>(data);
  if (sample.payload.size() < 4 || sample.payload.size() > payload->max_size) return false;
  std::memcpy(payload->data, sample.payload.data(), sample.payload.size());
  payload->length = static_cast<std::uint32_t>(sample.payload.size());
  // The representation identifier's low byte says the endianness: 0x0001 CDR_LE, 0x0000 CDR_BE.
  payload->encapsulation = (sample.payload[1] & 1u) != 0 ? CDR_LE : CDR_BE;
  return true;
}

bool RawPubSubType::deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) {
  auto& sample = *static_cast<RawSample*>(data);
  sample.payload.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<std::uint32_t()> RawPubSubType::getSerializedSizeProvider(void* data) {
  return [data] { return static_cast<std::uint32_t>(static_cast<RawSample*>(data)->payload.size()); };
}

void* RawPubSubType::createData() { return new RawSample(); }

void RawPubSubType::deleteData(void* data) { delete static_cast<RawSample*>(data); }

bool RawPubSubType::getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) { return false; }

}  // namespace groove::topic
