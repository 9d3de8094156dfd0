#include "groove/launch/sweep.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "launch_files.hpp"

namespace groove::launch {
namespace {

namespace fs = std::filesystem;
using config::value_text;
using config::YamlReader;

// "key=value" with a key of no spaces; returns the key.
std::string assignment_key(const YamlReader& reader, const YAML::Node& node, const std::string& assignment,
                           const std::string& key) {
  const auto equals = assignment.find('=');
  const std::string name = equals == std::string::npos ? "" : assignment.substr(0, equals);
  if (name.empty() || name.find_first_of(" \t") != std::string::npos) {
    reader.fail(node, key, "value '" + assignment + "' is not a key=value assignment");
  }
  return name;
}

// A list of key=value, each key once.
std::vector<std::string> assignments(const YamlReader& reader, const YAML::Node& node, const std::string& key) {
  const std::vector<std::string> entries = reader.strings(node, key);
  std::set<std::string> keys;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string at = YamlReader::item(key, i);
    if (!keys.insert(assignment_key(reader, node[i], entries[i], at)).second) {
      reader.fail(node[i], at, "value '" + entries[i] + "' sets a key already set in this list");
    }
  }
  return entries;
}

// An axis value as --set takes it: a scalar as written, or a flat list of scalars in flow style.
std::string axis_value(const YamlReader& reader, const YAML::Node& node, const std::string& key) {
  if (node.IsScalar() && !node.Scalar().empty()) return node.Scalar();
  if (node.IsSequence() && node.size() > 0) {
    std::string text = "[";
    for (std::size_t i = 0; i < node.size(); ++i) {
      if (!node[i].IsScalar() || node[i].Scalar().empty()) break;
      text += (i > 0 ? ", " : "") + node[i].Scalar();
      if (i + 1 == node.size()) return text + "]";
    }
  }
  reader.fail(node, key, "value '" + value_text(node) + "' is not a scalar (nor a list of scalars, for a list key)");
}

SweepAxis parse_axis(const YamlReader& reader, const YAML::Node& node, const std::string& key) {
  reader.only_keys(node, key, {"key", "values"});
  SweepAxis axis;
  const YAML::Node axis_key = reader.required(node, key, "key");
  axis.key = reader.non_empty_string(axis_key, key + ".key");
  if (axis.key.find_first_of("= \t") != std::string::npos) {
    reader.fail(axis_key, key + ".key", "value '" + axis.key + "' is not a parameter key");
  }
  const std::string at = key + "(" + axis.key + ").values";
  const YAML::Node values = node["values"];
  if (!values) reader.fail(node, at, "missing (required)");
  if (!values.IsSequence() || values.size() == 0) {
    reader.fail(values, at, "value '" + value_text(values) + "' is not a non-empty list (an empty axis has no cell)");
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string value = axis_value(reader, values[i], YamlReader::item(at, i));
    if (std::find(axis.values.begin(), axis.values.end(), value) != axis.values.end()) {
      reader.fail(values[i], YamlReader::item(at, i), "value '" + value + "' is on this axis already");
    }
    axis.values.push_back(value);
  }
  return axis;
}

}  // namespace

SweepDescription load_sweep_file(const std::string& path) {
  const std::string text = config::read_text_file(path, "sweep file", &detail::raise_launch_error);
  return parse_sweep_text(text, path, fs::absolute(path).parent_path().string());
}

