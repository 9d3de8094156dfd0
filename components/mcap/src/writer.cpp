#include "groove/mcap/writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "byte_io.hpp"

namespace groove::mcap {

using namespace detail;

namespace {

std::runtime_error io_error(const std::string& path, const char* action) {
  return std::runtime_error(path + ": cannot " + action + ": " + std::strerror(errno));
}

void put_schema(std::vector<std::uint8_t>& out, const Schema& schema) {
  const auto at = begin_record(out, Opcode::kSchema);
  put_le<std::uint16_t>(out, schema.id);
  put_string(out, schema.name);
  put_string(out, schema.encoding);
  put_le<std::uint32_t>(out, static_cast<std::uint32_t>(schema.data.size()));
  put_bytes(out, schema.data);
  end_record(out, at);
}

void put_channel(std::vector<std::uint8_t>& out, const Channel& channel) {
  const auto at = begin_record(out, Opcode::kChannel);
  put_le<std::uint16_t>(out, channel.id);
  put_le<std::uint16_t>(out, channel.schema_id);
  put_string(out, channel.topic);
  put_string(out, channel.message_encoding);
  put_string_map(out, channel.metadata);
  end_record(out, at);
}

void put_u64_map(std::vector<std::uint8_t>& out, const std::map<std::uint16_t, std::uint64_t>& map) {
  put_le<std::uint32_t>(out, static_cast<std::uint32_t>(map.size() * 10));
  for (const auto& [key, value] : map) {
    put_le<std::uint16_t>(out, key);
    put_le<std::uint64_t>(out, value);
  }
}

void put_statistics(std::vector<std::uint8_t>& out, const Statistics& s) {
  const auto at = begin_record(out, Opcode::kStatistics);
  put_le<std::uint64_t>(out, s.message_count);
  put_le<std::uint16_t>(out, s.schema_count);
  put_le<std::uint32_t>(out, s.channel_count);
  put_le<std::uint32_t>(out, s.attachment_count);
  put_le<std::uint32_t>(out, s.metadata_count);
  put_le<std::uint32_t>(out, s.chunk_count);
  put_le<std::uint64_t>(out, s.message_start_time);
  put_le<std::uint64_t>(out, s.message_end_time);
  put_u64_map(out, s.channel_message_counts);
  end_record(out, at);
}

void put_chunk_index(std::vector<std::uint8_t>& out, const ChunkIndex& c) {
  const auto at = begin_record(out, Opcode::kChunkIndex);
  put_le<std::uint64_t>(out, c.message_start_time);
  put_le<std::uint64_t>(out, c.message_end_time);
  put_le<std::uint64_t>(out, c.chunk_start_offset);
  put_le<std::uint64_t>(out, c.chunk_length);
  put_u64_map(out, c.message_index_offsets);
  put_le<std::uint64_t>(out, c.message_index_length);
  put_string(out, c.compression);
  put_le<std::uint64_t>(out, c.compressed_size);
  put_le<std::uint64_t>(out, c.uncompressed_size);
  end_record(out, at);
}

}  // namespace

Writer::Writer(const std::string& path, WriterOptions options) : path_(path), options_(std::move(options)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw io_error(path_, "create the file");
  // Headroom for the record that crosses the threshold, so a chunk rarely reallocates.
  chunk_records_.reserve(options_.chunk_size + options_.chunk_size / 4);
  scratch_.reserve(4096);

  put_bytes(scratch_, kMagic);
  const auto at = begin_record(scratch_, Opcode::kHeader);
  put_string(scratch_, options_.profile);
  put_string(scratch_, options_.library);
  end_record(scratch_, at);
  data_crc_.update(scratch_);
  append_to_file(scratch_);
}

Writer::~Writer() {
  if (fd_ < 0) return;
  try {
    close();
  } catch (const std::exception&) {
    // Reported only through close(); the file keeps every chunk written so far.
  }
  if (fd_ >= 0) ::close(fd_);
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding,
                                 std::span<const std::uint8_t> data) {
  if (schemas_.size() >= std::numeric_limits<std::uint16_t>::max()) {
    throw std::invalid_argument(path_ + ": more than 65535 schemas");
  }
  Schema schema{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, {data.begin(), data.end()}};
  put_schema(chunk_records_, schema);
  schemas_.push_back(std::move(schema));
  statistics_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  return schemas_.back().id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic,
                                  const std::string& message_encoding,
                                  const std::map<std::string, std::string>& metadata) {
  if (schema_id > schemas_.size()) {
    throw std::invalid_argument(path_ + ": channel '" + topic + "' refers to unknown schema " + std::to_string(schema_id));
  }
  if (channels_.size() >= std::numeric_limits<std::uint16_t>::max()) {
    throw std::invalid_argument(path_ + ": more than 65535 channels");
  }
  Channel channel{static_cast<std::uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding, metadata};
  put_channel(chunk_records_, channel);
  statistics_.channel_message_counts[channel.id] = 0;
  channels_.push_back(std::move(channel));
  chunk_message_index_.emplace_back().reserve(1024);
  statistics_.channel_count = static_cast<std::uint32_t>(channels_.size());
  return channels_.back().id;
}

void Writer::write(const Message& message) {
  if (message.channel_id == 0 || message.channel_id > channels_.size()) {
    throw std::invalid_argument(path_ + ": message on unknown channel " + std::to_string(message.channel_id));
  }
  const std::uint64_t offset = chunk_records_.size();
  const auto at = begin_record(chunk_records_, Opcode::kMessage);
  put_le<std::uint16_t>(chunk_records_, message.channel_id);
  put_le<std::uint32_t>(chunk_records_, message.sequence);
  put_le<std::uint64_t>(chunk_records_, message.log_time);
  put_le<std::uint64_t>(chunk_records_, message.publish_time);
  put_bytes(chunk_records_, message.data);
  end_record(chunk_records_, at);
  chunk_message_index_[message.channel_id - 1].push_back({message.log_time, offset});

  if (!chunk_has_messages_ || message.log_time < chunk_start_time_) chunk_start_time_ = message.log_time;
  if (!chunk_has_messages_ || message.log_time > chunk_end_time_) chunk_end_time_ = message.log_time;
  chunk_has_messages_ = true;
  if (statistics_.message_count == 0 || message.log_time < statistics_.message_start_time) {
    statistics_.message_start_time = message.log_time;
  }
  if (statistics_.message_count == 0 || message.log_time > statistics_.message_end_time) {
    statistics_.message_end_time = message.log_time;
  }
  ++statistics_.message_count;
  ++statistics_.channel_message_counts[message.channel_id];

  if (chunk_records_.size() >= options_.chunk_size) write_chunk();
}

void Writer::flush() {
  if (fd_ < 0) throw std::logic_error(path_ + ": flush() after close()");
  write_chunk();
}

void Writer::append_to_file(std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw io_error(path_, "write");
    }
    done += static_cast<std::size_t>(n);
  }
  file_offset_ += bytes.size();
}

