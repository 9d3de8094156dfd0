#include "groove/launch/launch_description.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <system_error>

#include <yaml-cpp/yaml.h>

#include "groove/runtime/parameters.hpp"
#include "launch_files.hpp"

namespace groove::launch {
namespace detail {

namespace fs = std::filesystem;

void raise_launch_error(const std::string& message) { throw LaunchError(message); }

// A path the system cannot even check (too long, a file where a folder should be) is a file that
// does not exist for a launch file (found by the launch fuzzer).
bool file_exists(const std::string& path) {
  std::error_code error;
  return fs::exists(path, error);
}

std::string resolve_path(const std::string& directory, const std::string& path) {
  const fs::path p(path);
  return (p.is_absolute() ? p : fs::path(directory) / p).lexically_normal().string();
}

bool valid_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

}  // namespace detail

namespace {

namespace fs = std::filesystem;
using config::value_text;
using config::YamlReader;
using detail::file_exists;
using detail::resolve_path;
using detail::valid_name;

// ready_timeout_s, stop_grace_s: seconds, up to 11.6 days.
const config::Interval kSeconds{0.0, 1e6, true, false};

ProcessSpec parse_process(const YamlReader& reader, const YAML::Node& node, const std::string& key,
                          const std::string& directory) {
  reader.only_keys(node, key, {"name", "executable", "arguments", "config", "host", "required", "ready",
                               "ready_timeout_s", "ends_launch", "environment", "realtime_priority"});
  ProcessSpec spec;
  const YAML::Node name = reader.required(node, key, "name");
  spec.name = reader.non_empty_string(name, key + ".name");
  if (!valid_name(spec.name)) reader.fail(name, key + ".name", "value '" + spec.name + "' is not a name of [a-z0-9_-]");
  const std::string at = key + "(" + spec.name + ")";
  spec.executable = reader.non_empty_string(reader.required(node, at, "executable"), at + ".executable");
  if (node["arguments"]) spec.arguments = reader.strings(node["arguments"], at + ".arguments");
  if (node["config"]) {
    spec.config_file = resolve_path(directory, reader.non_empty_string(node["config"], at + ".config"));
    if (!file_exists(spec.config_file)) {
      reader.fail(node["config"], at + ".config", "file '" + spec.config_file + "' does not exist");
    }
  }
  if (node["host"]) {
    spec.host = reader.non_empty_string(node["host"], at + ".host");
    if (!valid_name(spec.host)) reader.fail(node["host"], at + ".host", "value '" + spec.host + "' is not a name of [a-z0-9_-]");
  }
  if (node["required"]) spec.required = reader.boolean(node["required"], at + ".required");
  if (node["ready"]) {
    const std::string ready = reader.non_empty_string(node["ready"], at + ".ready");
    if (ready == "heartbeat") {
      spec.ready = ReadyCondition::kHeartbeat;
    } else if (ready == "started") {
      spec.ready = ReadyCondition::kStarted;
    } else {
      reader.fail(node["ready"], at + ".ready", "value '" + ready + "' is not one of: heartbeat, started");
    }
  }
  if (node["ready_timeout_s"]) spec.ready_timeout_s = reader.number(node["ready_timeout_s"], at + ".ready_timeout_s", kSeconds);
  if (node["ends_launch"]) spec.ends_launch = reader.boolean(node["ends_launch"], at + ".ends_launch");
  if (node["realtime_priority"]) {
    spec.realtime_priority = static_cast<int>(reader.integer(node["realtime_priority"], at + ".realtime_priority", 1, 99));
  }
  if (node["environment"]) {
    const YAML::Node environment = node["environment"];
    reader.require_map(environment, at + ".environment");
    for (const auto& entry : environment) {
      const std::string variable = reader.non_empty_string(entry.first, at + ".environment");
      spec.environment[variable] = reader.non_empty_string(entry.second, at + ".environment." + variable);
    }
  }
  return spec;
}

std::vector<ProcessSpec> parse_processes(const YamlReader& reader, const YAML::Node& node, const std::string& key,
                                         const std::string& directory) {
  if (!node.IsSequence() || node.size() == 0) reader.fail(node, key, "value '" + value_text(node) + "' is not a non-empty list");
  std::vector<ProcessSpec> processes;
  for (std::size_t i = 0; i < node.size(); ++i) {
    processes.push_back(parse_process(reader, node[i], YamlReader::item(key, i), directory));
  }
  return processes;
}

}  // namespace

std::vector<std::string> LaunchDescription::hosts() const {
  std::vector<std::string> names;
  for (const auto& process : processes) {
    if (!process.host.empty() && std::find(names.begin(), names.end(), process.host) == names.end()) {
      names.push_back(process.host);
    }
  }
  return names;
}

LaunchDescription load_launch_file(const std::string& path) {
  const std::string text = config::read_text_file(path, "launch file", &detail::raise_launch_error);
  return parse_launch_text(text, path, fs::absolute(path).parent_path().string());
}

LaunchDescription parse_launch_text(const std::string& yaml_text, const std::string& source,
                                    const std::string& directory) {
  const YAML::Node root = config::parse_yaml(yaml_text, source, &detail::raise_launch_error);
  const YamlReader reader = detail::reader(source);
  reader.only_keys(root, "", {"launch", "processes", "after"});
  LaunchDescription description;
  description.source = source;
  description.directory = directory;

  const YAML::Node launch = reader.required(root, "", "launch");
  reader.only_keys(launch, "launch", {"name", "dds_profile", "dds_profiles_file", "stop_grace_s"});
  description.name = reader.non_empty_string(reader.required(launch, "launch", "name"), "launch.name");
  if (launch["dds_profile"]) description.dds_profile = reader.non_empty_string(launch["dds_profile"], "launch.dds_profile");
  if (launch["dds_profiles_file"]) {
    description.dds_profiles_file =
        resolve_path(directory, reader.non_empty_string(launch["dds_profiles_file"], "launch.dds_profiles_file"));
    if (!file_exists(description.dds_profiles_file)) {
      reader.fail(launch["dds_profiles_file"], "launch.dds_profiles_file",
                  "file '" + description.dds_profiles_file + "' does not exist");
    }
  }
  if (launch["stop_grace_s"]) description.stop_grace_s = reader.number(launch["stop_grace_s"], "launch.stop_grace_s", kSeconds);

  description.processes = parse_processes(reader, reader.required(root, "", "processes"), "processes", directory);
  if (root["after"]) description.after = parse_processes(reader, root["after"], "after", directory);

  std::set<std::string> names;
  for (const auto* list : {&description.processes, &description.after}) {
    for (const auto& process : *list) {
      if (!names.insert(process.name).second) reader.fail("processes", "process name '" + process.name + "' used twice");
    }
  }
  return description;
}

void leave_out(LaunchDescription& description, const std::vector<std::string>& names) {
  for (const auto& name : names) {
    bool found = false;
    for (auto* list : {&description.processes, &description.after}) {
      const auto it = std::find_if(list->begin(), list->end(), [&](const ProcessSpec& p) { return p.name == name; });
      if (it == list->end()) continue;
      if (it->ends_launch) {
        throw LaunchError(description.source + ": --without " + name + ": the process ends the launch (ends_launch); "
                          "it cannot be left out");
      }
      list->erase(it);
      found = true;
    }
    if (!found) {
      std::string known;
      for (const auto* list : {&description.processes, &description.after}) {
        for (const auto& process : *list) known += (known.empty() ? "" : ", ") + process.name;
      }
      throw LaunchError(description.source + ": --without " + name + ": the launch has no process '" + name +
                        "' (it has: " + known + ")");
    }
  }
  if (description.processes.empty()) throw LaunchError(description.source + ": --without left no process to start");
}

std::map<std::string, std::vector<std::string>> resolve_overrides(const LaunchDescription& description,
                                                                  const std::vector<std::string>& assignments) {
  std::map<std::string, std::vector<std::string>> per_process;
  std::vector<std::pair<std::string, runtime::Parameters>> configs;
  for (const auto* list : {&description.processes, &description.after}) {
    for (const auto& process : *list) {
      if (!process.config_file.empty()) configs.emplace_back(process.name, runtime::Parameters::load(process.config_file));
    }
  }
  for (const auto& assignment : assignments) {
    const auto equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) throw LaunchError("--set '" + assignment + "': expected key=value");
    const std::string key = assignment.substr(0, equals);
    bool found = false;
    for (auto& [name, parameters] : configs) {
      if (!parameters.has(key)) continue;
      parameters.apply_override(assignment);  // validates the value's YAML syntax now
      per_process[name].push_back(assignment);
      found = true;
    }
    if (!found) {
      throw LaunchError(description.source + ": --set " + assignment + ": no process of this launch has a parameter '" +
                        key + "'");
    }
  }
  return per_process;
}

std::vector<std::string> substitute(const std::vector<std::string>& arguments,
                                    const std::map<std::string, std::string>& variables,
                                    const std::string& process_name) {
  std::vector<std::string> result;
  for (const auto& argument : arguments) {
    std::string out;
    std::size_t position = 0;
    while (position < argument.size()) {
      const std::size_t start = argument.find("${", position);
      if (start == std::string::npos) {
        out += argument.substr(position);
        break;
      }
      const std::size_t end = argument.find('}', start);
      if (end == std::string::npos) throw LaunchError("process '" + process_name + "': unterminated ${ in '" + argument + "'");
      const std::string name = argument.substr(start + 2, end - start - 2);
      const auto it = variables.find(name);
      if (it == variables.end()) throw LaunchError("process '" + process_name + "': unknown variable ${" + name + "}");
      out += argument.substr(position, start - position) + it->second;
      position = end + 1;
    }
    result.push_back(out);
  }
  return result;
}

}  // namespace groove::launch
