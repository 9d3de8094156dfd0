#pragma once
// The checked YAML reads of the launch and sweep files: every failure is one LaunchError line
// "FILE: key 'KEY': PROBLEM" naming the file, the dotted key and the offending value.

#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "groove/launch/launch_description.hpp"

namespace groove::launch::detail {

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw LaunchError(source_ + ": key '" + key + "': " + problem);
  }

  // A node as it would be written in flow style ("[1, 2]", "{a: 1}"), for error messages.
  static std::string text(const YAML::Node& node) {
    if (node.IsScalar()) return node.Scalar();
    YAML::Emitter out;
    out << YAML::Flow << node;
    return out.c_str();
  }

  std::string string(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Scalar().empty()) fail(key, "value '" + text(node) + "' is not a non-empty string");
    return node.Scalar();
  }

  bool boolean(const YAML::Node& node, const std::string& key) const {
    const std::string value = node.IsScalar() ? node.Scalar() : text(node);
    if (value == "true") return true;
    if (value == "false") return false;
    fail(key, "value '" + value + "' is not a boolean (true or false)");
  }

  double positive(const YAML::Node& node, const std::string& key) const {
    const std::string value = node.IsScalar() ? node.Scalar() : text(node);
    char* end = nullptr;
    const double number = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !(number > 0.0) || number > 1e6) {
      fail(key, "value '" + value + "' is not a positive number of seconds");
    }
    return number;
  }

  long integer(const YAML::Node& node, const std::string& key, long min, long max) const {
    const std::string value = node.IsScalar() ? node.Scalar() : text(node);
    char* end = nullptr;
    const long number = std::strtol(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || number < min || number > max) {
      fail(key, "value '" + value + "' is not an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    }
    return number;
  }

  std::vector<std::string> strings(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence()) fail(key, "value '" + text(node) + "' is not a list");
    std::vector<std::string> values;
    for (std::size_t i = 0; i < node.size(); ++i) {
      if (!node[i].IsScalar()) fail(key + "[" + std::to_string(i) + "]", "value '" + text(node[i]) + "' is not a string");
      values.push_back(node[i].Scalar());
    }
    return values;
  }

  void only_keys(const YAML::Node& node, const std::string& key, const std::set<std::string>& allowed) const {
    if (!node.IsMap()) fail(key, "value '" + text(node) + "' is not a map");
    for (const auto& entry : node) {
      const std::string name = text(entry.first);  // a key that is not a string is unknown too
      if (allowed.count(name) == 0) fail(key.empty() ? name : key + "." + name, "unknown key");
    }
  }

 private:
  std::string source_;
};

// Parses YAML text; a syntax error becomes "FILE:LINE:COLUMN: YAML syntax error: ...".
YAML::Node load_yaml(const std::string& yaml_text, const std::string& source);

// `path` relative to `directory` unless absolute, normalised.
std::string resolve_path(const std::string& directory, const std::string& path);

// fs::exists without its exception (a path the system cannot even check does not exist).
bool file_exists(const std::string& path);

// A process, host or sweep name: [a-z0-9_-]+.
bool valid_name(const std::string& name);

// The text of a file; throws LaunchError "PATH: cannot open WHAT" when it cannot be read.
std::string read_text_file(const std::string& path, const std::string& what);

}  // namespace groove::launch::detail