SweepDescription parse_sweep_text(const std::string& yaml_text, const std::string& source,
                                  const std::string& directory) {
  const YAML::Node root = config::parse_yaml(yaml_text, source, &detail::raise_launch_error);
  const YamlReader reader = detail::reader(source);
  reader.only_keys(root, "", {"sweep"});
  const YAML::Node sweep = reader.required(root, "", "sweep");
  reader.only_keys(sweep, "sweep", {"name", "launch", "without", "set", "domains", "axes", "cases"});

  SweepDescription description;
  description.source = source;
  description.directory = directory;
  const YAML::Node name = reader.required(sweep, "sweep", "name");
  description.name = reader.non_empty_string(name, "sweep.name");
  if (!detail::valid_name(description.name)) {
    reader.fail(name, "sweep.name", "value '" + description.name + "' is not a name of [a-z0-9_-]");
  }
  const YAML::Node launch = reader.required(sweep, "sweep", "launch");
  description.launch_file = detail::resolve_path(directory, reader.non_empty_string(launch, "sweep.launch"));
  if (!detail::file_exists(description.launch_file)) {
    reader.fail(launch, "sweep.launch", "file '" + description.launch_file + "' does not exist");
  }
  if (sweep["without"]) description.without = reader.strings(sweep["without"], "sweep.without");
  if (sweep["set"]) description.set = assignments(reader, sweep["set"], "sweep.set");
  if (sweep["domains"]) {
    const YAML::Node domains = sweep["domains"];
    if (!domains.IsSequence() || domains.size() != 2) {
      reader.fail(domains, "sweep.domains", "value '" + value_text(domains) + "' is not a [first, last] pair");
    }
    // 232: the largest domain whose Fast DDS ports fit in 16 bits (7400 + 250 d + 11).
    description.domains.first = static_cast<int>(reader.integer(domains[0], "sweep.domains[0]", 0, 232));
    description.domains.last = static_cast<int>(reader.integer(domains[1], "sweep.domains[1]", description.domains.first, 232));
  }

  if (sweep["axes"]) {
    const YAML::Node axes = sweep["axes"];
    if (!axes.IsSequence()) reader.fail(axes, "sweep.axes", "value '" + value_text(axes) + "' is not a list");
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const std::string at = YamlReader::item("sweep.axes", i);
      SweepAxis axis = parse_axis(reader, axes[i], at);
      for (const auto& other : description.axes) {
        if (other.key == axis.key) reader.fail(axes[i]["key"], at + ".key", "value '" + axis.key + "' is an axis already");
      }
      description.axes.push_back(std::move(axis));
    }
  }
  if (sweep["cases"]) {
    const YAML::Node cases = sweep["cases"];
    if (!cases.IsSequence()) reader.fail(cases, "sweep.cases", "value '" + value_text(cases) + "' is not a list");
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const std::string at = YamlReader::item("sweep.cases", i);
      if (!cases[i].IsSequence() || cases[i].size() == 0) {
        reader.fail(cases[i], at, "value '" + value_text(cases[i]) + "' is not a non-empty list of key=value");
      }
      description.cases.push_back(assignments(reader, cases[i], at));
    }
  }
  if (description.axes.empty() && description.cases.empty()) reader.fail("sweep", "has neither axes nor cases: no cell to run");
  for (const auto& axis : description.axes) {
    for (const auto& assignment : description.set) {
      if (assignment.substr(0, assignment.find('=')) == axis.key) {
        reader.fail(sweep["set"], "sweep.set", "value '" + assignment + "' sets the axis key '" + axis.key + "'");
      }
    }
  }
  return description;
}

std::vector<SweepCell> expand(const SweepDescription& sweep) {
  std::size_t grid = sweep.axes.empty() ? 0 : 1;
  for (const auto& axis : sweep.axes) grid *= axis.values.size();
  const std::size_t total = grid + sweep.cases.size();
  const std::size_t width = std::max<std::size_t>(3, std::to_string(total > 0 ? total - 1 : 0).size());
  std::vector<SweepCell> cells;
  for (std::size_t index = 0; index < total; ++index) {
    SweepCell cell;
    cell.index = index;
    std::string number = std::to_string(index);
    if (number.size() < width) number.insert(0, width - number.size(), '0');
    cell.id = "cell-" + number;
    if (index < grid) {
      std::size_t rest = index;
      cell.axis_values.resize(sweep.axes.size());
      for (std::size_t a = sweep.axes.size(); a-- > 0;) {
        const auto& values = sweep.axes[a].values;
        cell.axis_values[a] = values[rest % values.size()];
        rest /= values.size();
      }
      for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
        cell.assignments.push_back(sweep.axes[a].key + "=" + cell.axis_values[a]);
      }
    } else {
      cell.is_case = true;
      cell.assignments = sweep.cases[index - grid];
    }
    cell.set = sweep.set;
    cell.set.insert(cell.set.end(), cell.assignments.begin(), cell.assignments.end());
    cells.push_back(std::move(cell));
  }
  return cells;
}

int pick_domain(const DomainRange& domains, std::size_t index, const std::vector<int>& in_use) {
  const int count = domains.count();
  for (int offset = 0; offset < count; ++offset) {
    const int domain = domains.first + static_cast<int>((index + static_cast<std::size_t>(offset)) % static_cast<std::size_t>(count));
    if (std::find(in_use.begin(), in_use.end(), domain) == in_use.end()) return domain;
  }
  throw LaunchError("every DDS domain of " + std::to_string(domains.first) + ".." + std::to_string(domains.last) +
                    " is in use: fewer --jobs, or more domains");
}

}  // namespace groove::launch
