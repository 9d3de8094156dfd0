#include "groove/mcap/crc32.hpp"

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

namespace groove::mcap {
namespace {

std::span<const std::uint8_t> bytes(std::string_view text) {
  return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

TEST(Crc32, MatchesTheStandardCheckValues) {
  // The CRC-32/ISO-HDLC catalogue check value, and two values zlib's crc32() gives.
  EXPECT_EQ(crc32(bytes("123456789")), 0xCBF43926u);
  EXPECT_EQ(crc32(bytes("")), 0x00000000u);
  EXPECT_EQ(crc32(bytes("The quick brown fox jumps over the lazy dog")), 0x414FA339u);
}

TEST(Crc32, IncrementalUpdatesEqualOneShot) {
  std::vector<std::uint8_t> data(1000);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * 131 + 7);
  const std::uint32_t whole = crc32(data);
  for (std::size_t split : {0u, 1u, 3u, 4u, 5u, 499u, 999u, 1000u}) {
    Crc32 crc;
    crc.update(std::span(data).first(split));
    crc.update(std::span(data).subspan(split));
    EXPECT_EQ(crc.value(), whole) << "split at " << split;
  }
}

}  // namespace
}  // namespace groove::mcap
