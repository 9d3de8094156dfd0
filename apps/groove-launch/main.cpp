// groove-launch: starts the processes of a launch file (deploy/launch/*.yaml), waits for each to
// be ready (its heartbeat on system/heartbeat), prefixes their output, supervises them and stops
// them all cleanly. A required process that exits fails the launch with its name and exit code;
// the process marked ends_launch ends it successfully by exiting 0; then the `after` steps run.
// --without NAME leaves a process out (a sweep's runs drop the recorder and the report); --check
// validates the launch with its --set values and --without names, and exits without starting
// anything (groove-sweep checks every cell so). A --set on the command line overrides the same
// key set in the launch file's arguments: it is passed after them, and the last --set wins.

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <map>
#include <set>

#include "groove/launch/chain.hpp"
#include "groove/launch/launch_description.hpp"
#include "groove/launch/supervisor.hpp"
#include "groove/runtime/command_line.hpp"
#include "groove/runtime/conversions.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/shutdown.hpp"

namespace {

using namespace groove;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

std::string default_out_dir() {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  return std::string(GROOVE_SOURCE_DIR) + "/build/runs/" + stamp;
}

// Which launched processes have reported READY or RUNNING on system/heartbeat.
class ReadinessWatch {
 public:
  explicit ReadinessWatch(runtime::Participant& participant) : heartbeats_(participant, runtime::topics::kHeartbeat) {}

  void update() {
    while (heartbeats_.take(sample_)) {
      const auto state = sample_.state();
      if (state == msg::PROCESS_STATE_READY || state == msg::PROCESS_STATE_RUNNING) {
        ready_.insert(sample_.process_name().to_string());
      }
    }
  }
  bool ready(const std::string& name) const { return ready_.count(name) > 0; }

