// Writer and Reader against each other, plus checks of the file layout the spec prescribes
// (magic at both ends, footer, summary offset groups) read byte by byte without the Reader.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "groove/testing/allocation_counter.hpp"
#include "test_files.hpp"

namespace groove::mcap {
namespace {

using testing::make_recording;
using testing::read_all;
using testing::StoredMessage;
using testing::TempFile;

std::uint64_t le64(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < 8; ++i) value |= static_cast<std::uint64_t>(bytes[at + i]) << (8 * i);
  return value;
}

TEST(WriterReader, RoundTripKeepsEveryMessageSchemaAndChannel) {
  TempFile file("round_trip.mcap");
  const auto recording = make_recording(file.path(), 300, 2000);

  Reader reader(file.path());
  EXPECT_TRUE(reader.summary_used());
  EXPECT_TRUE(reader.warnings().empty());
  EXPECT_EQ(reader.header().library, "test");
  ASSERT_EQ(reader.schemas().size(), 1u);
  EXPECT_EQ(reader.schemas().at(1).name, "test::A");
  EXPECT_EQ(reader.schemas().at(1).encoding, "omgidl");
  EXPECT_EQ(reader.schemas().at(1).data, recording.schema_text);
  ASSERT_EQ(reader.channels().size(), 2u);
  EXPECT_EQ(reader.channels().at(1).topic, "topic/a");
  EXPECT_EQ(reader.channels().at(1).message_encoding, "cdr");
  EXPECT_EQ(reader.channels().at(1).metadata.at("qos"), "reliable");
  EXPECT_EQ(reader.channels().at(2).topic, "topic/b");

  const Statistics& s = reader.statistics();
  EXPECT_EQ(s.message_count, 300u);
  EXPECT_EQ(s.channel_message_counts.at(1), 200u);
  EXPECT_EQ(s.channel_message_counts.at(2), 100u);
  EXPECT_EQ(s.message_start_time, 1'000'000u);
  EXPECT_EQ(s.message_end_time, 1'000'000u + 10 * 299);
  EXPECT_GT(s.chunk_count, 5u);
  EXPECT_EQ(s.chunk_count, reader.chunk_indexes().size());

  EXPECT_EQ(read_all(reader, MessageOrder::kFile), recording.messages);
  EXPECT_EQ(read_all(reader, MessageOrder::kLogTime), recording.messages);
}

TEST(WriterReader, LogTimeOrderMergesOverlappingChunksAndKeepsFileOrderOnTies) {
  TempFile file("log_time.mcap");
  std::vector<StoredMessage> messages;
  {
    Writer writer(file.path(), {"", "test", 300});
    const auto channel = writer.add_channel(0, "t", "cdr", {});
    for (std::uint32_t i = 0; i < 400; ++i) {
      // Log times jump back and forth across chunk boundaries, with many duplicates.
      messages.push_back({channel, i, (i * 7919u) % 97u, i, {static_cast<std::uint8_t>(i), 1, 2, 3}});
    }
    testing::write_all(writer, messages);
    writer.close();
  }
  std::vector<StoredMessage> expected = messages;
  std::stable_sort(expected.begin(), expected.end(),
                   [](const StoredMessage& a, const StoredMessage& b) { return a.log_time < b.log_time; });
  Reader reader(file.path());
  EXPECT_GT(reader.chunk_indexes().size(), 10u);
  EXPECT_EQ(read_all(reader, MessageOrder::kLogTime), expected);
  EXPECT_EQ(read_all(reader, MessageOrder::kFile), messages);
}

TEST(WriterReader, AKilledWriterLeavesEveryFlushedChunkReadable) {
  TempFile file("killed.mcap");
  TempFile snapshot("killed_snapshot.mcap");
  std::vector<StoredMessage> flushed;
  Writer writer(file.path(), {"", "test", 1u << 20});
  const auto channel = writer.add_channel(0, "t", "cdr", {});
  for (std::uint32_t i = 0; i < 10; ++i) flushed.push_back({channel, i, 100 + i, 100 + i, {1, 2, 3}});
  testing::write_all(writer, flushed);
  writer.flush();
  testing::write_all(writer, {{channel, 10, 200, 200, {9}}});  // still in memory when "killed"

  // What a SIGKILL leaves: the bytes on disk now.
  testing::write_bytes(snapshot.path(), testing::file_bytes(file.path()));
  Reader reader(snapshot.path());
  EXPECT_FALSE(reader.summary_used());
  ASSERT_FALSE(reader.warnings().empty());
  EXPECT_NE(reader.warnings().front().find("truncated"), std::string::npos) << reader.warnings().front();
  EXPECT_EQ(reader.channels().size(), 1u);
  EXPECT_EQ(reader.statistics().message_count, 10u);
  EXPECT_EQ(read_all(reader), flushed);

  writer.close();
  Reader complete(file.path());
  EXPECT_TRUE(complete.warnings().empty());
  EXPECT_EQ(complete.statistics().message_count, 11u);
}

TEST(WriterReader, FileLayoutFollowsTheSpec) {
  TempFile file("layout.mcap");
  make_recording(file.path(), 50, 500);
  const auto bytes = testing::file_bytes(file.path());
  ASSERT_GT(bytes.size(), 16u + 29u);
  EXPECT_EQ(std::memcmp(bytes.data(), kMagic.data(), 8), 0);
  EXPECT_EQ(std::memcmp(bytes.data() + bytes.size() - 8, kMagic.data(), 8), 0);
  EXPECT_EQ(bytes[8], static_cast<std::uint8_t>(Opcode::kHeader));

  const std::size_t footer = bytes.size() - 8 - 29;
  ASSERT_EQ(bytes[footer], static_cast<std::uint8_t>(Opcode::kFooter));
  EXPECT_EQ(le64(bytes, footer + 1), 20u);
  const std::uint64_t summary_start = le64(bytes, footer + 9);
  const std::uint64_t summary_offset_start = le64(bytes, footer + 17);
  ASSERT_LT(summary_start, summary_offset_start);
  // The record just before the summary is Data End (opcode, length 4, CRC).
  EXPECT_EQ(bytes[summary_start - 13], static_cast<std::uint8_t>(Opcode::kDataEnd));

  // Each Summary Offset record names a group whose first record has that opcode.
  std::vector<std::uint8_t> groups;
  for (std::size_t at = summary_offset_start; at < footer; at += 9 + le64(bytes, at + 1)) {
    ASSERT_EQ(bytes[at], static_cast<std::uint8_t>(Opcode::kSummaryOffset));
    const std::uint8_t opcode = bytes[at + 9];
    const std::uint64_t group_start = le64(bytes, at + 10);
    const std::uint64_t group_length = le64(bytes, at + 18);
    EXPECT_EQ(bytes[group_start], opcode);
    EXPECT_LE(group_start + group_length, summary_offset_start);
    groups.push_back(opcode);
  }
  EXPECT_EQ(groups, (std::vector<std::uint8_t>{0x03, 0x04, 0x0B, 0x08}));

  // Every chunk index points at a Chunk, and its message index offsets at Message Index records.
  Reader reader(file.path());
  for (const auto& chunk : reader.chunk_indexes()) {
    EXPECT_EQ(bytes[chunk.chunk_start_offset], static_cast<std::uint8_t>(Opcode::kChunk));
    for (const auto& [channel, offset] : chunk.message_index_offsets) {
      EXPECT_EQ(bytes[offset], static_cast<std::uint8_t>(Opcode::kMessageIndex));
      EXPECT_EQ(bytes[offset + 9] | bytes[offset + 10] << 8, channel);
    }
  }
}

TEST(WriterReader, AnEmptyRecordingIsValid) {
  TempFile file("empty.mcap");
  Writer(file.path()).close();
  Reader reader(file.path());
  EXPECT_TRUE(reader.warnings().empty());
  EXPECT_EQ(reader.statistics().message_count, 0u);
  EXPECT_EQ(read_all(reader).size(), 0u);
}

TEST(Writer, WriteDoesNotAllocateOnceItsBuffersHaveGrown) {
  TempFile file("allocation.mcap");
  Writer writer(file.path(), {"", "test", 64 * 1024});
  const auto a = writer.add_channel(0, "a", "cdr", {});
  const auto b = writer.add_channel(0, "b", "cdr", {});
  std::vector<std::uint8_t> payload(500, 7);
  std::uint32_t sequence = 0;
  for (int i = 0; i < 400; ++i) writer.write({i % 2 == 0 ? a : b, sequence++, 10u * sequence, 0, payload});
  writer.flush();
  std::size_t allocations = 0;
  {
    groove::testing::AllocationCounter counter;
    for (int i = 0; i < 100; ++i) writer.write({i % 2 == 0 ? a : b, sequence++, 10u * sequence, 0, payload});
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0u);
  writer.close();
}

TEST(Writer, RejectsUnknownChannelsAndSchemas) {
  TempFile file("reject.mcap");
  Writer writer(file.path());
  EXPECT_THROW(writer.add_channel(3, "t", "cdr", {}), std::invalid_argument);
  EXPECT_THROW(writer.write({1, 0, 0, 0, {}}), std::invalid_argument);
}

TEST(Writer, ReportsAFileItCannotCreate) {
  try {
    Writer writer("/nonexistent-folder/x.mcap");
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent-folder/x.mcap"), std::string::npos);
  }
}

}  // namespace
}  // namespace groove::mcap
