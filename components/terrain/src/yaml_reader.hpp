#pragma once
// Internal: the strict YAML reading of terrain files (a copy of hal/sim's until the one reader of
// components/config replaces both). Every error is a std::runtime_error naming the source, the
// line, the key path and the offending value.

#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

namespace groove::terrain::detail {

// Walks one file, keeping the key path for error messages.
class YamlReader {
 public:
  explicit YamlReader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& path,
                         const std::string& what) const {
    std::ostringstream msg;
    msg << source_;
    if (node.IsDefined() && node.Mark().line >= 0) msg << ":" << node.Mark().line + 1;
    msg << ": " << path << ": " << what;
    throw std::runtime_error(msg.str());
  }

  static std::string value_text(const YAML::Node& node) {
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    YAML::Emitter out;
    out << YAML::Flow << node;
    return out.c_str();
  }

  void require_map(const YAML::Node& node, const std::string& path) const {
    if (!node.IsMap()) fail(node, path, "expected a map, got " + value_text(node));
  }

  void reject_unknown_keys(const YAML::Node& map, const std::string& path,
                           std::initializer_list<std::string_view> allowed) const {
    for (const auto& kv : map) {
      // A key that is not a string (`? [a, b]`) is unknown too, named by its YAML text.
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : value_text(kv.first);
      bool known = false;
      for (std::string_view a : allowed) known = known || key == a;
      if (!known) fail(kv.first, path + "." + key, "unknown key");
    }
  }

  double number(const YAML::Node& map, const std::string& path, const char* key) const {
    const YAML::Node node = map[key];
    if (!node.IsDefined()) fail(map, path + "." + key, "missing required key");
    return number_of(node, path + "." + key);
  }

  double number_or(const YAML::Node& map, const std::string& path, const char* key,
                   double fallback) const {
    const YAML::Node node = map[key];
    return node.IsDefined() ? number_of(node, path + "." + key) : fallback;
  }

  double number_of(const YAML::Node& node, const std::string& path) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
      fail(node, path, "value " + value_text(node) + " is not a number");
    }
    if (!std::isfinite(value)) fail(node, path, "value " + value_text(node) + " must be finite");
    return value;
  }

  double in_range(const YAML::Node& map, const std::string& path, const char* key, double lo,
                  bool lo_inclusive, double hi, bool hi_inclusive,
                  std::optional<double> fallback = std::nullopt) const {
    const YAML::Node node = map[key];
    if (!node.IsDefined() && fallback) return *fallback;
    const double v = number(map, path, key);
    const bool ok = (lo_inclusive ? v >= lo : v > lo) && (hi_inclusive ? v <= hi : v < hi);
    if (!ok) {
      std::ostringstream range;
      if (hi == std::numeric_limits<double>::max()) {
        range << (lo_inclusive ? ">= " : "> ") << lo;
      } else {
        range << "in " << (lo_inclusive ? "[" : "(") << lo << ", " << hi << (hi_inclusive ? "]" : ")");
      }
      fail(node, path + "." + key, "value " + value_text(node) + " must be " + range.str());
    }
    return v;
  }

  Eigen::Vector3d vector3(const YAML::Node& map, const std::string& path, const char* key,
                          std::optional<Eigen::Vector3d> fallback = std::nullopt) const {
    const YAML::Node node = map[key];
    if (!node.IsDefined()) {
      if (fallback) return *fallback;
      fail(map, path + "." + key, "missing required key");
    }
    if (!node.IsSequence() || node.size() != 3) {
      fail(node, path + "." + key, "value " + value_text(node) + " must be a list [x, y, z]");
    }
    Eigen::Vector3d v;
    for (std::size_t i = 0; i < 3; ++i) {
      v[static_cast<int>(i)] = number_of(node[i], path + "." + key + "[" + std::to_string(i) + "]");
    }
    return v;
  }

 private:
  std::string source_;
};

}  // namespace groove::terrain::detail
