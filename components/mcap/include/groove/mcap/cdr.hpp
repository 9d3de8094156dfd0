#pragma once
// Decoding of MCAP's `cdr` message encoding: an RTPS serialized payload (4-byte encapsulation
// header, then the body) in plain CDR (XCDR1, little or big endian, final structs), as Fast DDS 2.x
// writes it. The decoder is driven by a type description, so it needs no generated code: the
// tools build the description from the TypeObjects fastddsgen generates, and the same
// description could come from any other schema source.
//
// CDR rules used: primitives are aligned to their size (8 for 64-bit types) counted from the
// start of the body; strings are a uint32 length including the terminating NUL, then the bytes;
// enums are uint32; arrays are their elements back to back; sequences a uint32 count, then
// the elements.

#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "groove/mcap/value.hpp"

namespace groove::mcap {

class CdrError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class CdrKind {
  kBool, kChar, kOctet, kInt16, kUint16, kInt32, kUint32, kInt64, kUint64, kFloat32, kFloat64,
  kString, kEnum, kStruct, kArray, kSequence,
};

struct CdrType;

struct CdrField {
  std::string name;
  std::shared_ptr<const CdrType> type;
};

struct CdrType {
  CdrKind kind = CdrKind::kStruct;
  std::string name;                      // kStruct / kEnum: the type's name
  std::vector<CdrField> fields;          // kStruct, in declaration order
  std::vector<std::pair<std::uint32_t, std::string>> enumerators;  // kEnum: value, name
  std::shared_ptr<const CdrType> element;  // kArray / kSequence
  std::vector<std::uint32_t> dimensions;   // kArray, outermost first
  std::uint32_t bound = 0;                 // kString / kSequence: maximum length (0 = unbounded)
};

// Decodes a whole payload. Throws CdrError naming the field and byte offset when the payload is
// too short, its encapsulation is not plain CDR, or a string is not NUL-terminated.
Value decode_cdr(const CdrType& type, std::span<const std::uint8_t> payload);

// Whether `path` (as for find_field) names a field of `type`; the error lists the fields there are.
// Returns "" when it does.
std::string check_field_path(const CdrType& type, std::string_view path);

}  // namespace groove::mcap
