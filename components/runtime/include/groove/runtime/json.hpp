#pragma once
// A JSON string literal for any text: quotes, backslashes and control characters escaped, for
// the tools that print or write JSON by hand (groove-model, groove-report).

#include <cstdio>
#include <string>
#include <string_view>

namespace groove::runtime {

inline std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace groove::runtime
