#include "groove/config/yaml_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace groove::config {

void raise_config_error(const std::string& message) { throw ConfigError(message); }

bool Interval::contains(double value) const {
  return (min_open ? value > min : value >= min) && (max_open ? value < max : value <= max);
}

std::string Interval::text() const {
  std::ostringstream out;
  out << (min_open ? "(" : "[") << min << ", " << max << (max_open ? ")" : "]");
  return out.str();
}

std::string value_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

std::string read_text_file(const std::string& path, std::string_view what, Raise raise) {
  std::ifstream file(path);
  if (!file) {
    raise(path + ": cannot open " + std::string(what) + ": " + std::strerror(errno));
    std::abort();  // a Raise returned
  }
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

YAML::Node parse_yaml(std::string_view text, std::string_view source, Raise raise) {
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::ParserException& error) {
    raise(std::string(source) + ":" + std::to_string(error.mark.line + 1) + ":" + std::to_string(error.mark.column + 1) +
          ": YAML syntax error: " + error.msg);
  }
  std::abort();  // a Raise returned
}

YamlReader::YamlReader(std::string source, Raise raise, Lines lines)
    : source_(std::move(source)), raise_(raise), lines_(lines) {}

namespace {

// "SOURCE[:LINE][: key 'KEY']: WHY" (line 0: unknown).
std::string message(const std::string& source, int line, const std::string& key, const std::string& why) {
  std::ostringstream out;
  out << source;
  if (line > 0) out << ':' << line;
  if (!key.empty()) out << ": key '" << key << '\'';
  out << ": " << why;
  return out.str();
}

}  // namespace

void YamlReader::fail(const std::string& key, const std::string& why) const {
  raise_(message(source_, 0, key, why));
  std::abort();  // a Raise returned
}

void YamlReader::fail(const YAML::Node& at, const std::string& key, const std::string& why) const {
  const bool known = lines_ == Lines::kFromNodes && at.IsDefined() && at.Mark().line >= 0;
  raise_(message(source_, known ? at.Mark().line + 1 : 0, key, why));
  std::abort();  // a Raise returned
}

std::string YamlReader::child(const std::string& key, std::string_view name) {
  return key.empty() ? std::string(name) : key + "." + std::string(name);
}

std::string YamlReader::item(const std::string& key, std::size_t index) {
  return key + "[" + std::to_string(index) + "]";
}

void YamlReader::require_map(const YAML::Node& node, const std::string& key) const {
  if (!node.IsMap()) fail(node, key, "value '" + value_text(node) + "' is not a map");
}

void YamlReader::only_keys(const YAML::Node& map, const std::string& key,
                           std::initializer_list<std::string_view> allowed) const {
  require_map(map, key);
  for (const auto& entry : map) {
    // A key that is not a string (`? [a, b]`) is unknown too, named by its YAML text.
    const std::string name = value_text(entry.first);
    bool known = false;
    for (std::string_view a : allowed) known = known || name == a;
    if (!known) fail(entry.first, child(key, name), "unknown key");
  }
}

YAML::Node YamlReader::required(const YAML::Node& map, const std::string& key, std::string_view name) const {
  const YAML::Node node = map[std::string(name)];
  if (!node.IsDefined()) fail(map, child(key, name), "missing (required)");
  return node;
}

double YamlReader::number(const YAML::Node& node, const std::string& key, const Interval& range) const {
  if (!node.IsScalar()) fail(node, key, "value '" + value_text(node) + "' is not a finite number");
  const std::string& text = node.Scalar();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) {
    fail(node, key, "value '" + text + "' is not a finite number");
  }
  if (!range.contains(value)) fail(node, key, "value " + text + " is outside " + range.text());
  return value;
}

double YamlReader::number_or(const YAML::Node& map, const std::string& key, std::string_view name, double fallback,
                             const Interval& range) const {
  const YAML::Node node = map[std::string(name)];
  return node.IsDefined() ? number(node, child(key, name), range) : fallback;
}

std::int64_t YamlReader::integer(const YAML::Node& node, const std::string& key, std::int64_t min,
                                 std::int64_t max) const {
  std::ostringstream range_text;
  range_text << '[' << min << ", " << max << ']';
  const std::string range = range_text.str();
  if (!node.IsScalar()) fail(node, key, "value '" + value_text(node) + "' is not an integer in " + range);
  const std::string& text = node.Scalar();
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
    fail(node, key, "value '" + text + "' is not an integer in " + range);
  }
  if (value < min || value > max) fail(node, key, "value " + text + " is outside " + range);
  return value;
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& key) const {
  const std::string text = value_text(node);
  if (text == "true") return true;
  if (text != "false") fail(node, key, "value '" + text + "' is not a boolean (true or false)");
  return false;
}

std::string YamlReader::string(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) fail(node, key, "value '" + value_text(node) + "' is not a string");
  return node.Scalar();
}

std::string YamlReader::non_empty_string(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar() || node.Scalar().empty()) {
    fail(node, key, "value '" + value_text(node) + "' is not a non-empty string");
  }
  return node.Scalar();
}

std::vector<std::string> YamlReader::strings(const YAML::Node& node, const std::string& key) const {
  if (!node.IsSequence()) fail(node, key, "value '" + value_text(node) + "' is not a list");
  std::vector<std::string> values;
  for (std::size_t i = 0; i < node.size(); ++i) values.push_back(string(node[i], item(key, i)));
  return values;
}

std::vector<double> YamlReader::numbers(const YAML::Node& node, const std::string& key, std::size_t size,
                                        const Interval& range) const {
  if (!node.IsSequence() || node.size() != size) {
    fail(node, key, "value '" + value_text(node) + "' is not a list of " + std::to_string(size) + " numbers");
  }
  std::vector<double> values;
  values.reserve(size);
  for (std::size_t i = 0; i < size; ++i) values.push_back(number(node[i], item(key, i), range));
  return values;
}

Eigen::Vector3d YamlReader::vector3(const YAML::Node& node, const std::string& key, const Interval& range) const {
  const std::vector<double> v = numbers(node, key, 3, range);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

}  // namespace groove::config
