#pragma once
// Writes an MCAP file: messages are gathered into uncompressed chunks (Schema and Channel records
// go into the chunk where they are first defined), each chunk is followed by one Message Index
// record per channel and handed to the kernel at once, so a writer killed at any moment (SIGKILL,
// power aside) leaves a file whose every complete chunk is readable (see Reader's recovery).
// close() adds Data End (with the data-section CRC), the summary (schemas, channels, statistics,
// chunk indexes), the Summary Offset records and the footer, so indexed readers seek directly.
//
// write() copies into a buffer reserved for one chunk; it allocates only while a chunk or a
// channel's index grows beyond what earlier chunks needed. I/O errors throw std::runtime_error
// naming the file.

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "groove/mcap/crc32.hpp"
#include "groove/mcap/records.hpp"

namespace groove::mcap {

struct WriterOptions {
  std::string profile;                  // Header.profile ("" = none of the well-known profiles)
  std::string library = "groove-mcap";  // Header.library
  std::size_t chunk_size = 1u << 20;    // bytes of records after which a chunk is written
};

class Writer {
 public:
  // Creates (truncates) `path` and writes the magic and the Header.
  Writer(const std::string& path, WriterOptions options = {});
  // Finishes the file if close() was not called; errors are lost then, so call close().
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Ids are assigned from 1 in call order. `schema_id` 0 means "no schema".
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           std::span<const std::uint8_t> data);
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata);

  // `message.channel_id` must come from add_channel (std::invalid_argument otherwise).
  void write(const Message& message);

  // Writes the current chunk now (no-op when it holds no record): bounds what a kill can lose.
  void flush();

  // Writes the rest of the file; the writer is unusable afterwards.
  void close();

  // File size once the current chunk is written (what a size-based split compares).
  std::uint64_t bytes_written() const { return file_offset_ + chunk_records_.size(); }
  std::uint64_t message_count() const { return statistics_.message_count; }
  const std::string& path() const { return path_; }

 private:
  struct IndexEntry {
    Timestamp log_time;
    std::uint64_t offset;  // into the chunk's records
  };

  void append_to_file(std::span<const std::uint8_t> bytes);
  void write_chunk();

  std::string path_;
  WriterOptions options_;
  int fd_ = -1;
  std::uint64_t file_offset_ = 0;
  Crc32 data_crc_;

  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  Statistics statistics_;
  std::vector<ChunkIndex> chunk_indexes_;

  std::vector<std::uint8_t> chunk_records_;
  std::vector<std::vector<IndexEntry>> chunk_message_index_;  // by channel id - 1
  Timestamp chunk_start_time_ = 0;
  Timestamp chunk_end_time_ = 0;
  bool chunk_has_messages_ = false;
  std::vector<std::uint8_t> scratch_;  // record headers and message index records
};

}  // namespace groove::mcap
