// Writes the generated part of the fuzz corpora, so the seeds follow the IDL as it changes:
//   <out>/payloads/<topic>.cdr  one serialized sample of every groove message type (to_msg of the
//                               components' default values), prefixed by the type's index in
//                               runtime::topics order: seeds of the msgs and cdr fuzzers;
//   <out>/mcap/*.mcap           a recording as groove-topic writes it (omgidl schemas, cdr
//                               messages, several chunks, summary), and the same file cut in its
//                               last chunk, as a killed recorder leaves it: seeds of the mcap fuzzer.
// usage: groove_fuzz_make_seeds OUT_DIR
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "fuzz_support.hpp"
#include "groove/mcap/reader.hpp"
#include "groove/mcap/writer.hpp"
#include "groove/runtime/conversions.hpp"
#include "groove/runtime/topics.hpp"

namespace {

namespace fs = std::filesystem;
namespace msg = groove::msg;
namespace topics = groove::runtime::topics;

template <class Message>
std::vector<std::uint8_t> serialize(Message& message) {
  typename groove::runtime::PubSubTypeOf<Message>::type type_support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type_support.m_typeSize);
  if (!type_support.serialize(&message, &payload)) throw std::runtime_error("cannot serialize a seed");
  return {payload.data, payload.data + payload.length};
}

template <class Message>
Message with_header(Message message, std::uint64_t tick) {
  message.header().source("groove-fuzz-seed");
  message.header().tick(tick);
  message.header().stamp_ns(tick * 1000000);
  message.header().sequence_number(static_cast<std::uint32_t>(tick));
  return message;
}

template <class Plain, class Message>
Message converted(const Plain& plain, std::uint64_t tick) {
  Message message;
  groove::runtime::to_msg(plain, message);
  return with_header(message, tick);
}

// One sample of every groove type, in runtime::topics order.
std::vector<std::vector<std::uint8_t>> samples(std::uint64_t tick) {
  msg::Heartbeat heartbeat = with_header(msg::Heartbeat{}, tick);
  heartbeat.process_name("groove-wbc");
  heartbeat.state(groove::runtime::to_msg(groove::ProcessState::kRunning));
  heartbeat.period_s(0.001);
  heartbeat.last_tick(tick);
  msg::ModeRequest mode = with_header(msg::ModeRequest{}, tick);
  groove::runtime::to_msg(groove::ModeRequest::kActivate, mode);
  mode.requester("groove-mode");
  mode.reason("fuzz seed");
  auto hal_state = converted<groove::HalState, msg::HalState>({}, tick);
  auto hal_status = converted<groove::HalStatus, msg::HalStatus>({}, tick);
  auto command = converted<groove::JointCommand, msg::WbcCommand>({}, tick);
  auto grf = converted<groove::GrfReport, msg::WbcGrf>({}, tick);
  auto estimate = converted<groove::BaseState, msg::EstimatorState>({}, tick);
  auto reference = converted<groove::PlannerReference, msg::PlannerReference>({}, tick);
  auto operator_command = converted<groove::OperatorCommand, msg::OperatorCommand>({}, tick);
  auto truth = converted<groove::GroundTruth, msg::GroundTruth>({}, tick);
  auto disturbance = converted<groove::Disturbance, msg::Disturbance>({}, tick);
  return {serialize(hal_state), serialize(hal_status), serialize(command),  serialize(grf),
          serialize(estimate),  serialize(reference),  serialize(operator_command), serialize(mode),
          serialize(heartbeat), serialize(truth),      serialize(disturbance)};
}

void write_file(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void write_payloads(const fs::path& dir) {
  fs::create_directories(dir);
  const auto& catalog = groove::fuzz::catalog();
  const auto payloads = samples(7);
  for (std::size_t i = 0; i < payloads.size(); ++i) {
    std::vector<std::uint8_t> seed{static_cast<std::uint8_t>(i)};
    seed.insert(seed.end(), payloads[i].begin(), payloads[i].end());
    std::string name = catalog.topics()[i].name;
    for (char& c : name) c = c == '/' ? '_' : c;
    write_file(dir / (name + ".cdr"), seed);
  }
}

// hal/state, wbc/command and system/mode for three ticks, in chunks small enough to make several.
void write_recordings(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path complete = dir / "recording.mcap";
  {
    groove::mcap::WriterOptions options;
    options.chunk_size = 1024;
    groove::mcap::Writer writer(complete.string(), options);
    const auto& catalog = groove::fuzz::catalog();
    std::vector<std::uint16_t> channels;
    const std::vector<std::size_t> recorded{0, 2, 7};  // indexes in runtime::topics order
    for (const std::size_t i : recorded) {
      const auto& topic = catalog.topics()[i];
      const auto& idl = catalog.find_type(topic.type_name)->idl;
      const std::uint16_t schema = writer.add_schema(
          topic.type_name, "omgidl", {reinterpret_cast<const std::uint8_t*>(idl.data()), idl.size()});
      channels.push_back(writer.add_channel(schema, topic.name, "cdr",
                                            {{"qos_class", std::string(groove::topic::to_string(topic.qos))}}));
    }
    for (std::uint64_t tick = 0; tick < 3; ++tick) {
      const auto payloads = samples(tick);
      for (std::size_t c = 0; c < channels.size(); ++c) {
        groove::mcap::Message message;
        message.channel_id = channels[c];
        message.sequence = static_cast<std::uint32_t>(tick);
        message.log_time = 1700000000000000000ull + tick * 1000000 + c;
        message.publish_time = message.log_time;
        message.data = payloads[recorded[c]];
        writer.write(message);
      }
    }
    writer.close();
  }
  // What a recorder killed while writing its last chunk leaves: no summary, a torn chunk.
  const groove::mcap::ChunkIndex last = groove::mcap::Reader(complete.string()).chunk_indexes().back();
  std::ifstream in(complete, std::ios::binary);
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.resize(last.chunk_start_offset + last.chunk_length / 2);
  write_file(dir / "killed_recorder.mcap", bytes);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  try {
    write_payloads(fs::path(argv[1]) / "payloads");
    write_recordings(fs::path(argv[1]) / "mcap");
  } catch (const std::exception& error) {
    std::fprintf(stderr, "groove_fuzz_make_seeds: %s\n", error.what());
    return 1;
  }
  return 0;
}
