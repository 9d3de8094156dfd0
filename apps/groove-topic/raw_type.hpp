#pragma once
// A DDS type support that moves serialized payloads as bytes, without decoding them: the recorder
// stores exactly what arrived (CDR encapsulation header + body, what MCAP's `cdr` encoding
// expects), replay republishes exactly what was stored, and hz works on topics of any type.
// It registers under the real type name, so it matches writers and readers of that type; for
// groove's types Fast DDS attaches the same TypeObject as the generated code would.

#include <cstdint>
#include <string>
#include <vector>

#include <fastdds/dds/topic/TopicDataType.hpp>

namespace groove::topic {

struct RawSample {
  std::vector<std::uint8_t> payload;  // encapsulation header + CDR body
};

class RawPubSubType : public eprosima::fastdds::dds::TopicDataType {
 public:
  // `max_serialized_size`: initial size of the payload buffers (they grow when a sample is larger).
  RawPubSubType(const std::string& type_name, std::uint32_t max_serialized_size);

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5) override;
};

}  // namespace groove::topic
