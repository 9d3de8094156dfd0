#pragma once
// Temporary files and a reference recording for the MCAP tests.

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "groove/mcap/reader.hpp"
#include "groove/mcap/writer.hpp"

namespace groove::mcap::testing {

// A file in the system temp folder, unique per process, removed when the object goes away.
class TempFile {
 public:
  explicit TempFile(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / ("groove_mcap_" + std::to_string(::getpid()) + "_" + name)) {}
  ~TempFile() { std::filesystem::remove(path_); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

struct StoredMessage {
  std::uint16_t channel_id;
  std::uint32_t sequence;
  Timestamp log_time;
  Timestamp publish_time;
  std::vector<std::uint8_t> data;
  bool operator==(const StoredMessage&) const = default;
};

inline StoredMessage stored(const Message& m) {
  return {m.channel_id, m.sequence, m.log_time, m.publish_time, {m.data.begin(), m.data.end()}};
}

inline void write_all(Writer& writer, const std::vector<StoredMessage>& messages) {
  for (const auto& m : messages) writer.write({m.channel_id, m.sequence, m.log_time, m.publish_time, m.data});
}

inline std::vector<StoredMessage> read_all(Reader& reader, MessageOrder order = MessageOrder::kFile) {
  std::vector<StoredMessage> out;
  reader.read_messages([&](const Message& m) { out.push_back(stored(m)); return true; }, order);
  return out;
}

inline std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// Two channels, messages of varied sizes with increasing log times, small chunks: `count`
// messages spread over many chunks.
struct Recording {
  std::vector<StoredMessage> messages;
  std::vector<std::uint8_t> schema_text{'s', 't', 'r', 'u', 'c', 't'};
};

inline Recording make_recording(const std::string& path, std::size_t count, std::size_t chunk_size) {
  Recording recording;
  Writer writer(path, {"", "test", chunk_size});
  const auto schema = writer.add_schema("test::A", "omgidl", recording.schema_text);
  const auto a = writer.add_channel(schema, "topic/a", "cdr", {{"qos", "reliable"}});
  const auto b = writer.add_channel(schema, "topic/b", "cdr", {});
  for (std::size_t i = 0; i < count; ++i) {
    StoredMessage m{i % 3 == 0 ? b : a, static_cast<std::uint32_t>(i), 1'000'000 + 10 * i, 500 + i, {}};
    m.data.resize(4 + (i * 37) % 200);
    for (std::size_t k = 0; k < m.data.size(); ++k) m.data[k] = static_cast<std::uint8_t>(i + 3 * k);
    recording.messages.push_back(std::move(m));
  }
  write_all(writer, recording.messages);
  writer.close();
  return recording;
}

}  // namespace groove::mcap::testing