void Writer::write_chunk() {
  if (chunk_records_.empty()) return;
  ChunkIndex index;
  index.message_start_time = chunk_has_messages_ ? chunk_start_time_ : 0;
  index.message_end_time = chunk_has_messages_ ? chunk_end_time_ : 0;
  index.chunk_start_offset = file_offset_;
  index.compression = "";
  index.compressed_size = chunk_records_.size();
  index.uncompressed_size = chunk_records_.size();

  // Chunk record: fixed fields, then the records as its last (length-prefixed) field.
  scratch_.clear();
  put_u8(scratch_, static_cast<std::uint8_t>(Opcode::kChunk));
  put_le<std::uint64_t>(scratch_, 8 + 8 + 8 + 4 + 4 + 8 + chunk_records_.size());
  put_le<std::uint64_t>(scratch_, index.message_start_time);
  put_le<std::uint64_t>(scratch_, index.message_end_time);
  put_le<std::uint64_t>(scratch_, chunk_records_.size());
  put_le<std::uint32_t>(scratch_, crc32(chunk_records_));
  put_string(scratch_, index.compression);
  put_le<std::uint64_t>(scratch_, chunk_records_.size());
  index.chunk_length = scratch_.size() + chunk_records_.size();
  data_crc_.update(scratch_);
  data_crc_.update(chunk_records_);
  append_to_file(scratch_);
  append_to_file(chunk_records_);

  // One Message Index per channel with messages in this chunk, entries in log-time order.
  scratch_.clear();
  for (std::size_t c = 0; c < chunk_message_index_.size(); ++c) {
    auto& entries = chunk_message_index_[c];
    if (entries.empty()) continue;
    const auto by_time = [](const IndexEntry& a, const IndexEntry& b) { return a.log_time < b.log_time; };
    if (!std::is_sorted(entries.begin(), entries.end(), by_time)) {
      std::stable_sort(entries.begin(), entries.end(), by_time);
    }
    const auto channel_id = static_cast<std::uint16_t>(c + 1);
    index.message_index_offsets[channel_id] = file_offset_ + scratch_.size();
    const auto at = begin_record(scratch_, Opcode::kMessageIndex);
    put_le<std::uint16_t>(scratch_, channel_id);
    put_le<std::uint32_t>(scratch_, static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& entry : entries) {
      put_le<std::uint64_t>(scratch_, entry.log_time);
      put_le<std::uint64_t>(scratch_, entry.offset);
    }
    end_record(scratch_, at);
    entries.clear();
  }
  index.message_index_length = scratch_.size();
  data_crc_.update(scratch_);
  append_to_file(scratch_);

  chunk_indexes_.push_back(std::move(index));
  statistics_.chunk_count = static_cast<std::uint32_t>(chunk_indexes_.size());
  chunk_records_.clear();
  chunk_has_messages_ = false;
}

