#pragma once
// CRC-32 as MCAP uses it (the zlib / IEEE 802.3 polynomial 0xEDB88320, reflected, initial value
// and final XOR 0xFFFFFFFF): crc32("123456789") == 0xCBF43926.

#include <cstdint>
#include <span>

namespace groove::mcap {

// Incremental form, for CRCs over data written in pieces (the data section, the summary).
class Crc32 {
 public:
  void update(std::span<const std::uint8_t> bytes);
  std::uint32_t value() const { return ~state_; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

std::uint32_t crc32(std::span<const std::uint8_t> bytes);

}  // namespace groove::mcap
