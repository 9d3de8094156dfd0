#pragma once
// Parsing of field paths such as "desired_force[0].x" into steps (a member name or a list index).

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

namespace groove::mcap::detail {

struct PathStep {
  std::string_view name;  // empty for an index step
  std::size_t index = 0;
  bool is_index() const { return name.empty(); }
};

// nullopt on a syntax error ("a..b", "a[", "a[x]", "[1]b").
inline std::optional<std::vector<PathStep>> parse_field_path(std::string_view path) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  bool expect_name = true;  // at the start and after '.'
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string_view::npos || close == i + 1 || (steps.empty())) return std::nullopt;
      std::size_t index = 0;
      for (std::size_t k = i + 1; k < close; ++k) {
        if (path[k] < '0' || path[k] > '9') return std::nullopt;
        index = index * 10 + static_cast<std::size_t>(path[k] - '0');
      }
      steps.push_back({{}, index});
      i = close + 1;
      expect_name = false;
      continue;
    }
    if (!expect_name) {
      if (path[i] != '.') return std::nullopt;
      ++i;
    }
    const std::size_t end = path.find_first_of(".[", i);
    const std::string_view name = path.substr(i, end == std::string_view::npos ? std::string_view::npos : end - i);
    if (name.empty()) return std::nullopt;
    steps.push_back({name, 0});
    i += name.size();
    expect_name = false;
  }
  if (!path.empty() && path.back() == '.') return std::nullopt;
  return steps;
}

}  // namespace groove::mcap::detail
