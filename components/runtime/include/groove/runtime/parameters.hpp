#pragma once
// Parameter files (YAML) for every groove process. Keys are dotted paths ("controller.kp_com").
// Every read is validated; a bad file throws ParameterError with one line naming the file, the key
// and the offending value, which the process prints before exiting non-zero. After a component
// has read its configuration, require_all_used() rejects keys nobody read (typos), and describe()
// lists every value read, for the start-up log.

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

namespace groove::runtime {

class ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Inclusive bounds of a numeric parameter.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

class Parameters {
 public:
  // Reads and parses a file; throws ParameterError on a missing file or a YAML syntax error.
  static Parameters load(const std::string& path);
  // Parses text; `source` names it in errors (e.g. "<override>").
  static Parameters parse(std::string_view yaml_text, std::string source);

  // Applies "dotted.key=value" on top of the file. The key must already exist (unknown keys are
  // errors); the value is parsed as YAML, so numbers, booleans and [lists] work.
  void apply_override(std::string_view assignment);

  bool has(std::string_view key) const;

  double get_double(std::string_view key, Range range = {}) const;
  double get_double(std::string_view key, double fallback, Range range) const;
  std::int64_t get_int(std::string_view key, std::int64_t min, std::int64_t max) const;
  std::int64_t get_int(std::string_view key, std::int64_t fallback, std::int64_t min,
                       std::int64_t max) const;
  bool get_bool(std::string_view key) const;
  bool get_bool(std::string_view key, bool fallback) const;
  std::string get_string(std::string_view key) const;
  std::string get_string(std::string_view key, std::string fallback) const;
  // One of `allowed`; the error lists them.
  std::string get_choice(std::string_view key, const std::vector<std::string>& allowed) const;
  Eigen::Vector3d get_vector3(std::string_view key, Range range = {}) const;
  std::vector<double> get_doubles(std::string_view key, std::size_t size, Range range = {}) const;
  // A path; a relative one is taken relative to the parameter file's folder. The file must exist.
  std::string get_existing_path(std::string_view key) const;

  // Throws ParameterError naming the first key that is in the file but was never read.
  void require_all_used() const;
  // "key = value" lines for every value read so far, in key order.
  std::string describe() const;
  const std::string& source() const { return source_; }

 private:
  Parameters(YAML::Node root, std::string source);
  std::optional<YAML::Node> find(std::string_view key) const;
  YAML::Node require(std::string_view key) const;       // throws when absent
  double to_double(std::string_view key, const YAML::Node& node, Range range) const;
  [[noreturn]] void fail(std::string_view key, const std::string& problem) const;
  void mark_used(std::string_view key, const YAML::Node& node) const;

  YAML::Node root_;
  std::string source_;
  mutable std::map<std::string, std::string, std::less<>> used_;  // key -> value as read
};

}  // namespace groove::runtime