void Writer::close() {
  if (fd_ < 0) return;
  write_chunk();

  scratch_.clear();
  const auto data_end_at = begin_record(scratch_, Opcode::kDataEnd);
  put_le<std::uint32_t>(scratch_, data_crc_.value());
  end_record(scratch_, data_end_at);
  append_to_file(scratch_);

  // Summary: one group per opcode, each located by a Summary Offset record.
  const std::uint64_t summary_start = file_offset_;
  std::vector<std::uint8_t> summary;
  struct Group {
    Opcode opcode;
    std::uint64_t start;
    std::uint64_t length;
  };
  std::vector<Group> groups;
  const auto group = [&](Opcode opcode, const auto& put_records) {
    const std::size_t begin = summary.size();
    put_records();
    if (summary.size() > begin) groups.push_back({opcode, summary_start + begin, summary.size() - begin});
  };
  group(Opcode::kSchema, [&] { for (const auto& s : schemas_) put_schema(summary, s); });
  group(Opcode::kChannel, [&] { for (const auto& c : channels_) put_channel(summary, c); });
  group(Opcode::kStatistics, [&] { put_statistics(summary, statistics_); });
  group(Opcode::kChunkIndex, [&] { for (const auto& c : chunk_indexes_) put_chunk_index(summary, c); });

  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& g : groups) {
    const auto at = begin_record(summary, Opcode::kSummaryOffset);
    put_u8(summary, static_cast<std::uint8_t>(g.opcode));
    put_le<std::uint64_t>(summary, g.start);
    put_le<std::uint64_t>(summary, g.length);
    end_record(summary, at);
  }

  // Footer; its CRC covers the summary, the summary offsets and the footer up to the CRC field.
  put_u8(summary, static_cast<std::uint8_t>(Opcode::kFooter));
  put_le<std::uint64_t>(summary, 8 + 8 + 4);
  put_le<std::uint64_t>(summary, summary_start);
  put_le<std::uint64_t>(summary, summary_offset_start);
  put_le<std::uint32_t>(summary, crc32(summary));
  put_bytes(summary, kMagic);
  append_to_file(summary);

  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw io_error(path_, "close");
}

}  // namespace groove::mcap
