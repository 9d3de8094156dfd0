#pragma once
// A deployment described in a YAML launch file (deploy/launch/*.yaml): which processes to start,
// with which arguments and parameter files, on which host group, how to tell they are ready, and
// which one's exit ends the run. Parsed and validated up front, so a bad file fails before any
// process starts, with one line naming the file, the key and the value.
//
// Schema:
//   launch:
//     name: vgroove                      # required
//     dds_profile: groove_localhost      # optional: GROOVE_DDS_PROFILE for every process
//     dds_profiles_file: ../dds/x.xml    # optional, relative to the launch file
//     stop_grace_s: 5.0                  # optional: SIGTERM -> SIGKILL delay when stopping
//   processes:                           # required, in start order
//     - name: bridge                     # required, unique, [a-z0-9_-]
//       executable: groove-bridge        # required: a groove executable (next to groove-launch) or a PATH name
//       arguments: [--driver, sim]       # optional; ${out}, ${launch_dir}, ${source_dir}, ${host} are substituted
//       config: ../config/bridge.yaml    # optional: passed as --config, relative to the launch file
//       host: locomotion                 # optional: host group; groove-launch --host NAME starts only that group
//       required: true                   # optional (true): its failure fails the launch
//       ready: heartbeat                 # optional: heartbeat (default) | started
//       ready_timeout_s: 30              # optional
//       ends_launch: false               # optional: the launch ends (successfully) when this process exits 0
//       environment: {KEY: value}        # optional extra environment
//   after:                               # optional: run once the launch ended successfully
//     - name: report
//       executable: groove-report
//       arguments: [...]

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace groove::launch {

class LaunchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ReadyCondition { kHeartbeat, kStarted };

struct ProcessSpec {
  std::string name;
  std::string executable;
  std::vector<std::string> arguments;
  std::string config_file;      // absolute, or empty
  std::string host;             // empty: every host
  bool required = true;
  ReadyCondition ready = ReadyCondition::kHeartbeat;
  double ready_timeout_s = 30.0;
  bool ends_launch = false;
  std::map<std::string, std::string> environment;
  // SCHED_FIFO priority (1-99) for the process and every thread it starts; 0: the default
  // scheduler. Keeps the per-tick chain on time on a loaded computer; needs root or
  // CAP_SYS_NICE / RLIMIT_RTPRIO (the process runs with the default scheduler otherwise).
  int realtime_priority = 0;
};

struct LaunchDescription {
  std::string source;           // the launch file
  std::string directory;        // its folder, for relative paths
  std::string name;
  std::string dds_profile;
  std::string dds_profiles_file;
  double stop_grace_s = 5.0;
  std::vector<ProcessSpec> processes;
  std::vector<ProcessSpec> after;

  // Host groups named by the processes, in first-use order.
  std::vector<std::string> hosts() const;
};

// Reads and validates a launch file. Throws LaunchError.
LaunchDescription load_launch_file(const std::string& path);
LaunchDescription parse_launch_text(const std::string& yaml_text, const std::string& source,
                                    const std::string& directory);

// Leaves the named processes (of `processes` or `after`) out of the launch: groove-launch
// --without NAME, e.g. the recorder and the report of a sweep's runs. A name the launch does not
// have, and a process that ends the launch (ends_launch), are errors.
void leave_out(LaunchDescription& description, const std::vector<std::string>& names);

// Resolves each `key=value` to the processes whose parameter file has that key, and returns, per
// process name, the --set arguments to pass it. A key no process has is an error (typos must not
// be silently ignored). groove-launch passes them after the process's own `arguments`, and a
// process applies its --set options in order, so a launch-level --set overrides the same key
// set in the launch file (vgroove.yaml's planner `--set scenario.distance_m=2.55`).
std::map<std::string, std::vector<std::string>> resolve_overrides(const LaunchDescription& description,
                                                                  const std::vector<std::string>& assignments);

// ${out}, ${launch_dir}, ${source_dir}, ${host} in every argument; an unknown ${...} is an error.
std::vector<std::string> substitute(const std::vector<std::string>& arguments,
                                    const std::map<std::string, std::string>& variables,
                                    const std::string& process_name);

}  // namespace groove::launch
