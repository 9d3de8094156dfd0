#pragma once
// Internal: what the launch and sweep parsers share besides the YAML reader (groove::config, whose
// errors they raise as LaunchError: "FILE[:LINE]: key 'KEY': WHY"): file paths and names.

#include <string>

#include "groove/config/yaml_reader.hpp"
#include "groove/launch/launch_description.hpp"

namespace groove::launch::detail {

// Throws LaunchError(message): the config::Raise of launch and sweep files.
[[noreturn]] void raise_launch_error(const std::string& message);

// A reader of one launch or sweep file.
inline config::YamlReader reader(const std::string& source) { return config::YamlReader(source, &raise_launch_error); }

// `path` relative to `directory` unless absolute, normalised.
std::string resolve_path(const std::string& directory, const std::string& path);

// fs::exists without its exception (a path the system cannot even check does not exist).
bool file_exists(const std::string& path);

// A process, host or sweep name: [a-z0-9_-]+.
bool valid_name(const std::string& name);

}  // namespace groove::launch::detail
