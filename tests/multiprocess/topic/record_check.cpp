// topic_record_check: reads recordings back with groove's MCAP reader and compares them with what
// was published, sample by sample (count, order, bytes).
//   topic_record_check exchange FILE N   FILE holds a groove-exchange run of N ticks: hal/state and
//                                        wbc/command, each sample byte-equal to the CDR serialization
//                                        of make_state(k) / make_command(k) with the writer's header
//   topic_record_check same A B          A and B hold the same samples per topic (replay check)
//   topic_record_check load FILE N T     FILE holds N samples on each of T topics, in tick order
// Prints one line per check and exits non-zero on the first failure.
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <groove/msg/controlPubSubTypes.h>
#include <groove/msg/halPubSubTypes.h>

#include "exchange_messages.hpp"
#include "groove/mcap/reader.hpp"

namespace {

using namespace groove;

struct Sample {
  std::uint32_t sequence;
  mcap::Timestamp log_time;
  mcap::Timestamp publish_time;
  std::vector<std::uint8_t> data;
};

struct Recording {
  std::map<std::string, std::vector<Sample>> by_topic;  // file order
  std::map<std::string, std::string> schema_of_topic;
};

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "FAIL: %s\n", what.c_str());
  std::exit(1);
}

// `with_data`: keep each payload (a 60 s load recording holds some 400 MB of them).
Recording load(const std::string& path, bool with_data = true) {
  mcap::Reader reader(path);
  if (!reader.warnings().empty()) fail(path + ": " + reader.warnings().front());
  if (!reader.summary_used()) fail(path + ": no summary");
  Recording out;
  for (const auto& [id, channel] : reader.channels()) {
    if (channel.message_encoding != "cdr") fail(channel.topic + ": message encoding " + channel.message_encoding);
    const auto& schema = reader.schemas().at(channel.schema_id);
    if (schema.encoding != "omgidl") fail(channel.topic + ": schema encoding " + schema.encoding);
    out.schema_of_topic[channel.topic] = schema.name;
  }
  reader.read_messages(
      [&](const mcap::Message& m) {
        auto& samples = out.by_topic[reader.channels().at(m.channel_id).topic];
        samples.push_back({m.sequence, m.log_time, m.publish_time, {}});
        if (with_data) samples.back().data.assign(m.data.begin(), m.data.end());
        return true;
      },
      mcap::MessageOrder::kFile);
  if (!reader.warnings().empty()) fail(path + ": " + reader.warnings().front());
  return out;
}

// The bytes the exchange's writer put on the wire for `message`: its header's source and sequence
// number are filled by runtime::Publisher, the rest by make_state / make_command. RTPS pads the
// serialized payload with zeros to a multiple of 4 bytes; a reader receives that padding too.
template <class PubSubType, class Message>
std::vector<std::uint8_t> expected_bytes(Message message, const char* source, std::uint32_t sequence) {
  message.header().source(source);
  message.header().sequence_number(sequence);
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  std::memset(payload.data, 0, payload.max_size);  // CDR padding bytes are not written by fastcdr
  if (!type.serialize(&message, &payload)) fail("cannot serialize the expected sample");
  std::vector<std::uint8_t> bytes(payload.data, payload.data + payload.length);
  bytes.resize((bytes.size() + 3) / 4 * 4, 0);
  return bytes;
}

std::size_t first_difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  return i;
}

