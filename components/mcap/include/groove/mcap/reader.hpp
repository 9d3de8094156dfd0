#pragma once
// Reads an MCAP file (mapped read-only). With an intact footer and summary it uses the summary's
// schemas, channels, statistics and chunk indexes. Without them (a recorder killed before
// close(), a file cut short, a damaged summary) it rebuilds all of that by scanning the data
// section record by record up to the last complete chunk, and says so in warnings(): the
// readable prefix with a warning, never a crash. Everything read from the file is bounds-checked.
//
// Errors that leave nothing to read (no MCAP magic, no Header) throw McapError naming the file.
// Damage inside the data (a chunk failing its CRC, a record running past its chunk, a compression
// this reader does not implement) skips that chunk and adds a warning.
//
// Supports what groove and common writers produce: chunked (uncompressed) and unchunked messages.

#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "groove/mcap/records.hpp"

namespace groove::mcap {

class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class MessageOrder {
  kFile,     // as stored
  kLogTime,  // by log_time; ties keep file order
};

class Reader {
 public:
  explicit Reader(const std::string& path);
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  const std::string& path() const { return path_; }
  std::uint64_t file_size() const { return size_; }
  const Header& header() const { return header_; }
  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }
  // Chunks in file order.
  const std::vector<ChunkIndex>& chunk_indexes() const { return chunks_; }
  // From the summary, or counted by the scan when the summary was not used.
  const Statistics& statistics() const { return statistics_; }
  // False when the index was rebuilt by scanning (see warnings()).
  bool summary_used() const { return summary_used_; }
  // What was wrong with the file; grows while read_messages() meets damaged chunks.
  const std::vector<std::string>& warnings() const { return warnings_; }

  // Calls `visit` for every readable message until it returns false; returns how many were visited.
  std::uint64_t read_messages(const std::function<bool(const Message&)>& visit,
                              MessageOrder order = MessageOrder::kLogTime);

 private:
  struct ChunkMessages;

  void read_summary();
  void scan_data_section();
  // Messages of one chunk in record order; false (with a warning) when the chunk is unreadable.
  // Schema and Channel records met inside are added when `collect_definitions`.
  bool parse_chunk(std::uint64_t offset, std::uint64_t length, std::vector<Message>& out,
                   bool collect_definitions);
  void add_warning(std::string warning);

  std::string path_;
  const std::uint8_t* data_ = nullptr;
  std::uint64_t size_ = 0;
  Header header_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::vector<ChunkIndex> chunks_;
  std::vector<std::uint64_t> loose_messages_;  // file offsets of Message records outside chunks
  Statistics statistics_;
  bool summary_used_ = false;
  std::vector<std::string> warnings_;
  std::vector<std::uint64_t> damaged_chunks_;  // offsets already reported
};

}  // namespace groove::mcap
