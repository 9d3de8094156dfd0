#include "groove/mcap/reader.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <queue>

#include "byte_io.hpp"
#include "groove/mcap/crc32.hpp"

namespace groove::mcap {

using namespace detail;

namespace {

constexpr std::uint64_t kRecordHeaderSize = 1 + 8;             // opcode, content length
constexpr std::uint64_t kFooterSize = kRecordHeaderSize + 20;  // summary_start, offset_start, crc

std::string hex32(std::uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08x", value);
  return text;
}

Schema parse_schema(ByteReader& r) {
  Schema schema;
  schema.id = r.u16();
  schema.name = r.string();
  schema.encoding = r.string();
  const auto data = r.bytes(r.u32());
  schema.data.assign(data.begin(), data.end());
  return schema;
}

Channel parse_channel(ByteReader& r) {
  Channel channel;
  channel.id = r.u16();
  channel.schema_id = r.u16();
  channel.topic = r.string();
  channel.message_encoding = r.string();
  channel.metadata = r.string_map();
  return channel;
}

Message parse_message(ByteReader& r) {
  Message message;
  message.channel_id = r.u16();
  message.sequence = r.u32();
  message.log_time = r.u64();
  message.publish_time = r.u64();
  message.data = r.bytes(r.remaining());
  return message;
}

ChunkIndex parse_chunk_index(ByteReader& r) {
  ChunkIndex index;
  index.message_start_time = r.u64();
  index.message_end_time = r.u64();
  index.chunk_start_offset = r.u64();
  index.chunk_length = r.u64();
  index.message_index_offsets = r.u64_map<std::uint16_t>();
  index.message_index_length = r.u64();
  index.compression = r.string();
  index.compressed_size = r.u64();
  index.uncompressed_size = r.u64();
  return index;
}

Statistics parse_statistics(ByteReader& r) {
  Statistics s;
  s.message_count = r.u64();
  s.schema_count = r.u16();
  s.channel_count = r.u32();
  s.attachment_count = r.u32();
  s.metadata_count = r.u32();
  s.chunk_count = r.u32();
  s.message_start_time = r.u64();
  s.message_end_time = r.u64();
  s.channel_message_counts = r.u64_map<std::uint16_t>();
  return s;
}

void count_message(Statistics& s, const Message& message) {
  if (s.message_count == 0 || message.log_time < s.message_start_time) s.message_start_time = message.log_time;
  if (s.message_count == 0 || message.log_time > s.message_end_time) s.message_end_time = message.log_time;
  ++s.message_count;
  ++s.channel_message_counts[message.channel_id];
}

}  // namespace

Reader::Reader(const std::string& path) : path_(path) {
  const int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw McapError(path_ + ": cannot open: " + std::strerror(errno));
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    throw McapError(path_ + ": not a regular file");
  }
  size_ = static_cast<std::uint64_t>(info.st_size);
  if (size_ > 0) {
    void* mapped = ::mmap(nullptr, static_cast<std::size_t>(size_), PROT_READ, MAP_PRIVATE, fd, 0);
    if (mapped == MAP_FAILED) {
      ::close(fd);
      throw McapError(path_ + ": cannot map the file: " + std::strerror(errno));
    }
    data_ = static_cast<const std::uint8_t*>(mapped);
  }
  ::close(fd);

  try {
    if (size_ < kMagic.size() || std::memcmp(data_, kMagic.data(), kMagic.size()) != 0) {
      throw McapError(path_ + ": not an MCAP file (it does not start with the MCAP magic \\x89MCAP0\\r\\n)");
    }
    ByteReader r({data_ + kMagic.size(), static_cast<std::size_t>(size_ - kMagic.size())}, kMagic.size(), "Header");
    if (r.remaining() < kRecordHeaderSize || r.u8() != static_cast<std::uint8_t>(Opcode::kHeader)) {
      throw McapError(path_ + ": no Header record after the magic");
    }
    ByteReader header(r.bytes(r.u64()), kMagic.size() + kRecordHeaderSize, "Header");
    header_.profile = header.string();
    header_.library = header.string();
    read_summary();
    if (!summary_used_) scan_data_section();
  } catch (const McapError& error) {
    if (data_ != nullptr) ::munmap(const_cast<std::uint8_t*>(data_), static_cast<std::size_t>(size_));
    const std::string what = error.what();
    throw McapError(what.rfind(path_, 0) == 0 ? what : path_ + ": " + what);
  }
}