template <class PubSubType, class Make>
void check_stream(const Recording& r, const std::string& topic, const std::string& type, std::uint64_t n,
                  const char* source, Make make) {
  if (r.schema_of_topic.count(topic) == 0) fail("no channel for " + topic);
  if (r.schema_of_topic.at(topic) != type) fail(topic + ": schema " + r.schema_of_topic.at(topic));
  const auto& samples = r.by_topic.count(topic) ? r.by_topic.at(topic) : std::vector<Sample>{};
  if (samples.size() != n) fail(topic + ": " + std::to_string(samples.size()) + " samples, " + std::to_string(n) + " published");
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto expected = expected_bytes<PubSubType>(make(k), source, static_cast<std::uint32_t>(k));
    const Sample& s = samples[k];
    if (s.data != expected) {
      fail(topic + " sample " + std::to_string(k) + ": bytes differ from byte " +
           std::to_string(first_difference(s.data, expected)) + " (" + std::to_string(s.data.size()) + " recorded, " +
           std::to_string(expected.size()) + " published)");
    }
    if (s.sequence != k) fail(topic + " sample " + std::to_string(k) + ": MCAP sequence " + std::to_string(s.sequence));
    if (s.publish_time != k * 1'000'000ULL) fail(topic + " sample " + std::to_string(k) + ": publish_time is not header.stamp_ns");
    if (k > 0 && s.log_time < samples[k - 1].log_time) fail(topic + " sample " + std::to_string(k) + ": log_time went back");
  }
  std::printf("ok: %s: %llu samples in order, each byte-equal to what was published\n", topic.c_str(),
              static_cast<unsigned long long>(n));
}

int check_exchange(const std::string& path, std::uint64_t n) {
  const Recording r = load(path);
  check_stream<msg::HalStatePubSubType>(r, "hal/state", "groove::msg::HalState", n, "groove-exchange-state",
                                        exchange::make_state);
  check_stream<msg::WbcCommandPubSubType>(r, "wbc/command", "groove::msg::WbcCommand", n, "groove-exchange-command",
                                          exchange::make_command);
  return 0;
}

int check_same(const std::string& a_path, const std::string& b_path) {
  const Recording a = load(a_path);
  const Recording b = load(b_path);
  if (a.schema_of_topic != b.schema_of_topic) fail("the two files have different topics or schemas");
  for (const auto& [topic, samples] : a.by_topic) {
    const auto it = b.by_topic.find(topic);
    const std::size_t other = it == b.by_topic.end() ? 0 : it->second.size();
    if (other != samples.size()) {
      fail(topic + ": " + std::to_string(samples.size()) + " samples in " + a_path + ", " + std::to_string(other) + " in " + b_path);
    }
    for (std::size_t k = 0; k < samples.size(); ++k) {
      if (samples[k].data != it->second[k].data) fail(topic + " sample " + std::to_string(k) + ": bytes differ");
      if (samples[k].publish_time != it->second[k].publish_time) fail(topic + " sample " + std::to_string(k) + ": publish_time differs");
    }
    std::printf("ok: %s: %zu samples, same order, same bytes\n", topic.c_str(), samples.size());
  }
  return 0;
}

int check_load(const std::string& path, std::uint64_t n, std::size_t topics) {
  const Recording r = load(path, false);
  if (r.by_topic.size() != topics) fail(std::to_string(r.by_topic.size()) + " topics recorded, " + std::to_string(topics) + " published");
  for (const auto& [topic, samples] : r.by_topic) {
    if (samples.size() != n) fail(topic + ": " + std::to_string(samples.size()) + " samples, " + std::to_string(n) + " published");
    for (std::size_t k = 0; k < samples.size(); ++k) {
      if (samples[k].sequence != k) fail(topic + ": sample " + std::to_string(k) + " has sequence " + std::to_string(samples[k].sequence));
    }
  }
  std::printf("ok: %zu topics x %llu samples, none missing, none out of order\n", topics, static_cast<unsigned long long>(n));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.size() == 3 && args[0] == "exchange") return check_exchange(args[1], std::stoull(args[2]));
    if (args.size() == 3 && args[0] == "same") return check_same(args[1], args[2]);
    if (args.size() == 4 && args[0] == "load") return check_load(args[1], std::stoull(args[2]), std::stoul(args[3]));
  } catch (const std::exception& error) {
    fail(error.what());
  }
  std::fprintf(stderr, "usage: topic_record_check exchange FILE N | same A B | load FILE N TOPICS\n");
  return 2;
}
