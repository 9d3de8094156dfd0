// Fuzzes the parameter loader (runtime::Parameters) the way a process uses its file: parse, read
// every leaf with one of the typed getters, apply an override, then require_all_used() and
// describe(). The only exception a bad file may raise is ParameterError; anything else escaping
// (or any sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "groove/runtime/parameters.hpp"

namespace {

using groove::runtime::ParameterError;
using groove::runtime::Parameters;
using groove::runtime::Range;

// Dotted keys of the scalar and list leaves, as a parameter file names them. The walk goes only
// through string keys; what it skips is left for require_all_used() to reject.
void collect_keys(const YAML::Node& node, const std::string& prefix, int depth, std::vector<std::string>& out) {
  if (depth > 16) return;
  if (node.IsMap()) {
    for (const auto& entry : node) {
      if (!entry.first.IsScalar()) continue;
      const std::string name = entry.first.Scalar();
      collect_keys(entry.second, prefix.empty() ? name : prefix + "." + name, depth + 1, out);
    }
  } else if (!prefix.empty()) {
    out.push_back(prefix);
  }
}

template <class Read>
void expect_only_parameter_errors(Read read) {
  try {
    read();
  } catch (const ParameterError&) {
  }
}

void read_leaf(const Parameters& parameters, const std::string& key, std::size_t which) {
  const Range unit{0.0, 1.0};
  switch (which % 8) {
    case 0: expect_only_parameter_errors([&] { parameters.get_double(key); }); break;
    case 1: expect_only_parameter_errors([&] { parameters.get_double(key, 0.5, unit); }); break;
    case 2: expect_only_parameter_errors([&] { parameters.get_int(key, -1000, 1000); }); break;
    case 3: expect_only_parameter_errors([&] { parameters.get_bool(key); }); break;
    case 4: expect_only_parameter_errors([&] { parameters.get_string(key); }); break;
    case 5: expect_only_parameter_errors([&] { parameters.get_choice(key, {"sim", "hyq"}); }); break;
    case 6: expect_only_parameter_errors([&] { parameters.get_vector3(key); }); break;
    default: expect_only_parameter_errors([&] { parameters.get_doubles(key, 12, unit); }); break;
  }
  // A value already read is read again as a string, as a second component sharing a file would.
  expect_only_parameter_errors([&] { parameters.get_string(key, "fallback"); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    Parameters parameters = Parameters::parse(text, "<fuzz>");
    std::vector<std::string> keys;
    try {
      collect_keys(YAML::Load(std::string(text)), "", 0, keys);
    } catch (const YAML::Exception&) {  // the harness's own walk; parse() accepted the text
    }
    if (!keys.empty()) {
      // The first leaf gets its own text back as an override, like `--set key=value`.
      expect_only_parameter_errors([&] { parameters.apply_override(keys.front() + "=" + std::string(text.substr(0, 64))); });
    }
    for (std::size_t i = 0; i < keys.size(); ++i) read_leaf(parameters, keys[i], i + size);
    expect_only_parameter_errors([&] { parameters.get_int("no.such.key", 7, 0, 10); });
    parameters.require_all_used();
    (void)parameters.describe();
  } catch (const ParameterError&) {
  }
  return 0;
}