Reader::~Reader() {
  if (data_ != nullptr) ::munmap(const_cast<std::uint8_t*>(data_), static_cast<std::size_t>(size_));
}

void Reader::add_warning(std::string warning) { warnings_.push_back(std::move(warning)); }

void Reader::read_summary() {
  const std::string rebuilt = "; the index is rebuilt by scanning the data section";
  if (size_ < kMagic.size() * 2 + kFooterSize ||
      std::memcmp(data_ + size_ - kMagic.size(), kMagic.data(), kMagic.size()) != 0) {
    add_warning("the file does not end with a Footer and the MCAP magic: it is truncated (was the recorder "
                "killed?)" + rebuilt);
    return;
  }
  const std::uint64_t footer_at = size_ - kMagic.size() - kFooterSize;
  ByteReader footer({data_ + footer_at, static_cast<std::size_t>(kFooterSize)}, footer_at, "Footer");
  if (footer.u8() != static_cast<std::uint8_t>(Opcode::kFooter) || footer.u64() != 20) {
    add_warning("no Footer record before the trailing magic" + rebuilt);
    return;
  }
  const std::uint64_t summary_start = footer.u64();
  const std::uint64_t summary_offset_start = footer.u64();
  const std::uint32_t summary_crc = footer.u32();
  if (summary_start == 0) return;  // a valid file without summary: scanning is the only way
  const std::uint64_t summary_end = summary_offset_start != 0 ? summary_offset_start : footer_at;
  if (summary_start > summary_end || summary_end > footer_at) {
    add_warning("the Footer points outside the file (summary at byte " + std::to_string(summary_start) + ")" + rebuilt);
    return;
  }
  if (summary_crc != 0) {
    const std::uint32_t computed =
        crc32({data_ + summary_start, static_cast<std::size_t>(footer_at + kFooterSize - 4 - summary_start)});
    if (computed != summary_crc) {
      add_warning("the summary fails its CRC (stored " + hex32(summary_crc) + ", computed " + hex32(computed) + ")" +
                  rebuilt);
      return;
    }
  }

  bool has_statistics = false;
  try {
    ByteReader r({data_ + summary_start, static_cast<std::size_t>(summary_end - summary_start)}, summary_start,
                 "summary record");
    while (!r.done()) {
      const auto opcode = static_cast<Opcode>(r.u8());
      ByteReader body(r.bytes(r.u64()), r.offset(), "summary record");
      switch (opcode) {
        case Opcode::kSchema: {
          Schema schema = parse_schema(body);
          schemas_[schema.id] = std::move(schema);
          break;
        }
        case Opcode::kChannel: {
          Channel channel = parse_channel(body);
          channels_[channel.id] = std::move(channel);
          break;
        }
        case Opcode::kChunkIndex: chunks_.push_back(parse_chunk_index(body)); break;
        case Opcode::kStatistics:
          statistics_ = parse_statistics(body);
          has_statistics = true;
          break;
        default: break;  // attachment and metadata indexes: not used here
      }
    }
  } catch (const McapError& error) {
    add_warning(std::string("the summary is unreadable (") + error.what() + ")" + rebuilt);
    schemas_.clear();
    channels_.clear();
    chunks_.clear();
    return;
  }
  for (const auto& chunk : chunks_) {
    if (chunk.chunk_start_offset > summary_start || chunk.chunk_length > summary_start - chunk.chunk_start_offset) {
      add_warning("a Chunk Index points outside the data section (byte " + std::to_string(chunk.chunk_start_offset) +
                  ")" + rebuilt);
      schemas_.clear();
      channels_.clear();
      chunks_.clear();
      return;
    }
  }
  // Messages outside chunks are not indexed: a file that has them (or no statistics) is scanned.
  if (!has_statistics || (statistics_.message_count > 0 && chunks_.empty())) {
    schemas_.clear();
    channels_.clear();
    chunks_.clear();
    return;
  }
  std::sort(chunks_.begin(), chunks_.end(),
            [](const ChunkIndex& a, const ChunkIndex& b) { return a.chunk_start_offset < b.chunk_start_offset; });
  summary_used_ = true;
}

