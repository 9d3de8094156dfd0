#include "groove/runtime/qos.hpp"

#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

namespace groove::runtime {

namespace dds = eprosima::fastdds::dds;

namespace {

struct ClassQos {
  dds::ReliabilityQosPolicyKind reliability;
  dds::DurabilityQosPolicyKind durability;
  int depth;
};

ClassQos class_qos(QosClass qos_class) {
  switch (qos_class) {
    // 256 ticks of history: observers that are not in the lockstep loop (recorder, scenario
    // judge) may fall a quarter second behind on a loaded machine without losing a sample.
    case QosClass::kControlStream: return {dds::RELIABLE_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, 256};
    case QosClass::kStatus: return {dds::RELIABLE_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, 4};
    case QosClass::kRequest: return {dds::RELIABLE_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, 16};
    case QosClass::kLatched: return {dds::RELIABLE_RELIABILITY_QOS, dds::TRANSIENT_LOCAL_DURABILITY_QOS, 1};
  }
  return {dds::RELIABLE_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, 1};
}

}  // namespace

// The same policies on a writer's and a reader's QoS.
template <class EndpointQos>
EndpointQos with_class(EndpointQos qos, QosClass qos_class) {
  const ClassQos c = class_qos(qos_class);
  qos.reliability().kind = c.reliability;
  qos.durability().kind = c.durability;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = c.depth;
  qos.data_sharing().off();
  // Preallocated history: no allocation per sample once the endpoint exists.
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

dds::DataWriterQos writer_qos(QosClass qos_class) { return with_class(dds::DATAWRITER_QOS_DEFAULT, qos_class); }

dds::DataReaderQos reader_qos(QosClass qos_class) { return with_class(dds::DATAREADER_QOS_DEFAULT, qos_class); }

}  // namespace groove::runtime
