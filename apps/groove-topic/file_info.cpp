#include "file_info.hpp"

#include <cstdio>
#include <ctime>
#include <map>

namespace groove::topic {
namespace {

std::string size_text(std::uint64_t bytes) {
  char text[32];
  if (bytes < 1024) {
    std::snprintf(text, sizeof text, "%llu B", static_cast<unsigned long long>(bytes));
  } else if (bytes < 1024ull * 1024) {
    std::snprintf(text, sizeof text, "%.1f KiB", static_cast<double>(bytes) / 1024.0);
  } else if (bytes < 1024ull * 1024 * 1024) {
    std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  } else {
    std::snprintf(text, sizeof text, "%.2f GiB", static_cast<double>(bytes) / (1024.0 * 1024.0 * 1024.0));
  }
  return text;
}

std::string time_text(mcap::Timestamp ns) {
  const auto seconds = static_cast<std::time_t>(ns / 1'000'000'000ull);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%S", &utc);
  char text[96];
  std::snprintf(text, sizeof text, "%s.%09lluZ (%llu.%09llu)", date,
                static_cast<unsigned long long>(ns % 1'000'000'000ull),
                static_cast<unsigned long long>(ns / 1'000'000'000ull),
                static_cast<unsigned long long>(ns % 1'000'000'000ull));
  return text;
}

std::string line(const char* label, const std::string& value) {
  char text[32];
  std::snprintf(text, sizeof text, "%-19s", label);
  return text + value + "\n";
}

}  // namespace

std::string describe_file(mcap::Reader& reader) {
  std::map<std::uint16_t, std::uint64_t> counts;
  mcap::Timestamp start = 0;
  mcap::Timestamp end = 0;
  std::uint64_t messages = 0;
  reader.read_messages(
      [&](const mcap::Message& m) {
        if (messages == 0 || m.log_time < start) start = m.log_time;
        if (messages == 0 || m.log_time > end) end = m.log_time;
        ++messages;
        ++counts[m.channel_id];
        return true;
      },
      mcap::MessageOrder::kFile);

  std::string compression = "uncompressed";
  for (const auto& chunk : reader.chunk_indexes()) {
    if (!chunk.compression.empty()) compression = chunk.compression;
  }
  char duration[32];
  std::snprintf(duration, sizeof duration, "%.9fs", static_cast<double>(end - start) * 1e-9);

  std::string out;
  out += line("Files:", reader.path());
  out += line("Bag size:", size_text(reader.file_size()));
  out += line("Storage id:", "mcap");
  out += line("Duration:", duration);
  out += line("Start:", messages > 0 ? time_text(start) : "-");
  out += line("End:", messages > 0 ? time_text(end) : "-");
  out += line("Messages:", std::to_string(messages));
  out += line("Channels:", std::to_string(reader.channels().size()));
  out += line("Schemas:", std::to_string(reader.schemas().size()));
  out += line("Chunks:", std::to_string(reader.chunk_indexes().size()) + " (" + compression + ")");
  out += line("Index:", reader.summary_used() ? "summary" : "rebuilt by scanning the data section");
  out += line("Library:", reader.header().library);

  bool first = true;
  for (const auto& [id, channel] : reader.channels()) {
    const auto schema = reader.schemas().find(channel.schema_id);
    const std::string type = schema == reader.schemas().end() ? "(no schema)" : schema->second.name;
    const auto count = counts.find(id);
    out += line(first ? "Topic information:" : "", "Topic: " + channel.topic + " | Type: " + type + " | Count: " +
                                                        std::to_string(count == counts.end() ? 0 : count->second) +
                                                        " | Serialization Format: " + channel.message_encoding);
    first = false;
  }
  if (reader.summary_used() && reader.statistics().message_count != messages) {
    // The reader records damage as warnings; this one is about statistics that disagree with the data.
    out += line("Note:", "the statistics record says " + std::to_string(reader.statistics().message_count) +
                             " messages; " + std::to_string(messages) + " are readable");
  }
  return out;
}

}  // namespace groove::topic