void Reader::scan_data_section() {
  schemas_.clear();
  channels_.clear();
  chunks_.clear();
  loose_messages_.clear();
  statistics_ = Statistics{};

  std::uint64_t position = kMagic.size();
  position += kRecordHeaderSize + ByteReader({data_ + position + 1, 8}, position + 1, "Header").u64();
  std::vector<Message> messages;
  while (position < size_) {
    if (size_ - position < kRecordHeaderSize) {
      add_warning("the file ends inside a record header at byte " + std::to_string(position) +
                  " (truncated); everything before it is readable");
      break;
    }
    const auto opcode = static_cast<Opcode>(data_[position]);
    const std::uint64_t length = ByteReader({data_ + position + 1, 8}, position + 1, "record").u64();
    if (length > size_ - position - kRecordHeaderSize) {
      add_warning("the file is truncated at byte " + std::to_string(size_) + ": the record at byte " +
                  std::to_string(position) + " (opcode " + std::to_string(static_cast<int>(opcode)) + ") needs " +
                  std::to_string(length) + " bytes, " + std::to_string(size_ - position - kRecordHeaderSize) +
                  " are there; everything before it is readable");
      break;
    }
    const std::uint64_t record_length = kRecordHeaderSize + length;
    ByteReader body({data_ + position + kRecordHeaderSize, static_cast<std::size_t>(length)},
                    position + kRecordHeaderSize, "record");
    if (opcode == Opcode::kDataEnd || opcode == Opcode::kFooter) break;
    try {
      switch (opcode) {
        case Opcode::kSchema: {
          Schema schema = parse_schema(body);
          schemas_[schema.id] = std::move(schema);
          break;
        }
        case Opcode::kChannel: {
          Channel channel = parse_channel(body);
          channels_[channel.id] = std::move(channel);
          break;
        }
        case Opcode::kMessage:
          count_message(statistics_, parse_message(body));
          loose_messages_.push_back(position);
          break;
        case Opcode::kChunk: {
          messages.clear();
          if (!parse_chunk(position, record_length, messages, true)) break;
          ChunkIndex index;
          index.chunk_start_offset = position;
          index.chunk_length = record_length;
          index.message_start_time = body.u64();
          index.message_end_time = body.u64();
          index.uncompressed_size = body.u64();
          index.compressed_size = index.uncompressed_size;
          for (const auto& message : messages) count_message(statistics_, message);
          chunks_.push_back(std::move(index));
          break;
        }
        default: break;  // message indexes, attachments, metadata: not needed to read messages
      }
    } catch (const McapError& error) {
      add_warning(std::string("skipped an unreadable record: ") + error.what());
    }
    position += record_length;
  }
  statistics_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  statistics_.channel_count = static_cast<std::uint32_t>(channels_.size());
  statistics_.chunk_count = static_cast<std::uint32_t>(chunks_.size());
}

bool Reader::parse_chunk(std::uint64_t offset, std::uint64_t length, std::vector<Message>& out,
                         bool collect_definitions) {
  const auto report = [&](const std::string& problem) {
    if (std::find(damaged_chunks_.begin(), damaged_chunks_.end(), offset) == damaged_chunks_.end()) {
      damaged_chunks_.push_back(offset);
      add_warning("the chunk at byte " + std::to_string(offset) + " " + problem + ": its messages are skipped");
    }
    out.clear();
    return false;
  };
  if (offset > size_ || length > size_ - offset) return report("lies outside the file");
  try {
    ByteReader r({data_ + offset, static_cast<std::size_t>(length)}, offset, "Chunk");
    if (r.u8() != static_cast<std::uint8_t>(Opcode::kChunk)) return report("is not a Chunk record");
    ByteReader chunk(r.bytes(r.u64()), r.offset(), "Chunk");
    chunk.u64();  // message_start_time
    chunk.u64();  // message_end_time
    const std::uint64_t uncompressed_size = chunk.u64();
    const std::uint32_t stored_crc = chunk.u32();
    const std::string compression = chunk.string();
    const std::uint64_t records_length = chunk.u64();
    const std::uint64_t records_offset = chunk.offset();
    const auto records = chunk.bytes(records_length);
    if (!compression.empty()) return report("uses compression '" + compression + "', which this reader does not implement");
    if (uncompressed_size != records.size()) return report("declares " + std::to_string(uncompressed_size) +
                                                           " bytes of records but holds " + std::to_string(records.size()));
    if (stored_crc != 0) {
      const std::uint32_t computed = crc32(records);
      if (computed != stored_crc) {
        return report("fails its CRC (stored " + hex32(stored_crc) + ", computed " + hex32(computed) + ")");
      }
    }
    ByteReader inner(records, records_offset, "record inside a chunk");
    while (!inner.done()) {
      const auto opcode = static_cast<Opcode>(inner.u8());
      ByteReader body(inner.bytes(inner.u64()), inner.offset(), "record inside a chunk");
      if (opcode == Opcode::kMessage) {
        out.push_back(parse_message(body));
      } else if (collect_definitions && opcode == Opcode::kSchema) {
        Schema schema = parse_schema(body);
        schemas_[schema.id] = std::move(schema);
      } else if (collect_definitions && opcode == Opcode::kChannel) {
        Channel channel = parse_channel(body);
        channels_[channel.id] = std::move(channel);
      }
    }
  } catch (const McapError& error) {
    return report(std::string("is malformed (") + error.what() + ")");
  }
  return true;
}

