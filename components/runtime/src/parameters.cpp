#include "groove/runtime/parameters.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <system_error>

#include <yaml-cpp/eventhandler.h>

#include "groove/config/yaml_reader.hpp"

namespace groove::runtime {
namespace {

[[noreturn]] void raise_parameter_error(const std::string& message) { throw ParameterError(message); }

// The reader of a parameter file. Without lines: a value may come from an override, not the file.
config::YamlReader reader_of(const std::string& source) {
  return config::YamlReader(source, &raise_parameter_error, config::YamlReader::Lines::kNone);
}

std::vector<std::string> split_key(std::string_view key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= key.size()) {
    const std::size_t dot = key.find('.', start);
    const std::size_t end = dot == std::string_view::npos ? key.size() : dot;
    parts.emplace_back(key.substr(start, end - start));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return parts;
}

// require_all_used() walks every leaf, and an alias of a map is walked once per reference: n
// maps each aliasing the previous one twice make 2^n leaves out of a few lines. So an alias of a
// map is rejected when the text is read (aliases of scalars and lists stay allowed). Finds the
// first one, if any; throws YAML::ParserException on a syntax error, as YAML::Load does.
class MapAliasFinder : public YAML::EventHandler {
 public:
  static std::optional<YAML::Mark> find(const std::string& text) {
    std::istringstream in(text);
    YAML::Parser parser(in);
    MapAliasFinder finder;
    parser.HandleNextDocument(finder);
    return finder.found_;
  }

  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    if (anchor != YAML::NullAnchor) map_anchors_.push_back(anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (!found_ && std::find(map_anchors_.begin(), map_anchors_.end(), anchor) != map_anchors_.end()) found_ = mark;
  }
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapEnd() override {}

 private:
  std::vector<YAML::anchor_t> map_anchors_;
  std::optional<YAML::Mark> found_;
};

void collect_leaves(const YAML::Node& node, const std::string& prefix, std::vector<std::string>& out) {
  if (node.IsMap()) {
    for (const auto& entry : node) {
      // A key that is not a string (`? [a, b]`) keeps its YAML text, so that require_all_used()
      // reports it as an unknown key instead of letting yaml-cpp's conversion error escape.
      const std::string name = config::value_text(entry.first);
      collect_leaves(entry.second, prefix.empty() ? name : prefix + "." + name, out);
    }
  } else {
    out.push_back(prefix);
  }
}

}  // namespace

Parameters::Parameters(YAML::Node root, std::string source) : root_(std::move(root)), source_(std::move(source)) {}

Parameters Parameters::load(const std::string& path) {
  return parse(config::read_text_file(path, "parameter file", &raise_parameter_error), path);
}

Parameters Parameters::parse(std::string_view yaml_text, std::string source) {
  YAML::Node root = config::parse_yaml(yaml_text, source, &raise_parameter_error);
  // The text parsed: the event parser that finds map aliases meets no syntax error.
  const std::optional<YAML::Mark> map_alias = MapAliasFinder::find(std::string(yaml_text));
  if (map_alias) {
    throw ParameterError(source + ":" + std::to_string(map_alias->line + 1) + ":" +
                         std::to_string(map_alias->column + 1) + ": an alias of a map is not supported");
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw ParameterError(source + ": the top level must be a map of keys");
  return Parameters(root, std::move(source));
}

void Parameters::apply_override(std::string_view assignment) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string_view::npos || equals == 0) {
    throw ParameterError("override '" + std::string(assignment) + "': expected key=value");
  }
  const std::string_view key = assignment.substr(0, equals);
  const std::string value_text(assignment.substr(equals + 1));
  if (!find(key)) {
    throw ParameterError(source_ + ": override of unknown key '" + std::string(key) + "'");
  }
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
    if (MapAliasFinder::find(value_text)) {
      throw ParameterError("override '" + std::string(assignment) + "': an alias of a map is not supported");
    }
  } catch (const YAML::ParserException& error) {
    throw ParameterError("override '" + std::string(assignment) + "': value is not valid YAML: " + error.msg);
  }
  const auto parts = split_key(key);
  YAML::Node node = root_;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) node.reset(node[parts[i]]);
  node[parts.back()] = value;
}

std::optional<YAML::Node> Parameters::find(std::string_view key) const {
  YAML::Node current = root_;
  for (const auto& part : split_key(key)) {
    if (!current.IsMap()) return std::nullopt;
    const YAML::Node child = static_cast<const YAML::Node&>(current)[part];
    if (!child.IsDefined()) return std::nullopt;
    current.reset(child);
  }
  return current;
}

