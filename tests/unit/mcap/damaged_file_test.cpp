// The Reader on damaged input: every possible truncation and every single-byte corruption of a
// recording, files that are not MCAP at all, and files from other kinds of writers (unchunked,
// compressed). It must give the readable part with a warning, or a clear error: never a crash,
// never a message that differs from what was written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "test_files.hpp"

namespace groove::mcap {
namespace {

using testing::read_all;
using testing::StoredMessage;
using testing::TempFile;

bool contains(const std::vector<std::string>& warnings, const std::string& text) {
  return std::any_of(warnings.begin(), warnings.end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

bool is_subsequence(const std::vector<StoredMessage>& part, const std::vector<StoredMessage>& whole) {
  std::size_t i = 0;
  for (const auto& m : whole) {
    if (i < part.size() && part[i] == m) ++i;
  }
  return i == part.size();
}

// Little-endian record builder for hand-made files.
struct Bytes {
  std::vector<std::uint8_t> data;
  template <class Int>
  Bytes& le(Int value) {
    for (std::size_t i = 0; i < sizeof(Int); ++i) data.push_back(static_cast<std::uint8_t>(static_cast<std::uint64_t>(value) >> (8 * i)));
    return *this;
  }
  Bytes& str(const std::string& s) {
    le<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    data.insert(data.end(), s.begin(), s.end());
    return *this;
  }
  Bytes& raw(const std::vector<std::uint8_t>& b) {
    data.insert(data.end(), b.begin(), b.end());
    return *this;
  }
  Bytes& record(Opcode opcode, const Bytes& content) {
    le<std::uint8_t>(static_cast<std::uint8_t>(opcode)).le<std::uint64_t>(content.data.size());
    return raw(content.data);
  }
};

Bytes file_start() {
  Bytes b;
  b.raw({kMagic.begin(), kMagic.end()});
  return b.record(Opcode::kHeader, Bytes().str("").str("hand-made"));
}

Bytes file_end(Bytes b) {
  b.record(Opcode::kDataEnd, Bytes().le<std::uint32_t>(0));
  b.record(Opcode::kFooter, Bytes().le<std::uint64_t>(0).le<std::uint64_t>(0).le<std::uint32_t>(0));
  return b.raw({kMagic.begin(), kMagic.end()});
}

TEST(DamagedFile, EveryTruncationGivesTheCompleteChunksOrAClearError) {
  TempFile file("truncate_source.mcap");
  TempFile cut("truncate_cut.mcap");
  const auto recording = testing::make_recording(file.path(), 60, 400);
  const auto bytes = testing::file_bytes(file.path());
  Reader full(file.path());
  const auto chunks = full.chunk_indexes();
  ASSERT_GT(chunks.size(), 5u);
  const std::size_t header_end = 8 + 9 + 4 + 0 + 4 + 4;  // magic, Header("", "test")

  testing::write_bytes(cut.path(), bytes);
  for (std::size_t length = bytes.size(); length-- > 0;) {
    std::filesystem::resize_file(cut.path(), length);  // from the whole file down, one byte at a time
    if (length < header_end) {
      EXPECT_THROW(Reader reader(cut.path()), McapError) << "cut at " << length;
      continue;
    }
    // The messages of the chunks that lie wholly inside the cut (log times increase in this file).
    std::vector<StoredMessage> expected;
    for (const auto& chunk : chunks) {
      if (chunk.chunk_start_offset + chunk.chunk_length > length) continue;
      for (const auto& m : recording.messages) {
        if (m.log_time >= chunk.message_start_time && m.log_time <= chunk.message_end_time) expected.push_back(m);
      }
    }
    Reader reader(cut.path());
    EXPECT_FALSE(reader.warnings().empty()) << "cut at " << length;
    EXPECT_EQ(reader.statistics().message_count, expected.size()) << "cut at " << length;
    ASSERT_EQ(read_all(reader), expected) << "cut at " << length;
  }
}

TEST(DamagedFile, NoSingleByteCorruptionYieldsAnAlteredMessage) {
  TempFile file("flip_source.mcap");
  TempFile flipped("flip_damaged.mcap");
  const auto recording = testing::make_recording(file.path(), 30, 400);
  const auto bytes = testing::file_bytes(file.path());
  std::size_t runs_with_warnings = 0;
  testing::write_bytes(flipped.path(), bytes);
  std::fstream damaged(flipped.path(), std::ios::binary | std::ios::in | std::ios::out);
  const auto put = [&](std::size_t at, std::uint8_t value) {
    damaged.seekp(static_cast<std::streamoff>(at));
    damaged.put(static_cast<char>(value));
    damaged.flush();
  };
  for (std::size_t at = 0; at < bytes.size(); ++at) {
    put(at, bytes[at] ^ 0x5A);
    try {
      Reader reader(flipped.path());
      const auto messages = read_all(reader, MessageOrder::kFile);
      EXPECT_TRUE(is_subsequence(messages, recording.messages)) << "byte " << at;
      if (!reader.warnings().empty()) ++runs_with_warnings;
      const auto by_time = read_all(reader, MessageOrder::kLogTime);
      EXPECT_EQ(by_time.size(), messages.size()) << "byte " << at;
    } catch (const McapError& error) {
      // Only the magic and the Header are beyond repair.
      EXPECT_LT(at, 8u + 9u + 8u + 4u) << "byte " << at << ": " << error.what();
    }
    put(at, bytes[at]);
  }
  // Chunks and summary are CRC-protected: most flips are noticed.
  EXPECT_GT(runs_with_warnings, bytes.size() / 2);
}

TEST(DamagedFile, AFlipInsideAChunkSkipsThatChunkOnly) {
  TempFile file("flip_chunk.mcap");
  const auto recording = testing::make_recording(file.path(), 60, 400);
  auto bytes = testing::file_bytes(file.path());
  std::vector<ChunkIndex> chunks;
  {
    Reader reader(file.path());
    chunks = reader.chunk_indexes();
  }
  const ChunkIndex& victim = chunks[2];
  bytes[victim.chunk_start_offset + victim.chunk_length - 5] ^= 0x01;  // inside its last record
  testing::write_bytes(file.path(), bytes);

  Reader reader(file.path());
  EXPECT_TRUE(reader.summary_used());
  const auto messages = read_all(reader);
  ASSERT_TRUE(contains(reader.warnings(), "byte " + std::to_string(victim.chunk_start_offset) + " fails its CRC"))
      << (reader.warnings().empty() ? "" : reader.warnings().front());
  std::vector<StoredMessage> expected;
  for (const auto& m : recording.messages) {
    if (m.log_time < victim.message_start_time || m.log_time > victim.message_end_time) expected.push_back(m);
  }
  EXPECT_EQ(messages, expected);
}

TEST(DamagedFile, FilesThatAreNotMcapGiveAClearError) {
  TempFile empty("empty.bin");
  testing::write_bytes(empty.path(), {});
  TempFile text("text.bin");
  testing::write_bytes(text.path(), {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd', '\n'});
  for (const auto* path : {&empty, &text}) {
    try {
      Reader reader(path->path());
      FAIL() << path->path() << " was accepted";
    } catch (const McapError& error) {
      EXPECT_NE(std::string(error.what()).find(path->path() + ": not an MCAP file"), std::string::npos) << error.what();
    }
  }
  EXPECT_THROW(Reader("/nonexistent/file.mcap"), McapError);
  EXPECT_THROW(Reader("/tmp"), McapError);
}

TEST(DamagedFile, UnchunkedMessagesFromOtherWritersAreRead) {
  Bytes b = file_start();
  b.record(Opcode::kSchema, Bytes().le<std::uint16_t>(1).str("S").str("omgidl").str("struct S {};"));
  b.record(Opcode::kChannel, Bytes().le<std::uint16_t>(7).le<std::uint16_t>(1).str("t").str("cdr").le<std::uint32_t>(0));
  for (const std::uint64_t log_time : {30u, 10u, 20u}) {
    b.record(Opcode::kMessage, Bytes()
                                   .le<std::uint16_t>(7)
                                   .le<std::uint32_t>(static_cast<std::uint32_t>(log_time))
                                   .le<std::uint64_t>(log_time)
                                   .le<std::uint64_t>(log_time + 1)
                                   .raw({static_cast<std::uint8_t>(log_time)}));
  }
  TempFile file("unchunked.mcap");
  testing::write_bytes(file.path(), file_end(b).data);

  Reader reader(file.path());
  EXPECT_TRUE(reader.warnings().empty()) << reader.warnings().front();
  EXPECT_EQ(reader.channels().at(7).topic, "t");
  EXPECT_EQ(reader.statistics().message_count, 3u);
  std::vector<std::uint64_t> times;
  reader.read_messages([&](const Message& m) { times.push_back(m.log_time); return true; }, MessageOrder::kFile);
  EXPECT_EQ(times, (std::vector<std::uint64_t>{30, 10, 20}));
  times.clear();
  reader.read_messages([&](const Message& m) { times.push_back(m.log_time); return m.log_time < 20; }, MessageOrder::kLogTime);
  EXPECT_EQ(times, (std::vector<std::uint64_t>{10, 20}));  // the visitor stopped at 20
}

TEST(DamagedFile, ACompressedChunkIsSkippedWithAWarningNamingTheCompression) {
  Bytes chunk;
  chunk.le<std::uint64_t>(1).le<std::uint64_t>(2).le<std::uint64_t>(100).le<std::uint32_t>(0).str("zstd");
  chunk.le<std::uint64_t>(5).raw({1, 2, 3, 4, 5});
  Bytes b = file_start();
  b.record(Opcode::kChunk, chunk);
  TempFile file("compressed.mcap");
  testing::write_bytes(file.path(), file_end(b).data);

  Reader reader(file.path());
  EXPECT_TRUE(contains(reader.warnings(), "compression 'zstd'"));
  EXPECT_EQ(read_all(reader).size(), 0u);
}

}  // namespace
}  // namespace groove::mcap
