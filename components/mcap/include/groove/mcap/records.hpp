#pragma once
// MCAP records (format version 0, https://mcap.dev/spec) as plain structs. A file is
//   magic, Header, data section (Chunks each followed by its Message Index records, ..., Data End),
//   summary section (Schema, Channel, Statistics, Chunk Index groups), Summary Offset records,
//   Footer, magic.
// Every record on disk is <opcode u8><content length u64><content>, little-endian throughout.

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace groove::mcap {

inline constexpr std::array<std::uint8_t, 8> kMagic{0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// Nanoseconds; groove writes the system clock (Unix epoch) into log_time.
using Timestamp = std::uint64_t;

struct Header {
  std::string profile;
  std::string library;
};

struct Schema {
  std::uint16_t id = 0;      // never 0 (0 means "no schema")
  std::string name;          // e.g. groove::msg::HalState
  std::string encoding;      // e.g. omgidl
  std::vector<std::uint8_t> data;
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  // e.g. cdr
  std::map<std::string, std::string> metadata;
};

// A message as written or read: `data` points into the caller's buffer (writing) or into the
// mapped file (reading) and is valid only during the call.
struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  Timestamp log_time = 0;      // when it was recorded
  Timestamp publish_time = 0;  // when it was published
  std::span<const std::uint8_t> data;
};

struct ChunkIndex {
  Timestamp message_start_time = 0;
  Timestamp message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;  // from the start of the file to the chunk's opcode
  std::uint64_t chunk_length = 0;        // of the whole chunk record, opcode and length included
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  // channel id -> file offset
  std::uint64_t message_index_length = 0;
  std::string compression;               // "" = uncompressed
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  Timestamp message_start_time = 0;
  Timestamp message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

}  // namespace groove::mcap
