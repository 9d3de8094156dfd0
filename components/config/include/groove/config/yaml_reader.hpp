#pragma once
// The one reader of groove's YAML files: parameter files (runtime::Parameters), launch and sweep
// files, terrains, disturbance schedules and joint maps all parse and check their values here, so
// every bad file is reported in one format:
//
//     FILE[:LINE]: key 'KEY': WHY
//     bad.yaml:2: key 'surfaces[0].mu': value -0.2 is outside [0, inf]
//     t.yaml:1: key 'processes[0].requird': unknown key
//
//   FILE  the source name given to the reader (a path, or a stand-in such as "<fuzz>");
//   LINE  1-based, where the offending node is known and comes from that file (a reader of values
//         that may come from elsewhere, like command-line overrides, leaves it out: Lines::kNone);
//   KEY   the dotted path, list items as [i] ("sweep.axes[0].values[2]"); absent for the document
//         itself ("FILE:1: value '[1, 2]' is not a map");
//   WHY   what is wrong, naming the value as written: "value 'abc' is not a finite number",
//         "value 95 is outside [0, 90)", "unknown key", "missing (required)".
// A syntax error reads "FILE:LINE:COLUMN: YAML syntax error: MESSAGE"; a file that cannot be read
// "PATH: cannot open WHAT: REASON".
//
// Errors are thrown through a Raise function, so that each file family keeps its own exception
// type (runtime::ParameterError, launch::LaunchError; ConfigError by default). yaml-cpp's own
// exceptions never escape a read: they name neither file nor key.

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

namespace groove::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws the error of one file family with `message`; must not return.
using Raise = void (*)(const std::string& message);
[[noreturn]] void raise_config_error(const std::string& message);

// The values a number may take: [min, max] by default, either end open on request. Written
// "[0, 10]", "(0, 90)", "[0, inf]" in errors.
struct Interval {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  bool contains(double value) const;
  std::string text() const;
};

// A node as written: a scalar's text, anything else in flow style ("[1, 2]", "{a: 1}").
std::string value_text(const YAML::Node& node);

// The text of the file at `path`; `what` names it in the error ("terrain file").
std::string read_text_file(const std::string& path, std::string_view what, Raise raise = raise_config_error);
// The document of `text`; `source` names it in a syntax error.
YAML::Node parse_yaml(std::string_view text, std::string_view source, Raise raise = raise_config_error);

// Checked reads of one document. `key` arguments are the dotted path of the node read, for errors.
class YamlReader {
 public:
  enum class Lines { kFromNodes, kNone };

  explicit YamlReader(std::string source, Raise raise = raise_config_error, Lines lines = Lines::kFromNodes);

  const std::string& source() const { return source_; }

  // "SOURCE: key 'KEY': WHY", and the line of `at` when it is known.
  [[noreturn]] void fail(const std::string& key, const std::string& why) const;
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& why) const;

  // The key of `name` under `key` ("a.b"; just "b" under the document's key ""), of item i ("a[i]").
  static std::string child(const std::string& key, std::string_view name);
  static std::string item(const std::string& key, std::size_t index);

  // Structure.
  void require_map(const YAML::Node& node, const std::string& key) const;        // "value '…' is not a map"
  // A map whose keys are all in `allowed` ("unknown key"; a key that is not a string is unknown too).
  void only_keys(const YAML::Node& map, const std::string& key, std::initializer_list<std::string_view> allowed) const;
  // map[name], which must be there ("missing (required)", at the map's line).
  YAML::Node required(const YAML::Node& map, const std::string& key, std::string_view name) const;

  // Values.
  double number(const YAML::Node& node, const std::string& key, const Interval& range = {}) const;  // finite
  // map[name] if it is there, else `fallback`.
  double number_or(const YAML::Node& map, const std::string& key, std::string_view name, double fallback,
                   const Interval& range = {}) const;
  std::int64_t integer(const YAML::Node& node, const std::string& key, std::int64_t min, std::int64_t max) const;
  bool boolean(const YAML::Node& node, const std::string& key) const;               // true or false
  std::string string(const YAML::Node& node, const std::string& key) const;         // any scalar
  std::string non_empty_string(const YAML::Node& node, const std::string& key) const;
  std::vector<std::string> strings(const YAML::Node& node, const std::string& key) const;  // a list of scalars
  std::vector<double> numbers(const YAML::Node& node, const std::string& key, std::size_t size,
                              const Interval& range = {}) const;  // a list of `size` numbers
  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& key, const Interval& range = {}) const;

 private:
  std::string source_;
  Raise raise_;
  Lines lines_;
};

}  // namespace groove::config