 private:
  runtime::Subscriber<msg::Heartbeat> heartbeats_;
  msg::Heartbeat sample_;
  std::set<std::string> ready_;
};

struct Run {
  const launch::LaunchDescription& description;
  std::map<std::string, std::vector<std::string>> overrides;
  std::map<std::string, std::string> variables;
  std::map<std::string, std::string> environment;
  std::string self;
};

std::vector<std::string> arguments_of(const Run& run, const launch::ProcessSpec& spec) {
  std::vector<std::string> arguments = launch::substitute(spec.arguments, run.variables, spec.name);
  if (!spec.config_file.empty()) {
    arguments.push_back("--config");
    arguments.push_back(spec.config_file);
  }
  if (const auto it = run.overrides.find(spec.name); it != run.overrides.end()) {
    for (const auto& assignment : it->second) {
      arguments.push_back("--set");
      arguments.push_back(assignment);
    }
  }
  return arguments;
}

std::map<std::string, std::string> environment_of(const Run& run, const launch::ProcessSpec& spec) {
  auto environment = run.environment;
  environment["GROOVE_PROCESS_NAME"] = spec.name;
  for (const auto& [key, value] : spec.environment) environment[key] = value;
  return environment;
}

// Pumps output and exits until `done` holds; returns the failure text of a required process, if any.
template <class Done>
std::optional<std::string> supervise_until(launch::Supervisor& supervisor, const Run& run, Done done,
                                           ReadinessWatch* readiness, bool& launch_ended) {
  while (!runtime::shutdown_requested()) {
    for (const auto& exit : supervisor.poll(50ms)) {
      const launch::ProcessSpec* spec = nullptr;
      for (const auto& p : run.description.processes) {
        if (p.name == exit.name) spec = &p;
      }
      if (spec == nullptr) continue;
      if (spec->ends_launch && !exit.signaled && exit.exit_code == 0) {
        GROOVE_LOG_INFO("process '%s' finished: the launch ends", exit.name.c_str());
        launch_ended = true;
        return std::nullopt;
      }
      if (spec->required || spec->ends_launch) return "required process '" + exit.name + "' " + exit.describe();
      GROOVE_LOG_WARN("optional process '%s' %s", exit.name.c_str(), exit.describe().c_str());
    }
    if (readiness != nullptr) readiness->update();
    if (done()) return std::nullopt;
  }
  return std::nullopt;
}

// The stdout of `executable arguments...`, its stderr discarded; nullopt when it exits non-zero.
std::optional<std::string> output_of(const std::string& executable, const std::vector<std::string>& arguments) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::vector<std::string> words{executable};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (child == 0) {
    dup2(pipe_fds[1], STDOUT_FILENO);
    const int null_fd = open("/dev/null", O_WRONLY);
    if (null_fd >= 0) dup2(null_fd, STDERR_FILENO);
    close(pipe_fds[0]);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(pipe_fds[1]);
  std::string text;
  char buffer[4096];
  ssize_t n = 0;
  while ((n = read(pipe_fds[0], buffer, sizeof buffer)) > 0 || (n < 0 && errno == EINTR)) {
    if (n > 0) text.append(buffer, static_cast<std::size_t>(n));
  }
  close(pipe_fds[0]);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return text;
}

// --print-chain: the launch's per-tick chain from the ports each process declares (--print-ports
// with the launch's own arguments: --state-source changes them); refused when it cannot run.
int print_chain(const Run& run, const std::optional<std::string>& host) {
  std::vector<launch::NodePorts> nodes;
  std::vector<std::string> watchers;
  for (const auto& spec : run.description.processes) {
    if (host && spec.host != *host) continue;
    auto arguments = arguments_of(run, spec);
    arguments.push_back("--print-ports");
    const auto ports = output_of(launch::find_executable(spec.executable, run.self), arguments);
    if (ports) {
      nodes.push_back(launch::parse_ports(spec.name, *ports));
    } else {
      watchers.push_back(spec.name + " (" + spec.executable + ")");
    }
  }
  const auto chain = launch::order_chain(nodes);
  std::printf("per-tick chain of launch '%s' (%s), tick k:\n%s", run.description.name.c_str(),
              run.description.source.c_str(), launch::describe_chain(chain).c_str());
  std::string outside;
  for (const auto& name : watchers) outside += (outside.empty() ? "" : ", ") + name;
  if (!outside.empty()) std::printf("outside the chain (no ports declared): %s\n", outside.c_str());
  return 0;
}

// --check: what a start would resolve (arguments, executables), printed, and nothing started.
int check(const Run& run, const std::optional<std::string>& host) {
  std::string plan;
  for (const auto* list : {&run.description.processes, &run.description.after}) {
    for (const auto& spec : *list) {
      if (host && spec.host != *host) continue;
      const std::string executable = launch::find_executable(spec.executable, run.self);
      plan += "\n  " + std::string(list == &run.description.after ? "after " : "") + spec.name + ": " + executable;
      for (const auto& argument : arguments_of(run, spec)) plan += " " + argument;
    }
  }
  std::printf("check: launch '%s' ok:%s\n", run.description.name.c_str(), plan.c_str());
  return 0;
}

int launch_main(const runtime::CommandLine& command_line) {
  if (command_line.positionals().size() != 1) throw runtime::UsageError("expected exactly one launch FILE (see --help)");
  if (command_line.has("config")) throw runtime::UsageError("--config is per process: set it in the launch file");
  auto description = launch::load_launch_file(command_line.positionals()[0]);
  launch::leave_out(description, command_line.values("without"));
  const auto host = command_line.value("host");
  if (host) {
    const auto hosts = description.hosts();
    if (std::find(hosts.begin(), hosts.end(), *host) == hosts.end()) {
      throw runtime::UsageError("--host " + *host + ": the launch file has no process on that host");
    }
  }
  Run run{description, launch::resolve_overrides(description, command_line.values("set")), {}, {}, ""};
  const std::string out = fs::absolute(command_line.value("out").value_or(default_out_dir())).string();
  run.self = fs::canonical("/proc/self/exe").string();
  run.variables = {{"out", out}, {"launch_dir", description.directory}, {"source_dir", GROOVE_SOURCE_DIR},
                   {"host", host.value_or("")}};
  if (command_line.has("check")) return check(run, host);
  if (command_line.has("print-chain")) return print_chain(run, host);
  fs::create_directories(out);

  runtime::DdsOptions dds = command_line.dds_options();
  if (!description.dds_profile.empty() && !command_line.has("dds-profile")) dds.profile = description.dds_profile;
  if (!description.dds_profiles_file.empty() && !command_line.has("dds-profiles-file")) {
    dds.profiles_file = description.dds_profiles_file;
  }
  run.environment = {{"GROOVE_DDS_PROFILE", dds.profile},
                     {"GROOVE_DDS_PROFILES_FILE", dds.profiles_file},
                     {"GROOVE_DOMAIN_ID", std::to_string(dds.domain_id)},
                     {"GROOVE_RUN_DIR", out}};
  GROOVE_LOG_INFO("launch '%s'%s%s: output in %s", description.name.c_str(), host ? " host " : "",
                  host ? host->c_str() : "", out.c_str());

  runtime::Participant participant(dds, "groove-launch");
  ReadinessWatch readiness(participant);
  launch::Supervisor supervisor(out);
  const auto grace = std::chrono::milliseconds(static_cast<long long>(description.stop_grace_s * 1000));
  bool launch_ended = false;
  std::optional<std::string> failure;

  for (const auto& spec : description.processes) {
    if (host && spec.host != *host) continue;
    const std::string executable = launch::find_executable(spec.executable, run.self);
    supervisor.start(spec.name, executable, arguments_of(run, spec), environment_of(run, spec), spec.realtime_priority);
    GROOVE_LOG_INFO("started '%s' (pid %d): %s%s", spec.name.c_str(), supervisor.pid(spec.name), executable.c_str(),
                    spec.realtime_priority > 0
                        ? (", SCHED_FIFO priority " + std::to_string(spec.realtime_priority)).c_str()
                        : "");
    if (spec.ready == launch::ReadyCondition::kStarted) continue;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(spec.ready_timeout_s);
    bool timed_out = false;
    failure = supervise_until(
        supervisor, run,
        [&] {
          timed_out = std::chrono::steady_clock::now() >= deadline;
          return readiness.ready(spec.name) || timed_out;
        },
        &readiness, launch_ended);
    if (failure || launch_ended || runtime::shutdown_requested()) break;
    if (!readiness.ready(spec.name)) {
      failure = "process '" + spec.name + "' sent no ready heartbeat within " + std::to_string(spec.ready_timeout_s) + " s";
      break;
    }
    GROOVE_LOG_INFO("'%s' is ready", spec.name.c_str());
  }
  if (!failure && !launch_ended && !runtime::shutdown_requested()) {
    GROOVE_LOG_INFO("all processes running");
    failure = supervise_until(supervisor, run, [] { return false; }, nullptr, launch_ended);
  }
  const bool interrupted = runtime::shutdown_requested() && !failure && !launch_ended;
  if (failure) GROOVE_LOG_ERROR("%s: stopping the launch", failure->c_str());
  if (interrupted) GROOVE_LOG_INFO("stop requested: stopping every process");
  supervisor.stop_all(grace);
  if (failure) return 1;

  if (launch_ended) {
    for (const auto& spec : description.after) {
      if (host && spec.host != *host) continue;
      supervisor.start(spec.name, launch::find_executable(spec.executable, run.self), arguments_of(run, spec),
                       environment_of(run, spec));
      std::optional<launch::ProcessExit> exit;
      while (!exit && !runtime::shutdown_requested()) {
        for (const auto& e : supervisor.poll(50ms)) exit = e;
      }
      if (!exit || exit->signaled || exit->exit_code != 0) {
        GROOVE_LOG_ERROR("after-step '%s' %s", spec.name.c_str(), exit ? exit->describe().c_str() : "interrupted");
        supervisor.stop_all(grace);
        return 1;
      }
    }
  }
  GROOVE_LOG_INFO("launch '%s' done; logs in %s", description.name.c_str(), out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return groove::runtime::run_main(
      "groove-launch", argc, argv,
      "groove-launch FILE [--set key=value ...] [--without NAME ...] [--host NAME] [--out DIR] [--check | --print-chain]\n"
      "  --set reaches every process whose parameter file has the key, after the process's own arguments\n"
      "  (so it overrides a --set written in the launch file); a key no process has is an error.",
      {{"host", groove::runtime::OptionKind::kValue, "start only the processes of this host group"},
       {"out", groove::runtime::OptionKind::kValue, "folder for logs and recordings (default build/runs/<time>)"},
       {"without", groove::runtime::OptionKind::kRepeated,
        "leave this process (or after-step) out, e.g. recorder, report; not one that ends the launch"},
       {"check", groove::runtime::OptionKind::kFlag,
        "validate the launch with the --set and --without options (parameter files, keys, variables, "
        "executables), print what would start, and exit without starting anything"},
       {"print-chain", groove::runtime::OptionKind::kFlag,
        "print the per-tick chain (which process takes which input of which tick) from the ports each "
        "process declares, and exit; refused when the chain cannot run (an input nobody publishes, a "
        "cycle without a lag)"}},
      launch_main);
}