bool Parameters::has(std::string_view key) const { return find(key).has_value(); }

YAML::Node Parameters::require(std::string_view key) const {
  std::optional<YAML::Node> node = find(key);
  if (!node) fail(key, "missing (required)");
  return *node;
}

void Parameters::fail(std::string_view key, const std::string& problem) const {
  reader_of(source_).fail(std::string(key), problem);
}

void Parameters::mark_used(std::string_view key, const YAML::Node& node) const {
  used_.insert_or_assign(std::string(key), config::value_text(node));
}

double Parameters::to_double(std::string_view key, const YAML::Node& node, Range range) const {
  return reader_of(source_).number(node, std::string(key), {range.min, range.max});
}

double Parameters::get_double(std::string_view key, Range range) const {
  const YAML::Node node = require(key);
  const double value = to_double(key, node, range);
  mark_used(key, node);
  return value;
}

double Parameters::get_double(std::string_view key, double fallback, Range range) const {
  if (!has(key)) {
    used_.insert_or_assign(std::string(key), std::to_string(fallback) + " (default)");
    return fallback;
  }
  return get_double(key, range);
}

std::int64_t Parameters::get_int(std::string_view key, std::int64_t min, std::int64_t max) const {
  const YAML::Node node = require(key);
  const std::int64_t value = reader_of(source_).integer(node, std::string(key), min, max);
  mark_used(key, node);
  return value;
}

std::int64_t Parameters::get_int(std::string_view key, std::int64_t fallback, std::int64_t min,
                                 std::int64_t max) const {
  if (!has(key)) {
    used_.insert_or_assign(std::string(key), std::to_string(fallback) + " (default)");
    return fallback;
  }
  return get_int(key, min, max);
}

bool Parameters::get_bool(std::string_view key) const {
  const YAML::Node node = require(key);
  const bool value = reader_of(source_).boolean(node, std::string(key));
  mark_used(key, node);
  return value;
}

bool Parameters::get_bool(std::string_view key, bool fallback) const {
  if (!has(key)) {
    used_.insert_or_assign(std::string(key), std::string(fallback ? "true" : "false") + " (default)");
    return fallback;
  }
  return get_bool(key);
}

std::string Parameters::get_string(std::string_view key) const {
  const YAML::Node node = require(key);
  std::string value = reader_of(source_).string(node, std::string(key));
  mark_used(key, node);
  return value;
}

std::string Parameters::get_string(std::string_view key, std::string fallback) const {
  if (!has(key)) {
    used_.insert_or_assign(std::string(key), fallback + " (default)");
    return fallback;
  }
  return get_string(key);
}

std::string Parameters::get_choice(std::string_view key, const std::vector<std::string>& allowed) const {
  const std::string value = get_string(key);
  for (const auto& choice : allowed) {
    if (value == choice) return value;
  }
  std::string list;
  for (const auto& choice : allowed) list += (list.empty() ? "" : ", ") + choice;
  fail(key, "value '" + value + "' is not one of: " + list);
}

Eigen::Vector3d Parameters::get_vector3(std::string_view key, Range range) const {
  const auto values = get_doubles(key, 3, range);
  return Eigen::Vector3d(values[0], values[1], values[2]);
}

std::vector<double> Parameters::get_doubles(std::string_view key, std::size_t size, Range range) const {
  const YAML::Node node = require(key);
  std::vector<double> values = reader_of(source_).numbers(node, std::string(key), size, {range.min, range.max});
  mark_used(key, node);
  return values;
}

std::string Parameters::get_existing_path(std::string_view key) const {
  const std::string value = get_string(key);
  std::filesystem::path path(value);
  if (path.is_relative()) path = std::filesystem::path(source_).parent_path() / path;
  path = path.lexically_normal();
  std::error_code error;  // a path too long to check is one that does not exist, not an exception
  if (!std::filesystem::exists(path, error)) fail(key, "file '" + path.string() + "' does not exist");
  return path.string();
}

void Parameters::require_all_used() const {
  std::vector<std::string> leaves;
  collect_leaves(root_, "", leaves);
  for (const auto& leaf : leaves) {
    if (used_.count(leaf) == 0) fail(leaf, "unknown parameter (not read by this process)");
  }
}

std::string Parameters::describe() const {
  std::string text;
  for (const auto& [key, value] : used_) text += key + " = " + value + "\n";
  return text;
}

}  // namespace groove::runtime
