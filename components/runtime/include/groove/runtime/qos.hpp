#pragma once
// The DDS QoS of each QosClass (see topics.hpp). Data-sharing is off everywhere: it does not help
// on these machines, its tail latency is worse, and a killed process leaves its segments behind.

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "groove/runtime/topics.hpp"

namespace groove::runtime {

eprosima::fastdds::dds::DataWriterQos writer_qos(QosClass qos_class);
eprosima::fastdds::dds::DataReaderQos reader_qos(QosClass qos_class);

}  // namespace groove::runtime