std::uint64_t Reader::read_messages(const std::function<bool(const Message&)>& visit, MessageOrder order) {
  // A source is one chunk, or one Message record outside chunks; `key` orders sources by file position.
  struct Source {
    std::uint64_t key = 0;
    std::vector<Message> messages;
    std::size_t next = 0;
  };
  const auto load_loose = [&](std::uint64_t offset, Source& source) {
    source.key = offset;
    ByteReader r({data_ + offset, static_cast<std::size_t>(size_ - offset)}, offset, "Message");
    r.u8();
    ByteReader body(r.bytes(r.u64()), r.offset(), "Message");
    source.messages.push_back(parse_message(body));
  };
  const auto load_chunk = [&](const ChunkIndex& chunk, Source& source) {
    source.key = chunk.chunk_start_offset;
    parse_chunk(chunk.chunk_start_offset, chunk.chunk_length, source.messages, false);
  };

  std::uint64_t visited = 0;
  if (order == MessageOrder::kFile) {
    std::size_t c = 0;
    std::size_t l = 0;
    Source source;
    while (c < chunks_.size() || l < loose_messages_.size()) {
      source = Source{};
      if (l >= loose_messages_.size() || (c < chunks_.size() && chunks_[c].chunk_start_offset < loose_messages_[l])) {
        load_chunk(chunks_[c++], source);
      } else {
        load_loose(loose_messages_[l++], source);
      }
      for (const auto& message : source.messages) {
        ++visited;
        if (!visit(message)) return visited;
      }
    }
    return visited;
  }

  // Log-time order: a k-way merge over chunks, loading a chunk only once the merge reaches its
  // start time, so memory holds the overlapping chunks only.
  struct Pending {
    std::uint64_t start_time;
    std::uint64_t offset;
    const ChunkIndex* chunk;  // nullptr: a loose message
  };
  std::vector<Pending> pending;
  for (const auto& chunk : chunks_) pending.push_back({chunk.message_start_time, chunk.chunk_start_offset, &chunk});
  for (const auto offset : loose_messages_) {
    ByteReader r({data_ + offset + kRecordHeaderSize + 2 + 4, 8}, offset, "Message");
    pending.push_back({r.u64(), offset, nullptr});
  }
  std::sort(pending.begin(), pending.end(), [](const Pending& a, const Pending& b) {
    return a.start_time != b.start_time ? a.start_time < b.start_time : a.offset < b.offset;
  });

  std::vector<std::unique_ptr<Source>> active;
  const auto later = [](const Source* a, const Source* b) {
    const auto& x = a->messages[a->next];
    const auto& y = b->messages[b->next];
    return x.log_time != y.log_time ? x.log_time > y.log_time : a->key > b->key;
  };
  std::priority_queue<Source*, std::vector<Source*>, decltype(later)> heap(later);
  std::size_t next_pending = 0;
  while (true) {
    while (next_pending < pending.size() &&
           (heap.empty() || pending[next_pending].start_time <= heap.top()->messages[heap.top()->next].log_time)) {
      auto source = std::make_unique<Source>();
      const Pending& p = pending[next_pending++];
      if (p.chunk != nullptr) {
        load_chunk(*p.chunk, *source);
      } else {
        load_loose(p.offset, *source);
      }
      std::stable_sort(source->messages.begin(), source->messages.end(),
                       [](const Message& a, const Message& b) { return a.log_time < b.log_time; });
      if (source->messages.empty()) continue;
      heap.push(source.get());
      active.push_back(std::move(source));
    }
    if (heap.empty()) break;
    Source* source = heap.top();
    heap.pop();
    ++visited;
    if (!visit(source->messages[source->next])) return visited;
    if (++source->next < source->messages.size()) {
      heap.push(source);
    } else {
      std::erase_if(active, [&](const std::unique_ptr<Source>& s) { return s.get() == source; });
    }
  }
  return visited;
}

}  // namespace groove::mcap
