// Fuzzes the launch-file parser (launch::parse_launch_text) and what groove-launch does next with
// a description: host groups and the argument substitution of every process. Relative paths are
// taken from deploy/launch/, so the project's launch files (the seeds) resolve their parameter
// files. A bad file must be rejected with LaunchError; anything else escaping (or any sanitizer
// report) is a finding.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "groove/launch/launch_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string directory = GROOVE_SOURCE_DIR "/deploy/launch";
  try {
    const groove::launch::LaunchDescription description =
        groove::launch::parse_launch_text(text, "<fuzz>", directory);
    std::vector<std::string> hosts = description.hosts();
    hosts.emplace_back();  // a run without --host
    for (const std::string& host : hosts) {
      const std::map<std::string, std::string> variables{
          {"out", "/tmp/out"}, {"launch_dir", directory}, {"source_dir", GROOVE_SOURCE_DIR}, {"host", host}};
      for (const auto* list : {&description.processes, &description.after}) {
        for (const auto& process : *list) {
          try {
            (void)groove::launch::substitute(process.arguments, variables, process.name);
          } catch (const groove::launch::LaunchError&) {
          }
        }
      }
    }
  } catch (const groove::launch::LaunchError&) {
  }
  return 0;
}
