#pragma once
// A decoded message as a tree of named fields (what `echo` prints), and its YAML and JSON forms.
// Floating-point values print in the shortest form that reads back to the same double, so a
// printed sample loses nothing.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace groove::mcap {

struct Value {
  enum class Kind { kBool, kInt, kUint, kFloat, kString, kEnum, kStruct, kList };
  // Declared, so that clang does not evaluate the implicit one while std::pair<std::string, Value>
  // below is still incomplete (libstdc++'s pair then fails a completeness static_assert).
  Value() = default;
  Kind kind = Kind::kStruct;
  bool boolean = false;
  std::int64_t integer = 0;    // kInt, and the numeric value of kEnum
  std::uint64_t unsigned_integer = 0;
  double real = 0.0;
  std::string text;            // kString, and the enumerator name of kEnum ("" when undefined)
  std::vector<std::pair<std::string, Value>> fields;  // kStruct, in declaration order
  std::vector<Value> items;                           // kList
};

// The sub-value at `path`: member names separated by '.', list elements by [index], e.g.
// "header.stamp_ns", "joint_position[3]", "desired_force[0].x". "" is the root. nullopt when absent.
std::optional<const Value*> find_field(const Value& root, std::string_view path);

// Block-style YAML document (no leading "---"), one line per scalar, ending with a newline.
std::string to_yaml(const Value& value);
// Compact JSON on one line (no newline); non-finite floats become null.
std::string to_json(const Value& value);

}  // namespace groove::mcap
