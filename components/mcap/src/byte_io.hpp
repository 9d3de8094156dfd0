#pragma once
// Little-endian encoding of MCAP's field types (integers, String, Bytes, Map) into a byte vector,
// and a bounds-checked cursor that decodes them from untrusted bytes.

#include <cstdint>
#include <cstring>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "groove/mcap/reader.hpp"

namespace groove::mcap::detail {

inline void put_u8(std::vector<std::uint8_t>& out, std::uint8_t value) { out.push_back(value); }

template <class Int>
void put_le(std::vector<std::uint8_t>& out, Int value) {
  for (std::size_t i = 0; i < sizeof(Int); ++i) {
    out.push_back(static_cast<std::uint8_t>(static_cast<std::uint64_t>(value) >> (8 * i)));
  }
}

inline void put_bytes(std::vector<std::uint8_t>& out, std::span<const std::uint8_t> bytes) {
  out.insert(out.end(), bytes.begin(), bytes.end());
}

inline void put_string(std::vector<std::uint8_t>& out, std::string_view text) {
  put_le<std::uint32_t>(out, static_cast<std::uint32_t>(text.size()));
  out.insert(out.end(), text.begin(), text.end());
}

inline void put_string_map(std::vector<std::uint8_t>& out, const std::map<std::string, std::string>& map) {
  std::uint32_t length = 0;
  for (const auto& [key, value] : map) length += static_cast<std::uint32_t>(8 + key.size() + value.size());
  put_le<std::uint32_t>(out, length);
  for (const auto& [key, value] : map) {
    put_string(out, key);
    put_string(out, value);
  }
}

// Starts a record: opcode and a placeholder length; end_record() fills the length in.
inline std::size_t begin_record(std::vector<std::uint8_t>& out, Opcode opcode) {
  put_u8(out, static_cast<std::uint8_t>(opcode));
  const std::size_t length_at = out.size();
  put_le<std::uint64_t>(out, 0);
  return length_at;
}

inline void end_record(std::vector<std::uint8_t>& out, std::size_t length_at) {
  const std::uint64_t length = out.size() - length_at - 8;
  for (std::size_t i = 0; i < 8; ++i) out[length_at + i] = static_cast<std::uint8_t>(length >> (8 * i));
}

// Decodes fields from `bytes`; every read past the end throws McapError naming `what` and the file
// offset (`base` is the file offset of bytes[0]).
class ByteReader {
 public:
  ByteReader(std::span<const std::uint8_t> bytes, std::uint64_t base, std::string_view what)
      : bytes_(bytes), base_(base), what_(what) {}

  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }

  std::span<const std::uint8_t> bytes(std::uint64_t count) {
    require(count);
    const auto out = bytes_.subspan(position_, static_cast<std::size_t>(count));
    position_ += static_cast<std::size_t>(count);
    return out;
  }
  std::string string() {
    const auto raw = bytes(u32());
    return std::string(raw.begin(), raw.end());
  }
  std::map<std::string, std::string> string_map() {
    ByteReader entries(bytes(u32()), offset(), what_);
    std::map<std::string, std::string> map;
    while (!entries.done()) {
      std::string key = entries.string();
      map[std::move(key)] = entries.string();
    }
    return map;
  }
  template <class Key>
  std::map<Key, std::uint64_t> u64_map() {
    ByteReader entries(bytes(u32()), offset(), what_);
    std::map<Key, std::uint64_t> map;
    while (!entries.done()) {
      const auto key = static_cast<Key>(entries.le(sizeof(Key)));
      map[key] = entries.u64();
    }
    return map;
  }

  bool done() const { return position_ == bytes_.size(); }
  std::size_t remaining() const { return bytes_.size() - position_; }
  std::size_t position() const { return position_; }
  std::uint64_t offset() const { return base_ + position_; }

 private:
  void require(std::uint64_t count) const {
    if (count > remaining()) {
      throw McapError(std::string(what_) + " at byte " + std::to_string(offset()) + ": needs " +
                      std::to_string(count) + " bytes, " + std::to_string(remaining()) + " left");
    }
  }
  std::uint64_t le(std::size_t size) {
    require(size);
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < size; ++i) value |= static_cast<std::uint64_t>(bytes_[position_ + i]) << (8 * i);
    position_ += size;
    return value;
  }

  std::span<const std::uint8_t> bytes_;
  std::uint64_t base_;
  std::string_view what_;
  std::size_t position_ = 0;
};

}  // namespace groove::mcap::detail
